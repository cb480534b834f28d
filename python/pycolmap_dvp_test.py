#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""pycolmap_dvp against the commands (issue #16), CPU backend.

Renders a small benchmark scene, runs dvp_prior_extractor and
dvp_patch_match_stereo once through `colmap` and once through the binding
on identical workspaces, and checks:
  * every prior, depth and normal map is byte-identical;
  * the option classes carry every command option with the command's default;
  * label and prior maps read as numpy arrays of the image's size that match
    the file's values;
  * errors reach Python as exceptions naming the path.

Usage: pycolmap_dvp_test.py <build_dir> <work_dir>
"""
import filecmp
import os
import re
import shutil
import subprocess
import sys
import unittest
from pathlib import Path

try:
    import numpy as np
except ImportError:
    # The interpreter on PATH may be another than Debian's (pyenv, say), which
    # has python3-numpy; the module's ABI is the same CPython's.
    if sys.executable != "/usr/bin/python3" and Path("/usr/bin/python3").exists():
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    print("[  SKIPPED ] numpy is missing: install python3-numpy")
    sys.exit(0)

REPO = Path(__file__).resolve().parent.parent
BUILD = Path(sys.argv[1]) if len(sys.argv) > 2 else REPO / "build"
WORK = Path(sys.argv[2]) if len(sys.argv) > 2 else Path("/tmp/pycolmap_dvp_test")
sys.path.insert(0, str(BUILD / "python"))
sys.path.insert(0, str(REPO / "benchmark"))
import pycolmap_dvp  # noqa: E402
import run_benchmark  # noqa: E402

COLMAP = str(BUILD / "bin" / "colmap")
# Small and quick: the comparison is what counts, not the quality.
KERNEL = {"backend": "cpu", "num_iterations": 1, "num_geom_passes": 1, "seed": 5}
PRIORS = {"num_threads": 2}


def command_flags(section, values):
    flags = []
    for name, value in values.items():
        flags += ["--%s.%s" % (section, name), str(value)]
    return flags


def help_defaults(command, section):
    """{name: default text} from `colmap COMMAND -h`."""
    run = subprocess.run([COLMAP, command, "-h"], capture_output=True, text=True)
    text = run.stdout + run.stderr  # glog prints the help
    pattern = r"--%s\.(\w+) arg \(=([^)]*)\)" % section
    return dict(re.findall(pattern, text))


class PycolmapDvpTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        scene = WORK / "scene"
        subprocess.run([str(BUILD / "bin" / "dvp_make_scene"), "--preset", "tiny",
                        "--width", "96", "--height", "72",
                        "--output_path", str(scene)],
                       check=True, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
        cls.cli, cls.py = WORK / "cli", WORK / "python"
        for workspace in (cls.cli, cls.py):
            run_benchmark.prepare_workspace(scene, workspace)
        run = lambda args: subprocess.run([COLMAP] + args, check=True,
                                          stdout=subprocess.DEVNULL,
                                          stderr=subprocess.DEVNULL)
        run(["dvp_prior_extractor", "--workspace_path", str(cls.cli)] +
            command_flags("DvpPriors", PRIORS))
        run(["dvp_patch_match_stereo", "--workspace_path", str(cls.cli)] +
            command_flags("DvpPatchMatchStereo", KERNEL))
        priors = pycolmap_dvp.DvpPriorOptions()
        for name, value in PRIORS.items():
            setattr(priors, name, value)
        pycolmap_dvp.dvp_prior_extractor(str(cls.py), priors)
        options = pycolmap_dvp.DvpPatchMatchOptions()
        for name, value in KERNEL.items():
            setattr(options, name, value)
        pycolmap_dvp.dvp_patch_match_stereo(str(cls.py), options)

    def test_maps_are_byte_identical(self):
        files = sorted(p.relative_to(self.cli) for p in (self.cli / "stereo").rglob("*")
                       if p.is_file() and p.suffix in (".bin", ".png"))
        kinds = {f.parts[1] for f in files}
        self.assertTrue({"depth_maps", "normal_maps", "dvp_priors"} <= kinds, kinds)
        different = [str(f) for f in files
                     if not filecmp.cmp(self.cli / f, self.py / f, shallow=False)]
        self.assertEqual(different, [])
        geometric = [f for f in files if f.name.endswith(".geometric.bin")]
        self.assertGreater(len(geometric), 0)

    def test_options_carry_every_flag_and_default(self):
        for cls, command, section in [
                (pycolmap_dvp.DvpPatchMatchOptions, "dvp_patch_match_stereo",
                 "DvpPatchMatchStereo"),
                (pycolmap_dvp.DvpPriorOptions, "dvp_prior_extractor", "DvpPriors")]:
            defaults = help_defaults(command, section)
            self.assertGreater(len(defaults), 20, command)
            options = cls()
            for name, text in defaults.items():
                value = getattr(options, name)
                if isinstance(value, bool):
                    self.assertEqual(str(int(value)), text, name)
                elif isinstance(value, (int, float)):
                    self.assertAlmostEqual(value, float(text), places=5, msg=name)
                else:
                    self.assertEqual(value, text, name)
        options = pycolmap_dvp.DvpPatchMatchOptions()
        with self.assertRaises(TypeError):
            options.num_iterations = "three"
        self.assertIn("num_iterations=3", repr(options))

    def test_label_map_as_numpy(self):
        image = sorted((self.py / "images").iterdir())[0].name
        paths = pycolmap_dvp.prior_paths(str(self.py), image)
        labels = pycolmap_dvp.read_label_map(paths["labels"])
        self.assertEqual(labels.dtype, np.int32)
        self.assertEqual(labels.shape, (72, 96))
        self.assertGreaterEqual(labels.min(), -1)
        self.assertGreater(labels.max(), 0)
        raw = Path(paths["labels"]).read_bytes()
        header_end = [i for i, b in enumerate(raw) if b == ord("&")][2] + 1
        self.assertEqual(raw[:header_end], b"96&72&1&")
        values = np.frombuffer(raw[header_end:], dtype="<f4").reshape(72, 96)
        np.testing.assert_array_equal(values, labels.astype(np.float32))
        depth = pycolmap_dvp.read_float_map(paths["depth"])
        self.assertEqual(depth.shape, (72, 96))
        self.assertGreater(np.count_nonzero(depth > 0), depth.size // 2)
        edges = pycolmap_dvp.read_edge_map(paths["edges"])
        self.assertEqual(edges.dtype, np.uint8)
        self.assertTrue(set(np.unique(edges)) <= {0, 255})

    def test_errors_name_the_path(self):
        missing = str(WORK / "no_such_workspace")
        with self.assertRaisesRegex(Exception, "no_such_workspace"):
            pycolmap_dvp.dvp_patch_match_stereo(missing)
        with self.assertRaisesRegex(Exception, "no_such_workspace"):
            pycolmap_dvp.dvp_prior_extractor(missing)
        with self.assertRaisesRegex(ValueError, "labels.bin"):
            pycolmap_dvp.read_label_map(missing + "/x.labels.bin")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
