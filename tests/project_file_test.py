#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Both commands from a project file alone (#16, patches/0003).

`colmap project_generator --workspace_path W` writes COLMAP's sections plus
workspace_path, DvpPriors and DvpPatchMatchStereo with the quality preset's
values. Checks that the preset is in the file, and that dvp_prior_extractor
and dvp_patch_match_stereo run from `--project_path` alone on a small
generated workspace and obey a value edited in the file (the map size).

Usage: project_file_test.py <build_dir> <work_dir>
"""
import re
import shutil
import subprocess
import sys
import unittest
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
BUILD = Path(sys.argv[1]) if len(sys.argv) > 2 else REPO / "build"
WORK = Path(sys.argv[2]) if len(sys.argv) > 2 else Path("/tmp/project_file_test")
sys.path.insert(0, str(REPO / "benchmark"))
import run_benchmark  # noqa: E402

COLMAP = str(BUILD / "bin" / "colmap")
EDITED_SIZE = 48


def colmap(*args):
    return subprocess.run([COLMAP] + list(args), capture_output=True, text=True)


def section(text, name):
    match = re.search(r"^\[%s\]\n(.*?)(?=^\[|\Z)" % name, text, re.S | re.M)
    return dict(line.split("=", 1) for line in match.group(1).splitlines() if "=" in line)


class ProjectFileTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        scene = WORK / "scene"
        subprocess.run([str(BUILD / "bin" / "dvp_make_scene"), "--preset", "tiny",
                        "--width", "96", "--height", "72", "--output_path", str(scene)],
                       check=True, capture_output=True)
        cls.workspace = WORK / "dense"
        run_benchmark.prepare_workspace(scene, cls.workspace)
        cls.project = WORK / "project.ini"

    def generate(self, quality):
        run = colmap("project_generator", "--output_path", str(self.project),
                     "--quality", quality, "--workspace_path", str(self.workspace))
        self.assertEqual(run.returncode, 0, run.stderr)
        return self.project.read_text()

    def test_presets_reach_the_file(self):
        low, high = self.generate("low"), self.generate("high")
        self.assertIn("workspace_path=%s\n" % self.workspace, low.split("[", 1)[0])
        self.assertEqual(section(low, "DvpPatchMatchStereo")["max_image_size"], "1000")
        self.assertEqual(section(low, "DvpPatchMatchStereo")["num_geom_passes"], "1")
        self.assertEqual(section(high, "DvpPatchMatchStereo")["max_image_size"], "2400")
        self.assertIn("sigma", section(high, "DvpPriors"))
        self.assertIn("max_image_size", section(high, "PatchMatchStereo"))

    def test_commands_run_from_the_project_alone(self):
        text = self.generate("medium")
        text = text.replace("[DvpPatchMatchStereo]\nmax_image_size=1600",
                            "[DvpPatchMatchStereo]\nmax_image_size=%d" % EDITED_SIZE)
        text = re.sub(r"(\[DvpPatchMatchStereo\][^\[]*?)backend=auto", r"\1backend=cpu", text)
        text = re.sub(r"(\[DvpPatchMatchStereo\][^\[]*?)num_iterations=3",
                      r"\1num_iterations=1", text)
        self.project.write_text(text)
        for command in ("dvp_prior_extractor", "dvp_patch_match_stereo"):
            run = colmap(command, "--project_path", str(self.project))
            self.assertEqual(run.returncode, 0, command + ": " + run.stderr[-2000:])
        maps = sorted((self.workspace / "stereo" / "depth_maps").glob("*.geometric.bin"))
        self.assertEqual(len(maps), len(list((self.workspace / "images").iterdir())))
        header = maps[0].read_bytes()[:16].split(b"&")
        self.assertEqual(int(header[0]), EDITED_SIZE)
        self.assertTrue(any((self.workspace / "stereo" / "dvp_priors").rglob("*.labels.bin")))

    def test_a_project_without_workspace_path_is_refused(self):
        run = colmap("project_generator", "--output_path", str(WORK / "bare.ini"))
        self.assertEqual(run.returncode, 0, run.stderr)
        run = colmap("dvp_patch_match_stereo", "--project_path", str(WORK / "bare.ini"))
        self.assertNotEqual(run.returncode, 0)
        self.assertIn("workspace_path", run.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
