#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Lengths of the C++/CUDA functions in a source tree (issue #29).

A function's length runs from the first line of its signature (a template
line included) to the line of its closing brace. Functions are the bodies
that follow a parameter list at namespace or class scope: free functions,
methods defined inside a class, TEST and TEST_F bodies (macros that take a
parameter list), constructors with their initializer lists. Lambdas and
local classes are part of the function that encloses them.

Braces inside comments, string and character literals (raw strings
included) and preprocessor lines do not count. The scan is textual: it
knows no macros, so a body that a macro opens or closes would be missed.

    tools/function_lengths.py [--max N] [--all] [--skip FILE ...] [PATH ...]

prints one line per function longer than --max lines (60 by default; all
functions with --all), longest first, as `LINES path:first-last name`, and
exits with status 1 if it printed any over the limit. PATH defaults to src/;
--skip leaves a file out (a waiver, which says why where it is given).
"""

import argparse
import os
import re
import sys

EXTENSIONS = (".h", ".cc", ".cu", ".cuh", ".cpp", ".hpp")
# Keywords that open a scope rather than a function body.
SCOPE_KEYWORDS = re.compile(r"\b(namespace|class|struct|union|enum|extern)\b")
# What may stand between a parameter list's ')' and the body's '{'.
TRAILER = re.compile(
    r"\)\s*(?:(?:const|volatile|noexcept|override|final|mutable|&&|&)\s*"
    r"|noexcept\s*\([^()]*\)\s*|->\s*[\w:<>,\s*&]+?\s*)*$")
ACCESS = re.compile(r"^\s*(?:public|private|protected)\s*:(?!:)")


def blank_out(text):
    """Text with comments, literals and preprocessor lines made spaces.

    Newlines stay, so offsets and line numbers are those of the file.
    """
    out = list(text)
    i, n = 0, len(text)
    line_start = True

    def clear(a, b):
        for k in range(a, b):
            if out[k] != "\n":
                out[k] = " "

    while i < n:
        c = text[i]
        if line_start and c == "#":
            j = i
            while j < n and text[j] != "\n":  # continued lines go too
                if text[j] == "\\" and j + 1 < n and text[j + 1] == "\n":
                    j += 1
                j += 1
            clear(i, j)
            i = j
            continue
        if c == "\n":
            line_start = True
            i += 1
            continue
        if c in " \t":
            i += 1
            continue
        line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            clear(i, j)
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            clear(i, j)
            i = j
        elif c == "R" and i + 1 < n and text[i + 1] == '"' and (
                i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            open_paren = text.find("(", i + 2)
            delimiter = text[i + 2:open_paren]
            j = text.find(")" + delimiter + '"', open_paren)
            j = n if j < 0 else j + len(delimiter) + 2
            clear(i, j)
            i = j
        elif c == '"' or (c == "'" and not (i > 0 and text[i - 1].isalnum())):
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            clear(i, j + 1)
            i = j + 1
        else:
            i += 1
    return "".join(out)


def header_start(code, begin, end):
    """Offset of the first code character in code[begin:end], past any
    access specifier."""
    header = code[begin:end]
    match = ACCESS.match(header)
    skip = match.end() if match else 0
    stripped = len(header) - len(header[skip:].lstrip())
    return begin + stripped


def top_level(header):
    """The header without what is inside (), <> and [] pairs."""
    depth, kept = 0, []
    for c in header:
        if c in "([":
            depth += 1
        elif c in ")]":
            depth -= 1
        elif depth == 0:
            kept.append(c)
    return "".join(kept)


def is_function_header(header):
    """True if header (all since the last ';', '{' or '}' of its scope) is
    what precedes a function body."""
    head = header.strip()
    if not head or "(" not in head:
        return False
    if SCOPE_KEYWORDS.search(re.sub(r"template\s*<[^{;]*?>", "", top_level(head))):
        return False
    if TRAILER.search(head):
        return True
    return ctor_body_follows(head)


def ctor_body_follows(head):
    """True if head is a constructor's signature and initializer list whose
    last initializer is complete, e.g. `A::A(int x) : x_(x), y_{1}`."""
    close = matching_close(head)
    if close < 0:
        return False
    rest = head[close + 1:].lstrip()
    return (rest.startswith(":") and not rest.startswith("::") and
            rest.rstrip().endswith((")", "}")))


def matching_close(head):
    """Offset of the ')' that closes head's first '(' or -1."""
    depth = 0
    for k, c in enumerate(head):
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                return k
    return -1


def function_name(header):
    """The identifier before the parameter list (TEST(A, B) names itself)."""
    head = " ".join(header.split())
    operator = re.search(r"([\w:]*operator\s*(?:\(\)|[^\s(]+))\s*\(", head)
    if operator:
        return operator.group(1).replace(" ", "")
    paren = head.find("(")
    match = re.search(r"([~\w:]+)\s*$", head[:paren])
    name = match.group(1) if match else "?"
    if re.fullmatch(r"(TEST|TEST_F|TEST_P|TYPED_TEST)", name):
        close = matching_close(head)
        name += head[paren:close + 1].replace(" ", "")
    return name


def functions(text):
    """(first_line, last_line, name) of each function in the text."""
    code = blank_out(text)
    # Each open brace: (kind, header_begin). Kinds: "scope" (namespace,
    # class, ...), "function", "nested" (inside a function or an
    # initializer), "member" (a constructor's member initializer).
    stack = []
    parens = 0
    last_boundary = 0  # offset after the last ';', '{' or '}' of this scope
    found = []
    for k, c in enumerate(code):
        if c in "([":
            parens += 1
        elif c in ")]":
            parens -= 1
        elif c == ";" and parens == 0:
            last_boundary = k + 1
        elif c == "{":
            stack.append(open_brace(stack, parens, code, last_boundary, k))
            if stack[-1][0] in ("scope", "function"):
                last_boundary = k + 1
        elif c == "}" and stack:
            kind, begin = stack.pop()
            if kind == "function":
                first = code.count("\n", 0, begin) + 1
                last = code.count("\n", 0, k) + 1
                found.append((first, last, function_name(code[begin:k])))
            if kind in ("scope", "function"):
                last_boundary = k + 1
    return found


def open_brace(stack, parens, code, last_boundary, k):
    """The stack entry for the '{' at offset k."""
    if (stack and stack[-1][0] in ("function", "nested")) or parens > 0:
        return ("nested", None)
    header = code[last_boundary:k]
    if header.rstrip().endswith("="):
        return ("nested", None)  # an initializer
    if ctor_init_pending(header):
        return ("member", None)
    if is_function_header(header):
        return ("function", header_start(code, last_boundary, k))
    return ("scope", None)


def ctor_init_pending(header):
    """True if a '{' after header initializes a member of a constructor's
    initializer list (`: x_{` or `, y_{`) rather than opening its body."""
    head = header.strip()
    close = matching_close(head)
    if close < 0:
        return False
    rest = head[close + 1:].lstrip()
    return (rest.startswith(":") and not rest.startswith("::") and
            re.search(r"[\w>]\s*$", rest) is not None)


def source_files(paths):
    for path in paths:
        if os.path.isfile(path):
            yield path
            continue
        for root, dirs, files in os.walk(path):
            dirs.sort()
            for name in sorted(files):
                if name.endswith(EXTENSIONS):
                    yield os.path.join(root, name)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--max", type=int, default=60,
                        help="longest allowed function, in lines")
    parser.add_argument("--all", action="store_true",
                        help="list every function, not only the long ones")
    parser.add_argument("--skip", action="append", default=[], metavar="FILE",
                        help="a file to leave out (repeatable)")
    parser.add_argument("paths", nargs="*", default=["src"])
    args = parser.parse_args(argv)
    skipped = {os.path.normpath(path) for path in args.skip}
    rows = []
    for path in source_files(args.paths):
        if os.path.normpath(path) in skipped:
            continue
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        for first, last, name in functions(text):
            rows.append((last - first + 1, path, first, last, name))
    rows.sort(key=lambda row: (-row[0], row[1], row[2]))
    over = [row for row in rows if row[0] > args.max]
    for length, path, first, last, name in (rows if args.all else over):
        print("%4d %s:%d-%d %s" % (length, path, first, last, name))
    print("%d functions, %d longer than %d lines" %
          (len(rows), len(over), args.max), file=sys.stderr)
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
