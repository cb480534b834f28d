#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Runs stock COLMAP and DVP-MVS flag sets side by side on one scene.

Each method gets its own copy of the scene's dense workspace, runs its
patch-match command (timed, with the GPU memory peak sampled), then stock
`colmap stereo_fusion`, then `dvp_evaluate`. One markdown table compares
them; results.json keeps everything, side_by_side/<view>.png shows the maps.

A method is NAME=KIND [FLAGS...], KIND being
  stock   colmap patch_match_stereo --workspace_path W --workspace_format
          COLMAP --PatchMatchStereo.geom_consistency true FLAGS
  dvp     colmap dvp_prior_extractor --workspace_path W <--DvpPriors.* FLAGS>
          colmap dvp_patch_match_stereo --workspace_path W
          --workspace_format COLMAP <the other FLAGS>
  openmvs OpenMVS 2.3 (a peer, not part of the project) through
          shared/peers/openmvs/run_openmvs.sh, --openmvs_repeats times;
          FLAGS are DensifyPointCloud's own, but for the runner's
          --repeats N, --resolution_level L and --max_threads T
`dvp:NAME FLAGS` is short for NAME=dvp FLAGS. Flags for the runner itself:
  --no_priors          skip dvp_prior_extractor
  --input_type TYPE    fuse and evaluate geometric or photometric maps
                       (default: --input_type of the runner, or photometric
                       when the flags turn geom_consistency off)
