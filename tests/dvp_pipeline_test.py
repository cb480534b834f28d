#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""End-to-end test of the DVP pipeline on the CPU backend (issue: kernel).

Renders the `tiny` benchmark scene, runs dvp_prior_extractor +
dvp_patch_match_stereo + stock stereo_fusion through benchmark/run_benchmark.py
for the full method and with anchors off, and checks:
  * the fused cloud's F1 at 2 cm clears a floor that the method without
    anchors does not;
  * anchors raise the textureless completeness.
The numbers are printed, so that ctest's output reports them.

Usage: dvp_pipeline_test.py <build_dir> <work_dir>
"""
import json
import shutil
import subprocess
import sys
from pathlib import Path

# Measured on the CPU backend (the kernel is deterministic for a given build;
# stock fusion varies by a few tenths): full method 35.5, anchors off 21.9
# (2026-12-13). The floor sits between them.
F1_FLOOR = 28.0
MIN_TEXTURELESS_GAIN = 3.0


def main():
    build, work = Path(sys.argv[1]), Path(sys.argv[2])
    repo = Path(__file__).resolve().parent.parent
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    scene = work / "scene"
    subprocess.run([str(build / "bin" / "dvp_make_scene"), "--preset", "tiny",
                    "--output_path", str(scene)], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run([sys.executable, str(repo / "benchmark" / "run_benchmark.py"),
                    "--scene", str(scene), "--output", str(work / "results"),
                    "--colmap", str(build / "bin" / "colmap"),
                    "--evaluate", str(build / "bin" / "dvp_evaluate"),
                    "--num_preview_views", "0",
                    "--method", "dvp=dvp --DvpPatchMatchStereo.backend cpu",
                    "--method", "no_anchors=dvp --DvpPatchMatchStereo.backend cpu "
                                "--DvpPatchMatchStereo.use_anchors 0"],
                   check=True)
    results = json.loads((work / "results" / "results.json").read_text())
    headline = {}
    for m in results["methods"]:
        if m["status"] != "ok":
            print(f"FAIL: method {m['name']} did not run: {m['message']}")
            return 1
        headline[m["name"]] = m["evaluation"]["headline"]
    full, off = headline["dvp"], headline["no_anchors"]
    print(f"F1 at 2 cm: dvp {full['f1']:.2f}, without anchors {off['f1']:.2f} "
          f"(floor {F1_FLOOR})")
    print(f"textureless completeness at 2 cm: dvp {full['textureless_completeness']:.2f}, "
          f"without anchors {off['textureless_completeness']:.2f}")
    ok = True
    if not full["f1"] >= F1_FLOOR:
        print("FAIL: the full method's F1 is below the floor")
        ok = False
    if not off["f1"] < F1_FLOOR:
        print("FAIL: without anchors the F1 clears the floor too: the floor tests nothing")
        ok = False
    if not (full["textureless_completeness"] >=
            off["textureless_completeness"] + MIN_TEXTURELESS_GAIN):
        print("FAIL: anchors do not raise textureless completeness")
        ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
