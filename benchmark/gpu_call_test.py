#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Tests of gpu_call.sh against fake colmap, dvp_evaluate and dvp_make_scene:
every stage runs in order and leaves its marker, stock's baselines come
back, a second call on a fresh machine resumes from the tarball the first
brought back, and a call with no time left runs nothing. Standard library
only."""

import json
import stat
import subprocess
import sys
import tarfile
import tempfile
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from run_benchmark_test import FAKE_COLMAP, FAKE_EVALUATE  # noqa: E402
from run_suite_test import FAKE_MAKE_SCENE  # noqa: E402

# Generated scenes say their size, as dvp_make_scene's gt/scene.json does.
SIZED_MAKE_SCENE = FAKE_MAKE_SCENE.replace(
    '(out / "gt" / "scene.json").write_text("{}")',
    '(out / "gt" / "scene.json").write_text(\'{"options": {"width": 64, '
    '"height": 40}}\')')
STAGES = ["cuda_tests", "suite_default", "stock_cpu_size", "memory", "ncu",
          "suite_holdout", "acmmp"]


class GpuCallTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        self.root = Path(self.tmp.name)
        self.bin = self.root / "bin"
        self.bin.mkdir()
        self.assertNotEqual(SIZED_MAKE_SCENE, FAKE_MAKE_SCENE)
        for name, text in (("colmap", FAKE_COLMAP),
                           ("dvp_evaluate", FAKE_EVALUATE),
                           ("dvp_make_scene", SIZED_MAKE_SCENE)):
            path = self.bin / name
            path.write_text(text)
            path.chmod(path.stat().st_mode | stat.S_IEXEC)

    def call(self, work, out, *extra):
        return subprocess.run(
            ["bash", str(HERE / "gpu_call.sh"), "--bin", str(self.bin),
             "--work", str(work), "--out", str(out), "--commit", "abc1234"]
            + list(extra), capture_output=True, text=True, timeout=600)

    def calls(self):
        path = self.bin / "calls.txt"
        return path.read_text().splitlines() if path.exists() else []

    def test_stages_run_in_order_and_a_second_machine_resumes(self):
        first = self.call(self.root / "w1", self.root / "o1")
        # ncu is absent here, so its stage fails; the others pass.
        self.assertEqual(first.returncode, 1, first.stdout + first.stderr)
        started = [line.split("]")[1].split(":")[0].strip()
                   for line in first.stdout.splitlines() if ": starting" in line]
        self.assertEqual(started, STAGES)
        summary = (self.root / "o1" / "summary.md").read_text()
        self.assertIn("## default suite, 768x480: F1 at 2 cm", summary)
        self.assertIn("## held-out suite, 256x160, stock only: F1 at 2 cm", summary)
        self.assertIn("- commit: abc1234", summary)
        with tarfile.open(self.root / "o1" / "results.tar.xz") as tar:
            names = tar.getnames()
        for stage in STAGES:
            self.assertIn("results/done/" + stage, names)
        self.assertIn("results/baselines/default/64x40/furnished_a.json", names)
        self.assertIn("results/baselines/holdout/64x40/bad_mono.json", names)
        self.assertIn("results/memory1536/mem1536/results.json", names)
        record = json.loads(tarfile.open(self.root / "o1" / "results.tar.xz")
                            .extractfile("results/baselines/default/64x40/"
                                         "furnished_a.json").read())
        self.assertEqual(record["commit"], "abc1234")
        self.assertIn("--seed", record["generator_flags"])
        runs = len(self.calls())
        self.assertGreater(runs, 0)

        second = self.call(self.root / "w2", self.root / "o2", "--previous",
                           str(self.root / "o1" / "results.tar.xz"))
        self.assertEqual(second.returncode, 0, second.stdout + second.stderr)
        self.assertEqual(second.stdout.count("done in an earlier call"),
                         len(STAGES))
        self.assertEqual(len(self.calls()), runs)
        self.assertIn("## default suite, 768x480: F1 at 2 cm",
                      (self.root / "o2" / "summary.md").read_text())

    def test_no_time_left_runs_nothing(self):
        result = self.call(self.root / "w", self.root / "o", "--deadline_s", "20")
        self.assertEqual(result.returncode, 3, result.stdout + result.stderr)
        self.assertIn("cuda_tests: no time left", result.stdout)
        self.assertEqual(list((self.root / "w" / "results" / "done").iterdir()), [])
        self.assertTrue((self.root / "o" / "summary.md").is_file())

    def test_dry_run_prints_commands_and_marks_nothing(self):
        result = self.call(self.root / "w", self.root / "o", "--dry_run")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        log = (self.root / "w" / "results" / "suite_default.log").read_text()
        self.assertIn("run_benchmark.py", log)
        self.assertIn("ncu", (self.root / "w" / "results" / "ncu.log").read_text())
        self.assertEqual(list((self.root / "w" / "results" / "done").iterdir()), [])
        self.assertEqual(self.calls(), [])


if __name__ == "__main__":
    unittest.main()