Standard library only.
"""

import argparse
import datetime
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
PRESET_DIR = Path(__file__).resolve().parent / "presets"
KINDS = ("stock", "dvp", "openmvs")
PRIOR_PREFIX = "--DvpPriors."
# Options both DVP commands read (--Dvp.paper_configuration): to both.
SHARED_PREFIX = "--Dvp."
# A method's flags of stock stereo_fusion go to its fusion, not its kernel:
# fusion settings are the user's to choose, for stock and DVP alike.
FUSION_PREFIX = "--StereoFusion."
NAME_PATTERN = re.compile(r"^[A-Za-z0-9_.-]+$")
WORKSPACE_MARKER = ".dvp_benchmark_workspace"
RESULT_FILE = "result.json"
INPUT_TYPES = ("geometric", "photometric")
FALSE_WORDS = ("0", "false", "False", "FALSE", "no", "off")
# Tolerances (metres) of the table; the evaluator reports more.
TABLE_TOLERANCES = (0.02, 0.10)
# OpenMVS is a peer the machines may lack: the benchmark finds it here (or
# where --openmvs_dir / DVP_OPENMVS_DIR say) and never needs it otherwise.
OPENMVS_ENV = "DVP_OPENMVS_DIR"
OPENMVS_DEFAULT_DIR = REPO_ROOT.parent / "shared" / "peers" / "openmvs"
# The runner's own flags of an openmvs method, with their least values.
OPENMVS_OPTIONS = {"--repeats": 1, "--resolution_level": 0,
                   "--max_threads": 0}
# DensifyPointCloud flags that run_openmvs.sh sets itself (a second one
# would make DensifyPointCloud refuse the command line), and what sets them.
OPENMVS_SCRIPT_FLAGS = {"--resolution-level": "--resolution_level",
                        "--max-threads": "--max_threads",
                        "--max-resolution": "the runner's --max_image_size",
                        "--input-file": None, "--output-file": None}


class BenchmarkError(Exception):
    """Bad input: the message names the file or flag and the fix."""


class Method:
    def __init__(self, name, kind, prior_flags, kernel_flags, run_priors,
                 input_type, source, options=None):
        self.name = name
        self.kind = kind
        self.prior_flags = prior_flags    # list of argv tokens
        self.kernel_flags = kernel_flags  # list of argv tokens
        self.run_priors = run_priors
        self.input_type = input_type      # None: the runner's default
        self.source = source
        # openmvs: the runner's flags given ({"repeats": 5, ...}); the
        # others are unset until run (defaults of the runner).
        self.options = options or {}
        self.fusion_flags = []            # --StereoFusion.* argv tokens

    def __repr__(self):
        return "Method(%r, %r, priors=%r, kernel=%r)" % (
            self.name, self.kind, self.prior_flags, self.kernel_flags)


def group_flags(tokens, source):
    """Splits argv tokens into [flag, value...] groups."""
    groups = []
    for token in tokens:
        if token.startswith("--"):
            groups.append([token])
        elif groups:
            groups[-1].append(token)
        else:
            raise BenchmarkError(
                "%s: '%s' is not a flag; flags look like --Section.option "
                "value" % (source, token))
    return groups


def flag_name(group):
    return group[0].split("=", 1)[0]


def flag_value(group):
    if "=" in group[0]:
        return group[0].split("=", 1)[1]
    return group[1] if len(group) > 1 else None


def parse_method_spec(spec, source="--method"):
    """Parses 'NAME=KIND FLAGS...' or 'KIND[:NAME] FLAGS...'."""
    try:
        tokens = shlex.split(spec, comments=False)
    except ValueError as error:
        raise BenchmarkError("%s: %s in '%s'" % (source, error, spec))
    if not tokens:
        raise BenchmarkError("%s: empty method" % source)
    head = tokens[0]
    if "=" in head:
        name, kind = head.split("=", 1)
    else:
        kind, name = head, None
    if ":" in kind:
        kind, kind_name = kind.split(":", 1)
        name = name or kind_name
    name = name or kind
    if kind not in KINDS:
        raise BenchmarkError(
            "%s: unknown method kind '%s' in '%s'; use NAME=stock, "
            "NAME=dvp or NAME=openmvs followed by flags" % (source, kind, spec))
    if not NAME_PATTERN.match(name):
        raise BenchmarkError(
            "%s: method name '%s' may use letters, digits, '_', '-', '.' "
            "only (it names a folder)" % (source, name))
    if kind == "openmvs":
        return parse_openmvs_flags(name, tokens[1:], source)

    run_priors = kind == "dvp"
    input_type = None
    prior_flags, kernel_flags, fusion_flags = [], [], []
    geom_off = False
    for group in group_flags(tokens[1:], source):
        name_part = flag_name(group)
        if name_part == "--no_priors":
            run_priors = False
            continue
        if name_part == "--input_type":
            input_type = flag_value(group)
            if input_type not in INPUT_TYPES:
                raise BenchmarkError(
                    "%s: --input_type must be geometric or photometric, not "
                    "'%s'" % (source, input_type))
            continue
        if name_part.endswith(".geom_consistency"):
            geom_off = flag_value(group) in FALSE_WORDS
        if name_part.startswith(PRIOR_PREFIX):
            if kind == "stock":
                raise BenchmarkError(
                    "%s: %s is a DVP prior flag; stock COLMAP has no priors"
                    % (source, name_part))
            prior_flags.extend(group)
        elif name_part.startswith(SHARED_PREFIX):
            if kind == "stock":
                raise BenchmarkError(
                    "%s: %s is a DVP flag; stock COLMAP has no such option"
                    % (source, name_part))
            prior_flags.extend(group)
            kernel_flags.extend(group)
        elif name_part.startswith(FUSION_PREFIX):
            fusion_flags.extend(group)
        else:
            kernel_flags.extend(group)
    if input_type is None and geom_off:
        input_type = "photometric"
    method = Method(name, kind, prior_flags, kernel_flags, run_priors,
                    input_type, source)
    method.fusion_flags = fusion_flags
    return method


def parse_openmvs_flags(name, tokens, source):
    """An openmvs method: the runner's --repeats, --resolution_level and
    --max_threads, and DensifyPointCloud flags (its kernel_flags)."""
    options, densify = {}, []
    for group in group_flags(tokens, source):
        flag = flag_name(group)
        if flag in OPENMVS_OPTIONS:
            value = flag_value(group)
            extra = group[1:] if "=" in group[0] else group[2:]
            try:
                number = int(value)
            except (TypeError, ValueError):
                number = None
            if number is None or extra or number < OPENMVS_OPTIONS[flag]:
                raise BenchmarkError(
                    "%s: %s takes one integer of at least %d, not %s"
                    % (source, flag, OPENMVS_OPTIONS[flag],
                       " ".join(group[1:]) or "nothing"))
            options[flag[2:]] = number
            continue
        if flag in ("--no_priors", "--input_type") or "." in flag:
            # COLMAP's --Section.option flags and the runner's map flags
            # have no meaning for OpenMVS, which writes no COLMAP maps.
            raise BenchmarkError(
                "%s: %s is not for an openmvs method; it takes --repeats N, "
                "--resolution_level L, --max_threads T and DensifyPointCloud "
                "flags" % (source, flag))
        if flag in OPENMVS_SCRIPT_FLAGS:
            instead = OPENMVS_SCRIPT_FLAGS[flag]
            raise BenchmarkError(
                "%s: run_openmvs.sh sets %s itself%s" % (
                    source, flag, "; use " + instead if instead else ""))
        for token in group:
            # run_openmvs.sh splits DENSIFY_ARGS at whitespace, unquoted.
            if not token or re.search(r"\s", token):
                raise BenchmarkError(
                    "%s: '%s': DensifyPointCloud flags and values cannot "
                    "hold whitespace (run_openmvs.sh splits them at it)"
                    % (source, token))
        densify.extend(group)
    return Method(name, "openmvs", [], densify, False, None, source, options)


def read_preset(path):
    """One method per line; blank lines and lines starting with # skipped."""
    path = Path(path)
    if not path.is_file():
        candidate = PRESET_DIR / (str(path) + ".txt")
        if candidate.is_file():
            path = candidate
        else:
            raise BenchmarkError(
                "--preset %s: no such file (nor %s); presets live in %s"
                % (path, candidate, PRESET_DIR))
    methods = []
    for number, line in enumerate(path.read_text().splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        methods.append(parse_method_spec(line, "%s:%d" % (path, number)))
    return methods


def collect_methods(method_specs, presets):
    methods = []
    for preset in presets:
        methods.extend(read_preset(preset))
    for spec in method_specs:
        methods.append(parse_method_spec(spec))
    if not methods:
        methods = [parse_method_spec("stock=stock", "default"),
                   parse_method_spec("dvp=dvp", "default")]
    seen = {}
    for method in methods:
        if method.name in seen:
            raise BenchmarkError(
                "method name '%s' used twice (%s and %s); names must be "
                "unique" % (method.name, seen[method.name], method.source))
        seen[method.name] = method.source
    return methods


def parse_colmap_commands(help_text):
    """The command names that `colmap help` lists."""
    commands = set()
    in_list = False
    for line in help_text.splitlines():
        if line.strip().startswith("Available commands"):
            in_list = True
            continue
        if in_list:
            match = re.match(r"^\s+([A-Za-z0-9_]+)\s*$", line)
            if match:
                commands.add(match.group(1))
            elif line.strip():
                in_list = False
    return commands


def parse_option_names(help_text):
    """Option names (without dashes) in a command's --help output."""
    return set(re.findall(r"--([A-Za-z][A-Za-z0-9_.]*)", help_text))


def parse_nvidia_smi_values(text):
    values = []
    for line in text.splitlines():
        line = line.strip()
        if re.match(r"^\d+(\.\d+)?$", line):
            values.append(float(line))
    return values


def peak_from_samples(values, num_gpus, idle):
    """Peak of the per-sample sums over num_gpus lines, minus idle."""
    if num_gpus <= 0 or len(values) < num_gpus:
        return None
    sums = [sum(values[i:i + num_gpus])
            for i in range(0, len(values) - num_gpus + 1, num_gpus)]
    return max(0.0, max(sums) - idle)


class GpuMemorySampler:
    """Samples memory.used every 100 ms while a command runs."""

    def __init__(self, gpu_index):
        self.nvidia_smi = shutil.which("nvidia-smi")
        self.gpu_args = ["-i", str(gpu_index)] if gpu_index >= 0 else []
        self.process = None
        self.thread = None
        self.lines = []
        self.idle = 0.0
        self.num_gpus = 0
        self.peak = None

    def available(self):
        return self.nvidia_smi is not None

    def query(self, field):
        result = subprocess.run(
            [self.nvidia_smi, "--query-gpu=" + field,
             "--format=csv,noheader,nounits"] + self.gpu_args,
            capture_output=True, text=True, timeout=30)
        return result.stdout if result.returncode == 0 else ""

    def __enter__(self):
        if not self.available():
            return self
        idle = parse_nvidia_smi_values(self.query("memory.used"))
        self.num_gpus = len(idle)
        self.idle = sum(idle)
        if self.num_gpus == 0:
            return self
        self.process = subprocess.Popen(
            [self.nvidia_smi, "--query-gpu=memory.used",
             "--format=csv,noheader,nounits", "-lms", "100"] + self.gpu_args,
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)

        def read():
            for line in self.process.stdout:
                self.lines.append(line)

        self.thread = threading.Thread(target=read, daemon=True)
        self.thread.start()
        return self

    def __exit__(self, *unused):
        if self.process is None:
            return False
        self.process.terminate()
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        self.thread.join(timeout=10)
        self.peak = peak_from_samples(
            parse_nvidia_smi_values("".join(self.lines)), self.num_gpus,
            self.idle)
        return False


def run_logged(command, log_path, dry_run):
    """Runs command with output to log_path; returns (returncode, seconds)."""
    print("  $ " + " ".join(shlex.quote(str(c)) for c in command), flush=True)
    if dry_run:
        return 0, 0.0
    log_path.parent.mkdir(parents=True, exist_ok=True)
    start = time.monotonic()
    with open(log_path, "w") as log:
        log.write("$ " + " ".join(shlex.quote(str(c)) for c in command) + "\n")
        log.flush()
        try:
            returncode = subprocess.run(
                [str(c) for c in command], stdout=log,
                stderr=subprocess.STDOUT).returncode
        except OSError as error:
            log.write("cannot start: %s\n" % error)
            returncode = 127
    return returncode, time.monotonic() - start


def link_tree(source, target):
    """Hard links files (copies across file systems), folders recreated."""
    for root, dirs, files in os.walk(source):
        relative = Path(root).relative_to(source)
        (target / relative).mkdir(parents=True, exist_ok=True)
        for file_name in files:
            src = Path(root) / file_name
            dst = target / relative / file_name
            try:
                os.link(src, dst)
            except OSError:
                shutil.copy2(src, dst)


def check_scene(scene):
    for needed in ("images", "sparse"):
        if not (scene / needed).is_dir():
            raise BenchmarkError(
                "%s has no %s/; give a COLMAP dense workspace (the output "
                "of colmap image_undistorter) or a dvp_make_scene scene"
                % (scene, needed))
    if not (scene / "stereo" / "patch-match.cfg").is_file():
        raise BenchmarkError(
            "%s has no stereo/patch-match.cfg; run colmap "
            "image_undistorter --output_type COLMAP to make a dense "
            "workspace" % scene)


def prepare_workspace(scene, workspace):
    """A fresh copy: images (hard links), sparse, stereo/*.cfg, mono_depth."""
    if workspace.exists():
        if not (workspace / WORKSPACE_MARKER).exists():
            raise BenchmarkError(
                "%s exists and was not made by run_benchmark.py; remove it "
                "or choose another --output" % workspace)
        shutil.rmtree(workspace)
    workspace.mkdir(parents=True)
    (workspace / WORKSPACE_MARKER).write_text(
        "made by benchmark/run_benchmark.py from %s\n" % scene)
    link_tree(scene / "images", workspace / "images")
    shutil.copytree(scene / "sparse", workspace / "sparse")
    stereo = workspace / "stereo"
    for folder in ("depth_maps", "normal_maps", "consistency_graphs"):
        (stereo / folder).mkdir(parents=True)
    for config in sorted((scene / "stereo").glob("*.cfg")):
        shutil.copy2(config, stereo / config.name)
    if (scene / "mono_depth").is_dir():
        link_tree(scene / "mono_depth", workspace / "mono_depth")


class Colmap:
    """The colmap binary: which commands it has, which options they take."""

    def __init__(self, path):
        self.path = Path(path)
        self.commands = set()
        self.error = None
        self._options = {}
        if not self.path.is_file():
            self.error = "colmap binary %s not found (build it or pass " \
                         "--colmap)" % self.path
            return
        try:
            result = subprocess.run([str(self.path), "help"],
                                    capture_output=True, text=True,
                                    timeout=60)
            self.commands = parse_colmap_commands(result.stdout)
        except (OSError, subprocess.TimeoutExpired) as error:
            self.error = "cannot run %s help: %s" % (self.path, error)

    def has(self, command):
        return command in self.commands

    def options(self, command):
        if command not in self._options:
            try:
                result = subprocess.run(
                    [str(self.path), command, "--help"],
                    capture_output=True, text=True, timeout=60)
                text = result.stdout + result.stderr
            except (OSError, subprocess.TimeoutExpired):
                text = ""
            self._options[command] = parse_option_names(text)
        return self._options[command]


class OpenMvs:
    """The OpenMVS peer: run_openmvs.sh and bin/{InterfaceCOLMAP,
    DensifyPointCloud} in one folder. `error` says in one line why it
    cannot run (None when it can), so that a machine without it reports the
    method "not available" instead of failing."""

    BINARIES = ("InterfaceCOLMAP", "DensifyPointCloud")

    def __init__(self, folder):
        self.folder = Path(folder)
        self.script = self.folder / "run_openmvs.sh"
        self.bin = self.folder / "bin"
        self.error = self.probe()

    def probe(self):
        where = " (--openmvs_dir or %s; see shared/peers/README.md)" % \
            OPENMVS_ENV
        for path in [self.script] + [self.bin / b for b in self.BINARIES]:
            if not path.is_file() or not os.access(path, os.X_OK):
                return "OpenMVS not found: no executable %s%s" % (path, where)
        densify = self.bin / "DensifyPointCloud"
        # The binaries are there but may lack their shared libraries (the
        # Debian runtime packages): start one. OpenMVS writes a log file into
        # its working folder even for --help, hence the temporary folder.
        with tempfile.TemporaryDirectory() as folder:
            try:
                result = subprocess.run(
                    [str(densify), "--help"], cwd=folder, capture_output=True,
                    text=True, timeout=60)
            except (OSError, subprocess.TimeoutExpired) as error:
                return "cannot start %s: %s" % (densify, error)
        text = result.stdout + result.stderr
        if result.returncode in (126, 127) or \
                "error while loading shared libraries" in text:
            first = next((line.strip() for line in text.splitlines()
                          if line.strip()), "exit status %d" % result.returncode)
            return "%s cannot start (%s); install the runtime packages of " \
                   "shared/peers/README.md" % (densify, first)
        return None


def passthrough_flags(colmap, command, user_flags, settings):
    """--X.max_image_size / --X.gpu_index for the options `command` lists,
    unless the method's own flags set them."""
    user_names = {flag_name(g)[2:] for g in group_flags(user_flags, command)}
    user_suffixes = {name.rsplit(".", 1)[-1] for name in user_names}
    flags = []
    options = colmap.options(command)
    for suffix, value in settings:
        if value is None or suffix in user_suffixes:
            continue
        matches = sorted(o for o in options if o.endswith("." + suffix))
        if not matches:
            print("  note: %s lists no *.%s option; not passed"
                  % (command, suffix), flush=True)
        for option in matches:
            flags += ["--" + option, str(value)]
    return flags


def method_commands(method, colmap, workspace, settings, has_mono=True):
    """[(step, command)] for the patch-match part of a method."""
    base = ["--workspace_path", workspace]
    steps = []
    if method.kind == "stock":
        command = [colmap.path, "patch_match_stereo"] + base + [
            "--workspace_format", "COLMAP"]
        names = {flag_name(g) for g in group_flags(method.kernel_flags, "")}
        if "--PatchMatchStereo.geom_consistency" not in names:
            command += ["--PatchMatchStereo.geom_consistency", "true"]
        command += passthrough_flags(colmap, "patch_match_stereo",
                                     method.kernel_flags, settings)
        steps.append(("kernel", command + method.kernel_flags))
        return steps
    kernel = [colmap.path, "dvp_patch_match_stereo"] + base + [
        "--workspace_format", "COLMAP"] + passthrough_flags(
            colmap, "dvp_patch_match_stereo", method.kernel_flags, settings)
    bootstrap = method.run_priors and not has_mono
    if bootstrap:
        # No monocular depth (real photographs): the prior's coarse depth
        # comes from a first, photometric-only DVP run without priors.
        steps.append(("bootstrap", kernel + [
            "--DvpPatchMatchStereo.geom_consistency", "0"]))
    if method.run_priors:
        steps.append(("priors", [colmap.path, "dvp_prior_extractor"] + base +
                      passthrough_flags(colmap, "dvp_prior_extractor",
                                        method.prior_flags, settings) +
                      method.prior_flags))
    overwrite = ["--DvpPatchMatchStereo.overwrite", "1"] if bootstrap else []
    steps.append(("kernel", kernel + overwrite + method.kernel_flags))
    return steps


def openmvs_settings(method, args):
    """The effective runner settings of an openmvs method."""
    return {"repeats": method.options.get("repeats", args.openmvs_repeats),
            "resolution_level": method.options.get("resolution_level", 0),
            "max_threads": method.options.get("max_threads", 0)}


def openmvs_command(method, args, openmvs, workspace, run_dir):
    """run_openmvs.sh on the method's workspace copy, through env(1) so that
    its settings show in the log and in results.json."""
    settings = openmvs_settings(method, args)
    # OPENMVS_BIN pinned to the folder probed, whatever the caller's
    # environment says; the script reads only DENSE (images/, sparse/).
    env = ["OPENMVS_BIN=%s" % openmvs.bin,
           "THREADS=%d" % settings["max_threads"],
           "DENSIFY_ARGS=%s" % " ".join(method.kernel_flags)]
    if args.max_image_size is not None:
        # OpenMVS's --max-resolution caps the long side as *.max_image_size
        # does; without it the script never scales down.
        env.append("MAX_RES=%d" % args.max_image_size)
    if Path(args.colmap).is_file():
        env.append("COLMAP=%s" % args.colmap)  # .bin models to text
    return ["env"] + env + [openmvs.script, workspace, run_dir,
                            str(settings["resolution_level"])]


def evaluate_command(args, scene, workspace, input_type, output_json,
                     fused_path=None):
    command = [args.evaluate, "--scene_path", scene, "--workspace_path",
               workspace, "--input_type", input_type]
    if fused_path is not None:
        command += ["--fused_path", fused_path]
    command += ["--output_json", output_json]
    if args.num_threads:
        command += ["--num_threads", str(args.num_threads)]
    return command


def median_run(runs):
    """Index of the run with the median F1 2 cm: the middle one, the lower
    of the two middle ones for an even count (so it is a run that happened,
    not an average of two). Without ground truth (F1 None), by points."""
    key = "f1" if all(r.get("f1") is not None for r in runs) else "points"
    order = sorted(range(len(runs)),
                   key=lambda i: (runs[i].get(key) or 0, i))
    return order[(len(runs) - 1) // 2], key


def summarize_repeats(runs):
    """Mean and [min, max] of each run's numbers, and the headline run."""
    summary = {"count": len(runs), "runs": runs, "mean": {}, "range": {}}
    for key in ("f1", "f1_wide", "textureless_completeness",
                "densify_seconds", "import_seconds", "points",
                "peak_rss_mb"):
        values = [r.get(key) for r in runs if r.get(key) is not None]
        summary["mean"][key] = sum(values) / len(values) if values else None
        summary["range"][key] = [min(values), max(values)] if values else None
    index, key = median_run(runs)
    summary["headline_run"] = runs[index]["run"]
    summary["headline_rule"] = "median " + (
        "F1 2 cm" if key == "f1" else "fused points")
    return summary


def link_or_copy(source, target):
    if target.exists() or target.is_symlink():
        target.unlink()
    try:
        os.link(source, target)
    except OSError:
        shutil.copy2(source, target)


def not_available(result, message):
    """Marks a method that cannot run on this machine, in one line."""
    result.update(status="not available", message=message)
    print("  not available: " + message, flush=True)
    return result


def run_openmvs_method(method, args, openmvs, scene, workspace, result):
    """OpenMVS `repeats` times on the method's workspace, each cloud scored;
    the headline is the run with the median F1 (OpenMVS is not
    deterministic: three identical runs of one room spanned 1.4 to 3.8
    F1 points at 2 cm, benchmark/README.md)."""
    settings = openmvs_settings(method, args)
    result.update(openmvs=settings, import_seconds=None, peak_rss_mb=None,
                  depth_maps="none: OpenMVS writes no COLMAP depth maps, so "
                  "the depth-map metrics are n/a")
    if openmvs is None or openmvs.error:
        return not_available(result, openmvs.error if openmvs else
                             "OpenMVS not probed")
    if not args.dry_run:
        prepare_workspace(scene, workspace)
    logs = workspace / "logs"
    runs = []
    for index in range(1, settings["repeats"] + 1):
        run_dir = workspace / "runs" / ("run_%d" % index)
        command = openmvs_command(method, args, openmvs, workspace, run_dir)
        result["commands"].append([str(c) for c in command])
        log = logs / ("openmvs_run%d.log" % index)
        returncode, seconds = run_logged(command, log, args.dry_run)
        cloud, timing_json = run_dir / "openmvs.ply", \
            run_dir / "openmvs_timing.json"
        evaluation_json = run_dir / "evaluation.json"
        evaluate = evaluate_command(args, scene, workspace,
                                    result["input_type"], evaluation_json,
                                    fused_path=cloud)
        if args.dry_run:
            result["commands"].append([str(c) for c in evaluate])
            run_logged(evaluate, log, True)
            continue
        try:
            timing = json.loads(timing_json.read_text()) \
                if returncode == 0 else None
        except (OSError, ValueError):
            timing = None
        if timing is None or not cloud.is_file():
            result.update(status="failed", message=(
                "OpenMVS run %d exited with %d%s; see %s" % (
                    index, returncode, "" if returncode else
                    " without %s or %s" % (cloud.name, timing_json.name),
                    log)))
            print("  failed: " + result["message"], flush=True)
            return result
        eval_log = logs / ("evaluate_run%d.log" % index)
        result["commands"].append([str(c) for c in evaluate])
        returncode, _ = run_logged(evaluate, eval_log, False)
        if returncode != 0 or not evaluation_json.is_file():
            result.update(status="failed",
                          message="dvp_evaluate of run %d exited with %d; "
                          "see %s" % (index, returncode, eval_log))
            print("  failed: " + result["message"], flush=True)
            return result
        evaluation = json.loads(evaluation_json.read_text())
        # OpenMVS's own depth maps are most of a run's disk (57 of 66 MB on
        # 8 views at 768x480, three runs a scene) and nothing reads them;
        # its logs and full-attribute scene_dense.ply stay.
        for dmap in (run_dir / "work").glob("*.dmap"):
            dmap.unlink()
        runs.append({
            "run": index, "wall_seconds": seconds,
            "f1": metric_at(evaluation, "f1", TABLE_TOLERANCES[0]),
            "f1_wide": metric_at(evaluation, "f1", TABLE_TOLERANCES[1]),
            "textureless_completeness": metric_at(
                evaluation, "textureless_completeness", TABLE_TOLERANCES[0]),
            "densify_seconds": timing.get("densify_s"),
            "import_seconds": timing.get("import_s"),
            "points": timing.get("points"),
            "peak_rss_mb": timing.get("peak_rss_mb"),
            "cloud": str(cloud), "evaluation_json": str(evaluation_json)})
        print("  run %d: F1 2 cm %s, densify %.1f s, %s points" % (
            index, format_value(runs[-1]["f1"]),
            timing.get("densify_s") or 0.0, timing.get("points")), flush=True)
    if args.dry_run:
        result["status"] = "dry run"
        return result
    summary = summarize_repeats(runs)
    result["repeats"] = summary
    headline = runs[summary["headline_run"] - 1]
    # The headline run's cloud and report stand where every method's do,
    # so that fused.ply and evaluation.json mean the same in each folder.
    link_or_copy(Path(headline["cloud"]), workspace / "fused.ply")
    shutil.copy2(headline["evaluation_json"], workspace / "evaluation.json")
    result["evaluation"] = json.loads(
        Path(headline["evaluation_json"]).read_text())
    result["fused_points"] = result["evaluation"].get("num_fused_points")
    result.update(kernel_seconds=headline["densify_seconds"],
                  import_seconds=headline["import_seconds"],
                  peak_rss_mb=headline["peak_rss_mb"])
    return result


def run_method(method, args, colmap, scene, output, openmvs=None):
    input_type = method.input_type or args.input_type
    workspace = output / method.name
    result = {
        "name": method.name, "kind": method.kind, "source": method.source,
        "prior_flags": method.prior_flags,
        "kernel_flags": method.kernel_flags,
        "run_priors": method.run_priors, "input_type": input_type,
        "workspace": str(workspace), "status": "ok", "message": "",
        "priors_seconds": None, "kernel_seconds": None,
        "bootstrap_seconds": None,
        "fusion_seconds": None, "peak_gpu_mib": None,
        "priors_peak_gpu_mib": None, "fused_points": None,
        "evaluation": None, "commands": [],
    }
    print("== %s (%s)" % (method.name, method.kind), flush=True)
    if method.kind == "openmvs":
        # Needs no colmap command: the peer densifies, the cloud is its own.
        return run_openmvs_method(method, args, openmvs, scene, workspace,
                                  result)
    needed = ["patch_match_stereo"] if method.kind == "stock" else (
        (["dvp_prior_extractor"] if method.run_priors else []) +
        ["dvp_patch_match_stereo"])
    if colmap.error:
        return not_available(result, colmap.error)
    missing = [c for c in needed + ["stereo_fusion"] if not colmap.has(c)]
    if missing:
        return not_available(result, "colmap %s has no command %s" % (
            colmap.path, ", ".join(missing)))

    if not args.dry_run:
        prepare_workspace(scene, workspace)
    logs = workspace / "logs"
    settings = [("max_image_size", args.max_image_size),
                ("gpu_index", args.gpu_index if args.gpu_index >= 0 else None)]
    has_mono = (scene / "mono_depth").is_dir()
    for step, command in method_commands(method, colmap, workspace, settings,
                                         has_mono):
        result["commands"].append([str(c) for c in command])
        sampler = GpuMemorySampler(args.gpu_index)
        with sampler if not args.dry_run else NullContext():
            returncode, seconds = run_logged(command, logs / (step + ".log"),
                                             args.dry_run)
        result[step + "_seconds"] = seconds
        key = "peak_gpu_mib" if step == "kernel" else "priors_peak_gpu_mib"
        if step != "bootstrap":
            result[key] = sampler.peak
        if returncode != 0:
            result.update(status="failed",
                          message="%s exited with %d; see %s" % (
                              step, returncode, logs / (step + ".log")))
            print("  failed: " + result["message"], flush=True)
            return result

    fusion = [colmap.path, "stereo_fusion", "--workspace_path", workspace,
              "--workspace_format", "COLMAP", "--input_type", input_type,
              "--output_path", workspace / "fused.ply"]
    if args.max_image_size is not None:
        fusion += ["--StereoFusion.max_image_size", str(args.max_image_size)]
    fusion += method.fusion_flags
    result["commands"].append([str(c) for c in fusion])
    returncode, seconds = run_logged(fusion, logs / "fusion.log",
                                     args.dry_run)
    result["fusion_seconds"] = seconds
    if returncode != 0:
        # The depth maps are still worth scoring; the cloud counts as empty.
        result.update(status="failed",
                      message="stereo_fusion exited with %d; see %s" % (
                          returncode, logs / "fusion.log"))
        print("  failed: " + result["message"], flush=True)

    evaluation_json = workspace / "evaluation.json"
    evaluate = evaluate_command(args, scene, workspace, input_type,
                                evaluation_json)
    result["commands"].append([str(c) for c in evaluate])
    returncode, _ = run_logged(evaluate, logs / "evaluate.log", args.dry_run)
    if args.dry_run:
        result["status"] = "dry run"
        return result
    if returncode != 0 or not evaluation_json.is_file():
        result.update(status="failed",
                      message="dvp_evaluate exited with %d; see %s" % (
                          returncode, logs / "evaluate.log"))
        print("  failed: " + result["message"], flush=True)
        return result
    result["evaluation"] = json.loads(evaluation_json.read_text())
    result["fused_points"] = result["evaluation"].get("num_fused_points")
    return result


class NullContext:
    peak = None

    def __enter__(self):
        return self

    def __exit__(self, *unused):
        return False


def metric_at(evaluation, key, tolerance):
    """A cloud metric at a tolerance from a dvp_evaluate report, or None."""
    if not evaluation or not evaluation.get("cloud"):
        return None
    cloud = evaluation["cloud"]
    values = cloud.get(key)
    if values is None:
        return None
    for index, value in enumerate(cloud.get("tolerances", [])):
        if abs(value - tolerance) < 1e-9:
            return values[index]
    return None


def format_value(value, digits=2):
    """Fixed decimals; JSON gives 100 for 100.0, so ints are numbers too."""
    if value is None:
        return "n/a"
    return "%.*f" % (digits, value)


def format_count(value):
    return "n/a" if value is None else str(int(value))


def table_rows(results, has_gt):
    """(header, rows) of the results table."""
    if has_gt:
        header = ["method"]
        for tolerance in TABLE_TOLERANCES:
            cm = "%g cm" % (tolerance * 100)
            header += ["F1 " + cm, "acc " + cm, "comp " + cm]
        header += ["textureless comp 2 cm", "kernel s", "priors s",
                   "peak GPU MiB", "fused points", "status"]
    else:
        header = ["method", "coverage %", "agreement %", "kernel s",
                  "priors s", "peak GPU MiB", "fused points", "status"]
    rows = []
    for result in results:
        evaluation = result.get("evaluation")
        row = [result["name"]]
        if has_gt:
            for tolerance in TABLE_TOLERANCES:
                for key in ("f1", "accuracy", "completeness"):
                    row.append(format_value(
                        metric_at(evaluation, key, tolerance)))
            row.append(format_value(
                metric_at(evaluation, "textureless_completeness", 0.02)))
        else:
            mean = ((evaluation or {}).get("consistency") or {}).get("mean")
            row.append(format_value(mean and mean.get("coverage")))
            row.append(format_value(mean and mean.get("agreement")))
        row.append(format_value(result.get("kernel_seconds"), 1))
        # The bootstrap run (real scenes) is part of what the prior costs.
        priors = [result.get(k) for k in ("priors_seconds", "bootstrap_seconds")
                  if result.get(k) is not None]
        row.append(format_value(sum(priors) if priors else None, 1))
        peak = result.get("peak_gpu_mib")
        row.append(format_value(peak, 0) if peak is not None else "n/a")
        row.append(format_count(result.get("fused_points")))
        status = result["status"]
        if result.get("message") and status != "ok":
            status += ": " + result["message"]
        repeats = result.get("repeats")
        if status == "ok" and repeats:
            f1_range = repeats["range"].get("f1")
            status += " (median of %d runs%s)" % (
                repeats["count"], ", F1 2 cm %s–%s" % (
                    format_value(f1_range[0]), format_value(f1_range[1]))
                if f1_range else "")
        row.append(status.replace("|", "/"))
        rows.append(row)
    return header, rows


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |",
             "|" + "|".join("---" for _ in header) + "|"]
    for row in rows:
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines) + "\n"


