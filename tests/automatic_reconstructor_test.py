#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""automatic_reconstructor --dense_stereo dvp from photographs alone (#16).

Copies the photographs of a Strecha scene (no cameras, no poses) and runs
COLMAP's automatic reconstructor with DVP as its dense step on the CPU:
feature extraction and matching, mapping, undistortion, priors (coarse depth
from a photometric DVP pass, as there are no monocular maps), DVP PatchMatch,
stock fusion. Checks that every image got depth and normal maps, that the
priors exist, and that fused.ply holds points. Meshing is skipped (Delaunay
needs CGAL, which this build leaves out) to keep the test short.

Skips, saying why, where the Strecha photographs are not found: set
DVP_STRECHA_DIR, or keep them in ../shared/data/strecha beside the checkout.

Usage: automatic_reconstructor_test.py <build_dir> <work_dir>
"""
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

SCENE = "Herz-Jesus-P8"
# DVP's image size and iterations: small enough for two CPU cores in about
# a minute (240 px and 3 iterations took 225 s, 160 px and 2 took 105 s). Mapping runs on the
# photographs as the quality preset sizes them, and registers all eight.
DVP_IMAGE_SIZE = 160
DVP_ITERATIONS = 1


def strecha_dir(repo):
    given = os.environ.get("DVP_STRECHA_DIR")
    return Path(given) if given else repo.parent / "shared" / "data" / "strecha"


def ply_vertex_count(path):
    with open(path, "rb") as ply:
        for line in ply:
            if line.startswith(b"element vertex"):
                return int(line.split()[2])
            if line.strip() == b"end_header":
                break
    return 0


def main():
    build, work = Path(sys.argv[1]), Path(sys.argv[2])
    repo = Path(__file__).resolve().parent.parent
    source = strecha_dir(repo) / SCENE / "images"
    if not source.is_dir():
        print("[  SKIPPED ] no Strecha photographs at %s: set DVP_STRECHA_DIR" % source)
        return 0
    shutil.rmtree(work, ignore_errors=True)
    images = work / "images"
    shutil.copytree(source, images)
    workspace = work / "workspace"
    workspace.mkdir()
    start = time.time()
    subprocess.run([str(build / "bin" / "colmap"), "automatic_reconstructor",
                    "--workspace_path", str(workspace), "--image_path", str(images),
                    "--quality", "low", "--single_camera", "1", "--use_gpu", "0",
                    "--num_threads", "2", "--mesher", "delaunay",
                    "--dense", "1", "--dense_stereo", "dvp",
                    "--DvpPatchMatchStereo.backend", "cpu",
                    "--DvpPatchMatchStereo.max_image_size", str(DVP_IMAGE_SIZE),
                    "--DvpPatchMatchStereo.num_iterations", str(DVP_ITERATIONS)],
                   check=True)
    print("automatic_reconstructor with DVP: %.0f s" % (time.time() - start))
    dense = workspace / "dense" / "0"
    names = sorted(p.name for p in (dense / "images").iterdir())
    failures = []
    for name in names:
        for path in (dense / "stereo" / "depth_maps" / (name + ".geometric.bin"),
                     dense / "stereo" / "normal_maps" / (name + ".geometric.bin"),
                     dense / "stereo" / "dvp_priors" / (name + ".labels.bin")):
            if not path.is_file():
                failures.append("missing %s" % path)
    points = ply_vertex_count(dense / "fused.ply") if (dense / "fused.ply").is_file() else 0
    print("%d images registered and undistorted, fused.ply: %d points" % (len(names), points))
    if len(names) < 6:
        failures.append("only %d images reached the dense workspace" % len(names))
    if points == 0:
        failures.append("fused.ply is empty or missing")
    for failure in failures:
        print("FAIL: " + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
