#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Stock PatchMatch's measured results per suite scene, kept in the
repository so that a machine without a GPU still shows stock's row.

Stock COLMAP does not change, but the scenes might: each record holds a
checksum of the rendered scene it was measured on, and a record whose
checksum differs from the scene rendered here is stale, never shown as if
it still held.

    stock_baselines.py extract --suite default --suite_output OUT \\
        --card "NVIDIA H100 80GB HBM3" --commit abc1234 [--gen_flags '...'] \\
        [--baselines benchmark/baselines]
    stock_baselines.py checksum SCENE_DIR

Layout: BASELINES/<suite>/<width>x<height>/<scene>.json (see README.md
beside them). Standard library only.
"""

import argparse
import datetime
import hashlib
import json
import shlex
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run_benchmark as rb  # noqa: E402

BASELINE_ROOT = Path(__file__).resolve().parent / "baselines"
FORMAT_VERSION = 1
METHOD = "stock"


def scene_checksum(scene):
    """sha256 over every file of a rendered scene: its relative path and
    bytes, in sorted order, so that any change of the scene changes it."""
    digest = hashlib.sha256()
    scene = Path(scene)
    for path in sorted(p for p in scene.rglob("*") if p.is_file()):
        digest.update(str(path.relative_to(scene)).encode() + b"\0")
        with open(path, "rb") as handle:
            for block in iter(lambda: handle.read(1 << 20), b""):
                digest.update(block)
        digest.update(b"\0")
    return digest.hexdigest()


def scene_size(scene):
    """'WxH' of a generated scene, from the options in its gt/scene.json."""
    options = json.loads((Path(scene) / "gt" / "scene.json").read_text())[
        "options"]
    return "%dx%d" % (options["width"], options["height"])


def record_path(root, suite, size, scene_name):
    return Path(root) / suite / size / (scene_name + ".json")


def compact_evaluation(evaluation):
    """The dvp_evaluate report without what points at files elsewhere."""
    return {k: v for k, v in evaluation.items()
            if k not in ("previews", "workspace_path", "fused_path",
                         "scene_path")}


def make_record(suite, scene, scene_dir, result, card, commit, gen_flags):
    return {
        "format": FORMAT_VERSION, "method": METHOD, "suite": suite,
        "scene": scene.name, "size": scene_size(scene_dir),
        "generator_flags": scene.args + gen_flags,
        "scene_sha256": scene_checksum(scene_dir),
        "card": card, "commit": commit,
        "date": datetime.date.today().isoformat(),
        "kernel_flags": result.get("kernel_flags", []),
        "kernel_seconds": result.get("kernel_seconds"),
        "peak_gpu_mib": result.get("peak_gpu_mib"),
        "fused_points": result.get("fused_points"),
        "evaluation": compact_evaluation(result["evaluation"]),
    }


def stock_result(suite_output, scene_name):
    """Stock's finished result on one scene of a suite run, or None."""
    return rb.load_finished(Path(suite_output) / scene_name / METHOD /
                            rb.RESULT_FILE)


def extract(scenes, suite, suite_output, card, commit, gen_flags, root):
    """Writes one record per generated scene that stock finished; returns
    the paths written."""
    written = []
    for scene in scenes:
        if scene.kind != "gen":
            continue
        scene_dir = Path(suite_output) / "scenes" / scene.name
        result = stock_result(suite_output, scene.name)
        if result is None or not (scene_dir / "gt" / "scene.json").is_file():
            continue
        record = make_record(suite, scene, scene_dir, result, card, commit,
                             gen_flags)
        path = record_path(root, suite, record["size"], scene.name)
        path.parent.mkdir(parents=True, exist_ok=True)
        rb.write_atomically(path, json.dumps(record, indent=1) + "\n")
        written.append(path)
    return written


class Lookup:
    """Finds the record of a locally rendered scene and checks it still
    describes that scene. Checksums are cached per scene directory."""

    def __init__(self, root, suite):
        self.root = Path(root) if root else None
        self.suite = suite
        self.used = []    # (scene name, record)
        self.stale = []   # (scene name, why)

    def find(self, scene_name, scene_dir):
        if self.root is None:
            return None
        try:
            path = record_path(self.root, self.suite, scene_size(scene_dir),
                               scene_name)
            record = json.loads(path.read_text())
        except (OSError, ValueError, KeyError, TypeError):
            return None  # not rendered here, or no record of its size
        if record.get("format") != FORMAT_VERSION:
            self.stale.append((scene_name, "%s has format %s, not %d" % (
                path, record.get("format"), FORMAT_VERSION)))
            return None
        if record.get("scene_sha256") != scene_checksum(scene_dir):
            self.stale.append((scene_name, "%s was measured on another "
                               "rendering of the scene (checksum differs)"
                               % path))
            return None
        self.used.append((scene_name, record))
        return record

    def notes(self):
        lines = []
        if self.used:
            cards = sorted({r.get("card") or "?" for _, r in self.used})
            commits = sorted({r.get("commit") or "?" for _, r in self.used})
            lines.append("- %s on %d scenes from %s/%s (not run here; "
                         "measured on %s, commit %s)" % (
                             METHOD, len(self.used), self.root, self.suite,
                             ", ".join(cards), ", ".join(commits)))
        for name, why in self.stale:
            lines.append("- %s baseline of %s is stale: %s" % (
                METHOD, name, why))
        return lines


def as_method_result(record):
    """A record in the shape of run_benchmark.py's per-method result."""
    return {"name": METHOD, "kind": METHOD, "status": "ok",
            "kernel_seconds": record.get("kernel_seconds"),
            "peak_gpu_mib": record.get("peak_gpu_mib"),
            "fused_points": record.get("fused_points"),
            "evaluation": record.get("evaluation"),
            "baseline_card": record.get("card")}


def parse_args(argv):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    ex = sub.add_parser("extract", help="write records from a suite run")
    ex.add_argument("--suite", required=True)
    ex.add_argument("--suite_output", required=True, type=Path)
    ex.add_argument("--card", required=True)
    ex.add_argument("--commit", default="")
    ex.add_argument("--gen_flags", type=shlex.split, default=[])
    ex.add_argument("--baselines", type=Path, default=BASELINE_ROOT)
    ck = sub.add_parser("checksum", help="print a rendered scene's checksum")
    ck.add_argument("scene", type=Path)
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    if args.command == "checksum":
        print(scene_checksum(args.scene))
        return 0
    import run_suite  # here: run_suite imports this module
    try:
        scenes = run_suite.read_suite(args.suite)
    except rb.BenchmarkError as error:
        print("stock_baselines.py: %s" % error, file=sys.stderr)
        return 2
    suite = run_suite.suite_name(args.suite)
    written = extract(scenes, suite, args.suite_output, args.card,
                      args.commit, args.gen_flags, args.baselines)
    for path in written:
        print("wrote %s" % path)
    if not written:
        print("stock_baselines.py: no finished stock result in %s"
              % args.suite_output, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