def write_atomically(path, text):
    tmp = Path(str(path) + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def view_names(scene, has_gt):
    """Image names, sorted: from gt/depth_maps, else images/."""
    if has_gt and (scene / "gt" / "depth_maps").is_dir():
        return sorted(p.name[:-4] for p in
                      (scene / "gt" / "depth_maps").glob("*.bin"))
    images = scene / "images"
    return sorted(str(p.relative_to(images)) for p in images.rglob("*")
                  if p.is_file())


def spread(names, count):
    if not names or count <= 0:
        return []
    if count == 1 or len(names) == 1:
        return [names[0]]
    count = min(count, len(names))
    picked = []
    for i in range(count):
        name = names[i * (len(names) - 1) // (count - 1)]
        if name not in picked:
            picked.append(name)
    return picked


def compose_previews(args, scene, output, results, has_gt):
    # Methods whose maps were scored; a failed kernel has nothing to show,
    # nor has OpenMVS (no COLMAP depth maps: its column would be black).
    ran = [r for r in results if r.get("evaluation") is not None and
           r.get("kind") != "openmvs"]
    if not ran:
        return []
    views = args.preview_views or spread(view_names(scene, has_gt),
                                         args.num_preview_views)
    sheets = []
    for view in views:
        png = output / "side_by_side" / (view.replace("/", "_") + ".png")
        command = [args.evaluate, "compose", "--scene_path", scene,
                   "--views", view, "--output_png", png,
                   "--input_types", ",".join(r["input_type"] for r in ran)]
        for r in ran:
            command += ["--method", "%s=%s" % (r["name"], r["workspace"])]
        returncode, _ = run_logged(command, output / "logs" / (
            "compose_" + view.replace("/", "_") + ".log"), args.dry_run)
        if returncode == 0 and not args.dry_run:
            sheets.append({"view": view, "png": str(png),
                           "columns": (["GT" if has_gt else "image"] +
                                       [r["name"] for r in ran])})
    return sheets


def gpu_name(gpu_index):
    nvidia_smi = shutil.which("nvidia-smi")
    if not nvidia_smi:
        return None
    command = [nvidia_smi, "--query-gpu=name", "--format=csv,noheader"]
    if gpu_index >= 0:
        command += ["-i", str(gpu_index)]
    try:
        result = subprocess.run(command, capture_output=True, text=True,
                                timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None
    names = [line.strip() for line in result.stdout.splitlines()
             if line.strip()]
    return ", ".join(names) or None


def results_markdown(scene, has_gt, args, header, rows, sheets, gpu):
    lines = ["# Benchmark: %s" % scene, "",
             "- mode: %s" % ("ground truth (ETH3D-style metrics, %)" if has_gt
                             else "real scene (no gt/): view consistency"),
             "- date: %s" % datetime.datetime.now().isoformat(timespec="seconds"),
             "- colmap: %s" % args.colmap,
             "- GPU: %s" % (gpu or "n/a (no nvidia-smi)"),
             "- max_image_size: %s" % (args.max_image_size or "full"), ""]
    lines.append(markdown_table(header, rows))
    if has_gt:
        lines += [
            "F1 / acc / comp: cloud metrics of the fused cloud against "
            "gt/points.ply, cell-averaged over 1 cm voxels (two grids "
            "half a cell apart). Textureless comp: completeness over the GT "
            "points that the GT views mark textureless. Kernel and priors "
            "seconds are wall time; peak GPU memory is over the kernel, "
            "above the idle baseline.", ""]
    else:
        lines += [
            "coverage: valid pixels per depth map; agreement: valid pixels "
            "that reproject into a neighbouring view's depth within 1 % "
            "depth and 1 px.", ""]
    for sheet in sheets:
        lines += ["## %s" % sheet["view"], "",
                  "Columns: %s. Rows: depth%s." % (
                      " | ".join(sheet["columns"]),
                      ", then |error| (black: no estimate)" if has_gt else ""),
                  "", "![%s](%s)" % (sheet["view"], os.path.relpath(
                      sheet["png"], args.output)), ""]
    return "\n".join(lines)


def parse_args(argv):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("--scene", required=True, type=Path,
                        help="generated scene or COLMAP dense workspace")
    parser.add_argument("--output", required=True, type=Path)
    parser.add_argument("--method", action="append", default=[],
                        help="NAME=KIND [FLAGS...] (repeatable)")
    parser.add_argument("--preset", action="append", default=[],
                        help="preset file, or a name in benchmark/presets/")
    parser.add_argument("--colmap", type=Path,
                        default=REPO_ROOT / "build" / "bin" / "colmap")
    parser.add_argument("--evaluate", type=Path,
                        default=REPO_ROOT / "build" / "bin" / "dvp_evaluate")
    parser.add_argument("--input_type", choices=INPUT_TYPES,
                        default="geometric",
                        help="maps to fuse and evaluate (default geometric)")
    parser.add_argument("--max_image_size", type=int, default=None,
                        help="passed to the patch-match commands and fusion")
    parser.add_argument("--gpu_index", type=int, default=-1,
                        help="passed as *.gpu_index; also the GPU sampled")
    parser.add_argument("--preview_views", type=lambda s: [
        v.strip() for v in s.split(",") if v.strip()], default=None,
                        help="comma-separated image names")
    parser.add_argument("--num_preview_views", type=int, default=3)
    parser.add_argument("--num_threads", type=int, default=0,
                        help="dvp_evaluate threads (default: all)")
    parser.add_argument("--openmvs_dir", type=Path, default=Path(
        os.environ.get(OPENMVS_ENV) or OPENMVS_DEFAULT_DIR),
                        help="folder of run_openmvs.sh and bin/ (default: $%s "
                        "or ../shared/peers/openmvs beside the repository)"
                        % OPENMVS_ENV)
    parser.add_argument("--openmvs_repeats", type=int, default=3,
                        help="runs of each openmvs method (a method's own "
                        "--repeats wins); the headline is the median F1")
    parser.add_argument("--dry_run", action="store_true",
                        help="print the commands, run nothing")
    parser.add_argument("--resume", action="store_true",
                        help="reuse each method's finished result (its "
                        "workspace's result.json, same definition and "
                        "scene) instead of running it again")
    args = parser.parse_args(argv)
    if args.openmvs_repeats < 1:
        parser.error("--openmvs_repeats must be at least 1")
    args.scene = args.scene.resolve()
    args.output = args.output.resolve()
    return args


def method_definition(method, args):
    """What a finished result must match to be reused by --resume."""
    definition = {"scene": str(args.scene), "kind": method.kind,
                  "prior_flags": method.prior_flags,
                  "kernel_flags": method.kernel_flags,
                  "run_priors": method.run_priors,
                  "input_type": method.input_type or args.input_type,
                  "max_image_size": args.max_image_size,
                  "gpu_index": args.gpu_index}
    if method.kind == "openmvs":
        # Only here, so that stock and dvp results of earlier runs resume.
        definition["openmvs"] = openmvs_settings(method, args)
    if method.fusion_flags:
        definition["fusion_flags"] = method.fusion_flags  # likewise
    return definition


def load_finished(path):
    """A method's result.json when its run finished and was scored, or None."""
    try:
        result = json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return None
    if result.get("status") != "ok" or result.get("evaluation") is None:
        return None
    return result


def finished_result(method, args):
    """The method's earlier result when it finished with the same definition."""
    result = load_finished(args.output / method.name / RESULT_FILE)
    if result is None or result.get("definition") != method_definition(method, args):
        return None
    return result


def main(argv=None):
    args = parse_args(argv)
    try:
        methods = collect_methods(args.method, args.preset)
        check_scene(args.scene)
        if not args.dry_run and not args.evaluate.is_file():
            raise BenchmarkError(
                "dvp_evaluate not found at %s; build the dvp_evaluate target "
                "or pass --evaluate" % args.evaluate)
    except BenchmarkError as error:
        print("run_benchmark.py: %s" % error, file=sys.stderr)
        return 2
    has_gt = (args.scene / "gt").is_dir()
    colmap = Colmap(args.colmap)
    # Probed only when asked for: runs without it never start it.
    openmvs = OpenMvs(args.openmvs_dir) if any(
        m.kind == "openmvs" for m in methods) else None
    if not args.dry_run:
        args.output.mkdir(parents=True, exist_ok=True)

    results = []
    for method in methods:
        previous = finished_result(method, args) if args.resume else None
        if previous is not None:
            print("== %s: reusing %s (--resume)" % (
                method.name, args.output / method.name / RESULT_FILE), flush=True)
            results.append(previous)
            continue
        try:
            result = run_method(method, args, colmap, args.scene, args.output,
                                openmvs)
        except BenchmarkError as error:
            print("run_benchmark.py: %s" % error, file=sys.stderr)
            return 2
        result["definition"] = method_definition(method, args)
        if not args.dry_run and (args.output / method.name).is_dir():
            # Written as soon as the method ends, so that a run cut short
            # keeps its finished methods (--resume picks them up).
            write_atomically(args.output / method.name / RESULT_FILE,
                             json.dumps(result, indent=2) + "\n")
        results.append(result)
    sheets = compose_previews(args, args.scene, args.output, results, has_gt)
    header, rows = table_rows(results, has_gt)
    table = markdown_table(header, rows)
    print()
    print(table)
    if args.dry_run:
        return 0

    gpu = gpu_name(args.gpu_index)
    report = {
        "scene": str(args.scene), "mode": "gt" if has_gt else "real",
        "colmap": str(args.colmap), "evaluate": str(args.evaluate),
        "gpu": gpu, "input_type": args.input_type,
        "max_image_size": args.max_image_size, "gpu_index": args.gpu_index,
        "date": datetime.datetime.now().isoformat(timespec="seconds"),
        "table": {"header": header, "rows": rows},
        "methods": results, "side_by_side": sheets,
    }
    write_atomically(args.output / "results.json",
                     json.dumps(report, indent=2) + "\n")
    write_atomically(args.output / "results.md", results_markdown(
        args.scene, has_gt, args, header, rows, sheets, gpu))
    print("wrote %s and %s" % (args.output / "results.json",
                               args.output / "results.md"))
    return 1 if any(r["status"] == "failed" for r in results) else 0


if __name__ == "__main__":
    sys.exit(main())
