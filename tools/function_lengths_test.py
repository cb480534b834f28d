#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Tests of tools/function_lengths.py on the C++ it must not misread."""

import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import function_lengths  # noqa: E402


def spans(code):
    """{name: (first_line, last_line)} of the functions in code."""
    return {name: (first, last) for first, last, name in
            function_lengths.functions(textwrap.dedent(code).lstrip("\n"))}


class FunctionLengthsTest(unittest.TestCase):

    def test_free_function_with_a_multi_line_signature(self):
        self.assertEqual(spans("""
            template <typename T>
            int Sum(const T& a,
                    const T& b) {
              return a + b;
            }
            """), {"Sum": (1, 5)})

    def test_braces_in_comments_strings_and_characters_do_not_count(self):
        self.assertEqual(spans("""
            void F() {
              // }
              /* } { */
              const char* s = "}{";
              const char* r = R"x(}")x";
              char c = '}';
            }
            void G() {}
            """), {"F": (1, 7), "G": (8, 8)})

    def test_methods_defined_in_a_class(self):
        self.assertEqual(spans("""
            namespace ns {
            class A : public B {
             public:
              A(int x) : x_{x}, y_(x) {
                Init();
              }
              int X() const { return x_; }
             private:
              int x_ = 0;
              std::vector<int> v_ = {1, 2};
            };
            }  // namespace ns
            """), {"A": (4, 6), "X": (7, 7)})

    def test_lambdas_and_blocks_belong_to_their_function(self):
        self.assertEqual(spans("""
            void F() {
              auto f = [](int x) {
                if (x) { return 1; }
                return 0;
              };
              struct Local { int G() { return 2; } };
            }
            """), {"F": (1, 7)})

    def test_tests_initializers_and_macros(self):
        self.assertEqual(spans("""
            #define BODY(x) { return x; }
            const int kTable[] = {1, 2, 3};
            enum class E : int { kA, kB };
            TEST(Suite, Case) {
              EXPECT_EQ(1, 1);
            }
            bool operator==(const A& a, const A& b) { return a.x == b.x; }
            """), {"TEST(Suite,Case)": (4, 6), "operator==": (7, 7)})

    def test_exit_status_says_whether_a_function_is_too_long(self):
        with tempfile.TemporaryDirectory() as folder:
            path = write_five_line_function(folder)
            long = run_tool(folder, "--max", "4")
            short = run_tool(folder, "--max", "5")
        self.assertEqual(long.returncode, 1)
        self.assertIn("5 %s:1-5 F" % path, long.stdout)
        self.assertEqual(short.returncode, 0)
        self.assertEqual(short.stdout, "")

    def test_a_skipped_file_is_left_out(self):
        with tempfile.TemporaryDirectory() as folder:
            path = write_five_line_function(folder)
            run = run_tool(folder, "--max", "4", "--skip", path)
        self.assertEqual(run.returncode, 0)
        self.assertEqual(run.stdout, "")


def write_five_line_function(folder):
    """folder/a.cc holding one function of five lines; its path."""
    path = os.path.join(folder, "a.cc")
    with open(path, "w") as f:
        f.write("void F() {\n" + "  x();\n" * 3 + "}\n")
    return path


def run_tool(folder, *flags):
    tool = os.path.join(os.path.dirname(os.path.abspath(__file__)), "function_lengths.py")
    return subprocess.run([sys.executable, tool] + list(flags) + [folder],
                          capture_output=True, text=True)


if __name__ == "__main__":
    unittest.main()
