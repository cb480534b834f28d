#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Tests of stock_baselines.py: records written from a suite run, shown by
run_suite.py where stock has no result of its own, and refused as stale
once the scene changes. Standard library only."""

import io
import json
import sys
import tempfile
import unittest
from contextlib import redirect_stdout
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run_suite as rs  # noqa: E402
import stock_baselines as sb  # noqa: E402
from run_suite_test import gen_method, write_results  # noqa: E402


def render(scene_dir, width=64, height=40, image=b"pixels"):
    for folder in ("images", "gt"):
        (scene_dir / folder).mkdir(parents=True, exist_ok=True)
    (scene_dir / "images" / "view_000.png").write_bytes(image)
    (scene_dir / "gt" / "scene.json").write_text(json.dumps(
        {"options": {"width": width, "height": height}}))


def stock_run(suite_output, scene, f1):
    folder = suite_output / scene / sb.METHOD
    folder.mkdir(parents=True, exist_ok=True)
    result = gen_method(sb.METHOD, f1, 3.0)
    result["evaluation"]["previews"] = ["x.png"]
    (folder / "result.json").write_text(json.dumps(result))


class ChecksumTest(unittest.TestCase):
    def test_changes_with_a_byte_and_with_a_name(self):
        with tempfile.TemporaryDirectory() as tmp:
            scene = Path(tmp) / "s"
            render(scene)
            first = sb.scene_checksum(scene)
            self.assertEqual(first, sb.scene_checksum(scene))
            (scene / "images" / "view_000.png").write_bytes(b"pixelz")
            second = sb.scene_checksum(scene)
            self.assertNotEqual(first, second)
            (scene / "images" / "view_000.png").rename(
                scene / "images" / "view_001.png")
            self.assertNotEqual(second, sb.scene_checksum(scene))


class ExtractAndShowTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        root = Path(self.tmp.name)
        self.gpu_run = root / "gpu"      # the suite run on the GPU node
        self.cpu_run = root / "cpu"      # a later run without a GPU
        self.baselines = root / "baselines"
        self.scenes = [rs.Scene("a", "gen", ["--seed", "1"], ""),
                       rs.Scene("b", "gen", ["--seed", "2"], ""),
                       rs.Scene("r", "real", ["ws"], "")]
        for name, f1 in (("a", 20.0), ("b", 30.0)):
            render(self.gpu_run / "scenes" / name)
            stock_run(self.gpu_run, name, f1)
        self.written = sb.extract(self.scenes, "default", self.gpu_run,
                                  "Fake H100", "abc1234",
                                  ["--width", "64"], self.baselines)

    def test_writes_one_record_per_generated_scene(self):
        self.assertEqual(sorted(p.relative_to(self.baselines).as_posix()
                                for p in self.written),
                         ["default/64x40/a.json", "default/64x40/b.json"])
        record = json.loads(self.written[0].read_text())
        self.assertEqual(record["card"], "Fake H100")
        self.assertEqual(record["generator_flags"], ["--seed", "1", "--width", "64"])
        self.assertEqual(record["scene_sha256"], sb.scene_checksum(
            self.gpu_run / "scenes" / "a"))
        self.assertNotIn("previews", record["evaluation"])

    def report(self, lookup):
        scene_dirs = {s.name: self.cpu_run / "scenes" / s.name
                      for s in self.scenes}
        return rs.suite_report(self.scenes, self.cpu_run, "stock", lookup,
                               scene_dirs)

    def test_cpu_suite_shows_stock_from_the_records(self):
        for name, dvp_f1 in (("a", 25.0), ("b", 29.0)):
            render(self.cpu_run / "scenes" / name)
            write_results(self.cpu_run, name, [gen_method("dvp", dvp_f1, 6.0)])
        markdown, report = self.report(sb.Lookup(self.baselines, "default"))
        dvp = report["generated_summary"]["dvp"]
        self.assertAlmostEqual(dvp["mean_delta_f1"], 2.0)
        self.assertAlmostEqual(dvp["min_delta_f1"], -1.0)
        self.assertAlmostEqual(dvp["textureless_ratio"], 2.0)
        self.assertIn("Fake H100", markdown)
        self.assertNotIn("stale", markdown)
        # Without the records there is nothing to compare against.
        _, bare = self.report(None)
        self.assertIsNone(bare["generated_summary"]["dvp"]["mean_delta_f1"])

    def test_a_changed_scene_makes_its_record_stale(self):
        render(self.cpu_run / "scenes" / "a", image=b"another rendering")
        render(self.cpu_run / "scenes" / "b")
        for name in ("a", "b"):
            write_results(self.cpu_run, name, [gen_method("dvp", 40.0, 6.0)])
        markdown, report = self.report(sb.Lookup(self.baselines, "default"))
        self.assertNotIn("stock", report["table"]["a"])
        self.assertIn("stock", report["table"]["b"])
        self.assertIn("stock baseline of a is stale", markdown)

    def test_a_measured_stock_row_wins_over_the_record(self):
        render(self.cpu_run / "scenes" / "a")
        write_results(self.cpu_run, "a", [gen_method("stock", 50.0, 1.0),
                                          gen_method("dvp", 40.0, 6.0)])
        _, report = self.report(sb.Lookup(self.baselines, "default"))
        self.assertAlmostEqual(report["table"]["a"]["stock"]["f1"], 50.0)

    def test_other_sizes_find_no_record(self):
        render(self.cpu_run / "scenes" / "a", width=256, height=160)
        write_results(self.cpu_run, "a", [gen_method("dvp", 40.0, 6.0)])
        _, report = self.report(sb.Lookup(self.baselines, "default"))
        self.assertNotIn("stock", report["table"]["a"])

    def test_command_line_extract(self):
        with redirect_stdout(io.StringIO()):
            code = sb.main(["extract", "--suite", "default", "--suite_output",
                            str(self.gpu_run), "--card", "Fake H100",
                            "--baselines", str(self.baselines / "cli")])
        # The default suite's scene names are not a and b: nothing to write.
        self.assertEqual(code, 1)


if __name__ == "__main__":
    unittest.main()
