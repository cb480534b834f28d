#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Tests of cpu_speed.py's scoring: DVP's fused cloud and OpenMVS's clouds
scored by dvp_evaluate (a fake one here), and the table's OpenMVS rows.
Standard library only."""

import json
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import cpu_speed  # noqa: E402

# Writes a report whose F1 at 2 cm is 30 for --fused_path's cloud and 40
# for the workspace's own, and the arguments it was given beside it.
FAKE_EVALUATOR = """#!/usr/bin/env python3
import json, sys
args = sys.argv[1:]
report = args[args.index("--output_json") + 1]
f1 = 30.0 if "--fused_path" in args else 40.0
json.dump({"cloud": {"tolerances": [0.01, 0.02, 0.05], "f1": [10.0, f1, 60.0]}},
          open(report, "w"))
open(report + ".args", "w").write(" ".join(args))
"""


class EvaluateTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = Path(self.tmp.name)
        self.evaluator = self.root / "dvp_evaluate"
        self.evaluator.write_text(FAKE_EVALUATOR)
        self.evaluator.chmod(0o755)
        self.workspace = self.root / "ws"
        self.workspace.mkdir()

    def tearDown(self):
        self.tmp.cleanup()

    def test_scores_the_workspaces_cloud(self):
        f1 = cpu_speed.evaluate(self.evaluator, self.root / "scene",
                                self.workspace, self.root / "eval.log")
        self.assertEqual(f1, 40.0)
        args = (self.workspace / "evaluation.json.args").read_text()
        self.assertNotIn("--fused_path", args)

    def test_scores_another_programs_cloud_beside_it(self):
        run_dir = self.root / "openmvs0"
        run_dir.mkdir()
        f1 = cpu_speed.evaluate(self.evaluator, self.root / "scene",
                                self.workspace, self.root / "eval.log",
                                cloud=run_dir / "openmvs.ply")
        self.assertEqual(f1, 30.0)
        args = (run_dir / "evaluation.json.args").read_text()
        self.assertIn("--fused_path %s" % (run_dir / "openmvs.ply"), args)
        self.assertFalse((self.workspace / "evaluation.json").exists())

    def test_no_report_is_no_score(self):
        self.evaluator.write_text("#!/bin/sh\nexit 1\n")
        self.assertIsNone(cpu_speed.evaluate(
            self.evaluator, self.root / "scene", self.workspace,
            self.root / "eval.log"))


class MarkdownTest(unittest.TestCase):
    def scene(self, openmvs):
        step = {"wall": cpu_speed.summary([100.0]),
                "cpu": cpu_speed.summary([190.0]), "peak_rss_mb": 60}
        return {"steps": {"kernel": step}, "f1_2cm": 41.0, "openmvs": openmvs}

    def test_openmvs_f1_beside_the_time_ratio(self):
        table = cpu_speed.markdown({"scenes": {"room18": self.scene({
            "densify_wall": cpu_speed.summary([40.0, 50.0]),
            "f1_2cm": cpu_speed.summary([23.0, 26.0, 24.0])})}})
        self.assertIn("| room18 | kernel / OpenMVS densify | 2.22 |", table)
        self.assertIn("| room18 | OpenMVS F1 at 2 cm, median (min-max) | "
                      "24.00 (23.00-26.00) |", table)

    def test_no_openmvs_f1_row_without_scores(self):
        table = cpu_speed.markdown({"scenes": {"room18": self.scene({
            "densify_wall": cpu_speed.summary([40.0])})}})
        self.assertIn("kernel / OpenMVS densify", table)
        self.assertNotIn("OpenMVS F1", table)


if __name__ == "__main__":
    unittest.main()
