#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Tests of run_benchmark.py: method parsing, presets, output parsing, and a
whole run against a fake colmap and a fake dvp_evaluate. Standard library
only: python3 -m unittest benchmark/run_benchmark_test.py"""

import io
import json
import os
import stat
import sys
import tempfile
import textwrap
import unittest
from contextlib import redirect_stdout, redirect_stderr
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run_benchmark as rb  # noqa: E402


class MethodSpecTest(unittest.TestCase):
    def test_stock(self):
        method = rb.parse_method_spec("base=stock --PatchMatchStereo.window_radius 7")
        self.assertEqual(method.name, "base")
        self.assertEqual(method.kind, "stock")
        self.assertEqual(method.kernel_flags,
                         ["--PatchMatchStereo.window_radius", "7"])
        self.assertFalse(method.run_priors)
        self.assertIsNone(method.input_type)

    def test_dvp_flags_split_by_prefix(self):
        method = rb.parse_method_spec(
            "x=dvp --DvpPriors.erosion 0 --DvpPatchMatchStereo.use_anchors 0 "
            "--DvpPriors.dilation=0")
        self.assertEqual(method.prior_flags,
                         ["--DvpPriors.erosion", "0", "--DvpPriors.dilation=0"])
        self.assertEqual(method.kernel_flags,
                         ["--DvpPatchMatchStereo.use_anchors", "0"])
        self.assertTrue(method.run_priors)

    def test_kind_with_name_and_runner_flags(self):
        method = rb.parse_method_spec(
            "dvp:fast --no_priors --input_type photometric "
            "--DvpPatchMatchStereo.num_iterations 2")
        self.assertEqual(method.name, "fast")
        self.assertFalse(method.run_priors)
        self.assertEqual(method.input_type, "photometric")
        self.assertEqual(method.kernel_flags,
                         ["--DvpPatchMatchStereo.num_iterations", "2"])
        self.assertEqual(rb.parse_method_spec("dvp").name, "dvp")

    def test_geom_consistency_off_means_photometric(self):
        method = rb.parse_method_spec(
            "p=stock --PatchMatchStereo.geom_consistency false")
        self.assertEqual(method.input_type, "photometric")
        method = rb.parse_method_spec(
            "g=stock --PatchMatchStereo.geom_consistency 1")
        self.assertIsNone(method.input_type)

    def test_errors(self):
        for spec in ("x=mystery", "", "bad/name=stock",
                     "s=stock --DvpPriors.erosion 0", "x=dvp stray",
                     "x=dvp --input_type both", "x=dvp 'unclosed"):
            with self.subTest(spec=spec):
                with self.assertRaises(rb.BenchmarkError):
                    rb.parse_method_spec(spec)

    def test_duplicate_names(self):
        with self.assertRaises(rb.BenchmarkError):
            rb.collect_methods(["a=stock", "a=dvp"], [])
        defaults = rb.collect_methods([], [])
        self.assertEqual([m.name for m in defaults], ["stock", "dvp"])


class PresetTest(unittest.TestCase):
    def test_ablation_preset(self):
        methods = rb.read_preset("ablations")
        names = [m.name for m in methods]
        for name in ("wo_agn", "wo_ero", "wo_dil", "wo_fil", "wo_cro",
                     "wo_res", "wo_vis", "wo_geo", "wo_pro", "wo_ref",
                     "wo_dep"):
            self.assertIn(name, names)
        by_name = {m.name: m for m in methods}
        self.assertEqual(by_name["wo_ero"].prior_flags,
                         ["--DvpPriors.erosion", "0"])
        self.assertEqual(by_name["wo_ero"].kernel_flags, [])
        cro = by_name["wo_cro"].kernel_flags
        self.assertIn("--DvpPatchMatchStereo.visibility_restoration", cro)
        self.assertIn("--DvpPatchMatchStereo.visibility_aware_anchors", cro)
        geo = by_name["wo_geo"].kernel_flags
        for flag in ("normal_aggregation_propagation",
                     "normal_aggregation_refinement",
                     "epipolar_depth_intervals"):
            self.assertIn("--DvpPatchMatchStereo." + flag, geo)
        self.assertEqual(by_name["stock"].kind, "stock")

    def test_preset_file_with_comments(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "p.txt"
            path.write_text("# comment\n\na=stock\n  b=dvp --DvpPriors.x 1\n")
            methods = rb.read_preset(str(path))
            self.assertEqual([m.name for m in methods], ["a", "b"])
            self.assertIn("p.txt:4", methods[1].source)
            path.write_text("a=nonsense\n")
            with self.assertRaisesRegex(rb.BenchmarkError, "p.txt:1"):
                rb.read_preset(str(path))
        with self.assertRaises(rb.BenchmarkError):
            rb.read_preset("no_such_preset")


class OutputParsingTest(unittest.TestCase):
    HELP = textwrap.dedent("""\
        COLMAP 3.10 -- Structure-from-Motion and Multi-View Stereo

        Usage:
          colmap [command] [options]

        Available commands:
          help
          patch_match_stereo
          stereo_fusion
        """)

    def test_colmap_commands(self):
        self.assertEqual(rb.parse_colmap_commands(self.HELP),
                         {"help", "patch_match_stereo", "stereo_fusion"})
        self.assertEqual(rb.parse_colmap_commands("no list here"), set())

    def test_option_names(self):
        names = rb.parse_option_names(
            "  --PatchMatchStereo.max_image_size arg (=-1)\n"
            "  --PatchMatchStereo.gpu_index arg (=-1)\n  -h [ --help ]\n")
        self.assertIn("PatchMatchStereo.max_image_size", names)
        self.assertIn("PatchMatchStereo.gpu_index", names)

    def test_gpu_memory_samples(self):
        values = rb.parse_nvidia_smi_values("100\n 2000 \n\nN/A\n3000\n")
        self.assertEqual(values, [100.0, 2000.0, 3000.0])
        self.assertEqual(rb.peak_from_samples([500, 900, 700], 1, 400), 500)
        # Two GPUs: samples are pairs of lines, summed.
        self.assertEqual(
            rb.peak_from_samples([100, 200, 1000, 300, 150, 150], 2, 300),
            1000)
        self.assertIsNone(rb.peak_from_samples([], 1, 0))
        self.assertEqual(rb.peak_from_samples([10], 1, 50), 0)

    def test_metric_at_and_table(self):
        evaluation = {"cloud": {"tolerances": [0.01, 0.02, 0.1],
                                "f1": [1.0, 2.0, 100],
                                "accuracy": [4.0, 5.0, 6.0],
                                "completeness": [7.0, 8.0, 9.0],
                                "textureless_completeness": None},
                      "num_fused_points": 12}
        self.assertEqual(rb.metric_at(evaluation, "f1", 0.1), 100)
        self.assertIsNone(rb.metric_at(evaluation, "f1", 0.05))
        self.assertIsNone(rb.metric_at(evaluation,
                                       "textureless_completeness", 0.02))
        result = {"name": "m", "status": "ok", "message": "",
                  "evaluation": evaluation, "kernel_seconds": 1.25,
                  "priors_seconds": None, "peak_gpu_mib": 512.0,
                  "fused_points": 12}
        header, rows = rb.table_rows([result], has_gt=True)
        self.assertEqual(len(header), len(rows[0]))
        self.assertEqual(rows[0][:7],
                         ["m", "2.00", "5.00", "8.00", "100.00", "6.00",
                          "9.00"])
        self.assertEqual(rows[0][7:], ["n/a", "1.2", "n/a", "512", "12", "ok"])
        table = rb.markdown_table(header, rows)
        self.assertTrue(table.startswith("| method | F1 2 cm |"))

    def test_spread(self):
        self.assertEqual(rb.spread(["a", "b", "c", "d", "e"], 3),
                         ["a", "c", "e"])
        self.assertEqual(rb.spread(["a", "b"], 3), ["a", "b"])
        self.assertEqual(rb.spread([], 3), [])


FAKE_COLMAP = r'''#!/usr/bin/env python3
import sys, pathlib
args = sys.argv[1:]
if not args or args[0] == "help":
    print("Available commands:\n  help\n  patch_match_stereo\n  stereo_fusion")
    sys.exit(0)
if "--help" in args:
    print("  --PatchMatchStereo.max_image_size arg\n  --StereoFusion.max_image_size arg")
    sys.exit(0)
log = pathlib.Path(__file__).with_name("calls.txt")
with open(log, "a") as f:
    f.write(" ".join(args) + "\n")
ws = pathlib.Path(args[args.index("--workspace_path") + 1])
if args[0] == "patch_match_stereo":
    if "--PatchMatchStereo.fail" in args:
        sys.exit(3)
    (ws / "stereo" / "depth_maps" / "view_000.png.geometric.bin").write_bytes(b"1&1&1&\0\0\0\0")
if args[0] == "stereo_fusion":
    pathlib.Path(args[args.index("--output_path") + 1]).write_text("fused")
'''

FAKE_EVALUATE = r'''#!/usr/bin/env python3
import json, sys, pathlib
args = sys.argv[1:]
if args and args[0] == "compose":
    pathlib.Path(args[args.index("--output_png") + 1]).parent.mkdir(parents=True, exist_ok=True)
    pathlib.Path(args[args.index("--output_png") + 1]).write_bytes(b"png")
    sys.exit(0)
out = pathlib.Path(args[args.index("--output_json") + 1])
out.write_text(json.dumps({"num_fused_points": 42, "cloud": {
    "tolerances": [0.02, 0.1], "f1": [50.0, 90.0], "accuracy": [60.0, 95.0],
    "completeness": [40.0, 85.0], "textureless_completeness": [10.0, 20.0]}}))
'''


class WholeRunTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        root = Path(self.tmp.name)
        self.scene = root / "scene"
        for folder in ("images", "sparse", "stereo", "gt/depth_maps",
                       "mono_depth"):
            (self.scene / folder).mkdir(parents=True)
        (self.scene / "images" / "view_000.png").write_bytes(b"img")
        (self.scene / "sparse" / "cameras.bin").write_bytes(b"cam")
        (self.scene / "stereo" / "patch-match.cfg").write_text("view_000.png\n__auto__, 20\n")
        (self.scene / "stereo" / "fusion.cfg").write_text("view_000.png\n")
        (self.scene / "stereo" / "depth_maps").mkdir()
        (self.scene / "stereo" / "depth_maps" / "stale.bin").write_bytes(b"x")
        (self.scene / "gt" / "depth_maps" / "view_000.png.bin").write_bytes(b"g")
        (self.scene / "mono_depth" / "view_000.png.bin").write_bytes(b"m")
        self.colmap = root / "bin" / "colmap"
        self.evaluate = root / "bin" / "dvp_evaluate"
        self.colmap.parent.mkdir()
        for path, text in ((self.colmap, FAKE_COLMAP),
                           (self.evaluate, FAKE_EVALUATE)):
            path.write_text(text)
            path.chmod(path.stat().st_mode | stat.S_IEXEC)
        self.output = root / "out"

    def tearDown(self):
        self.tmp.cleanup()

    def run_main(self, *extra):
        out, err = io.StringIO(), io.StringIO()
        with redirect_stdout(out), redirect_stderr(err):
            code = rb.main(["--scene", str(self.scene), "--output",
                            str(self.output), "--colmap", str(self.colmap),
                            "--evaluate", str(self.evaluate)] + list(extra))
        return code, out.getvalue(), err.getvalue()

    def test_stock_runs_and_dvp_is_not_available(self):
        code, out, err = self.run_main(
            "--method", "s=stock", "--method",
            "d=dvp --DvpPriors.erosion 0", "--max_image_size", "100")
        self.assertEqual(code, 0, err)
        report = json.loads((self.output / "results.json").read_text())
        by_name = {m["name"]: m for m in report["methods"]}
        self.assertEqual(by_name["s"]["status"], "ok")
        self.assertEqual(by_name["s"]["fused_points"], 42)
        self.assertIsNotNone(by_name["s"]["kernel_seconds"])
        self.assertEqual(by_name["d"]["status"], "not available")
        self.assertIn("dvp_prior_extractor", by_name["d"]["message"])

        calls = (self.colmap.parent / "calls.txt").read_text().splitlines()
        self.assertIn("--PatchMatchStereo.geom_consistency true", calls[0])
        self.assertIn("--PatchMatchStereo.max_image_size 100", calls[0])
        self.assertIn("--input_type geometric", calls[1])
        self.assertIn("--StereoFusion.max_image_size 100", calls[1])

        workspace = self.output / "s"
        self.assertTrue((workspace / "images" / "view_000.png").is_file())
        self.assertTrue((workspace / "mono_depth" / "view_000.png.bin").is_file())
        self.assertTrue((workspace / "stereo" / "patch-match.cfg").is_file())
        # A fresh stereo/: nothing of the scene's old maps.
        self.assertFalse((workspace / "stereo" / "depth_maps" / "stale.bin").exists())
        table = (self.output / "results.md").read_text()
        self.assertIn("| s | 50.00 | 60.00 | 40.00 | 90.00 | 95.00 | 85.00 | 10.00 |", table)
        self.assertIn("not available", table)
        self.assertEqual(len(report["side_by_side"]), 1)
        self.assertEqual(report["side_by_side"][0]["columns"], ["GT", "s"])

    def test_failure_is_reported_and_rerun_replaces_workspace(self):
        code, out, err = self.run_main(
            "--method", "f=stock --PatchMatchStereo.fail 1")
        self.assertEqual(code, 1)
        report = json.loads((self.output / "results.json").read_text())
        self.assertEqual(report["methods"][0]["status"], "failed")
        self.assertIn("kernel exited with 3", report["methods"][0]["message"])
        code, _, err = self.run_main("--method", "f=stock")
        self.assertEqual(code, 0, err)

    def test_resume_reuses_finished_methods_only(self):
        code, _, err = self.run_main("--method", "a=stock",
                                     "--method", "f=stock --PatchMatchStereo.fail 1")
        self.assertEqual(code, 1)
        self.assertTrue((self.output / "a" / "result.json").is_file())
        calls = self.colmap.parent / "calls.txt"
        calls.unlink()
        # a finished: reused. f failed: run again. b is new: run.
        code, out, err = self.run_main("--resume", "--method", "a=stock",
                                       "--method", "f=stock",
                                       "--method", "b=stock")
        self.assertEqual(code, 0, err)
        self.assertIn("== a: reusing", out)
        ran = calls.read_text()
        self.assertNotIn("/out/a ", ran)
        self.assertIn("/out/f ", ran)
        self.assertIn("/out/b ", ran)
        report = json.loads((self.output / "results.json").read_text())
        self.assertEqual([m["name"] for m in report["methods"]], ["a", "f", "b"])
        self.assertEqual(report["methods"][0]["fused_points"], 42)
        # A changed definition is not reused.
        calls.unlink()
        code, out, _ = self.run_main("--resume", "--method",
                                     "a=stock --PatchMatchStereo.window_radius 3")
        self.assertNotIn("reusing", out)
        self.assertIn("/out/a ", calls.read_text())

    def test_refuses_foreign_folder(self):
        (self.output / "s").mkdir(parents=True)
        code, _, err = self.run_main("--method", "s=stock")
        self.assertEqual(code, 2)
        self.assertIn("was not made by run_benchmark.py", err)

    def test_bad_scene(self):
        (self.scene / "stereo" / "patch-match.cfg").unlink()
        code, _, err = self.run_main("--method", "s=stock")
        self.assertEqual(code, 2)
        self.assertIn("patch-match.cfg", err)

    def test_missing_colmap_is_not_available(self):
        out, err = io.StringIO(), io.StringIO()
        with redirect_stdout(out), redirect_stderr(err):
            code = rb.main(["--scene", str(self.scene), "--output",
                            str(self.output), "--colmap",
                            str(self.colmap) + "_missing", "--evaluate",
                            str(self.evaluate), "--method", "s=stock"])
        self.assertEqual(code, 0)
        report = json.loads((self.output / "results.json").read_text())
        self.assertEqual(report["methods"][0]["status"], "not available")


if __name__ == "__main__":
    unittest.main()
