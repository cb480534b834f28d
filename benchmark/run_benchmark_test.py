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

    def test_shared_flags_go_to_both_commands(self):
        method = rb.parse_method_spec(
            "p=dvp --Dvp.paper_configuration 1 --DvpPatchMatchStereo.seed 1")
        self.assertEqual(method.prior_flags, ["--Dvp.paper_configuration", "1"])
        self.assertEqual(method.kernel_flags, ["--Dvp.paper_configuration", "1",
                                               "--DvpPatchMatchStereo.seed", "1"])
        with self.assertRaises(rb.BenchmarkError):
            rb.parse_method_spec("s=stock --Dvp.paper_configuration 1")

    def test_fusion_flags_go_to_fusion(self):
        method = rb.parse_method_spec(
            "d=dvp --StereoFusion.min_num_pixels 2 --DvpPatchMatchStereo.seed 1")
        self.assertEqual(method.fusion_flags, ["--StereoFusion.min_num_pixels", "2"])
        self.assertEqual(method.kernel_flags, ["--DvpPatchMatchStereo.seed", "1"])
        self.assertEqual(rb.parse_method_spec("s=stock").fusion_flags, [])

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

    def test_a_method_fuses_with_its_own_fusion_flags(self):
        code, _, err = self.run_main(
            "--method", "s=stock --StereoFusion.min_num_pixels 2")
        self.assertEqual(code, 0, err)
        calls = (self.colmap.parent / "calls.txt").read_text().splitlines()
        self.assertNotIn("min_num_pixels", calls[0])
        self.assertTrue(calls[1].startswith("stereo_fusion"))
        self.assertIn("--StereoFusion.min_num_pixels 2", calls[1])
        result = json.loads((self.output / "s" / "result.json").read_text())
        self.assertEqual(result["definition"]["fusion_flags"],
                         ["--StereoFusion.min_num_pixels", "2"])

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


class OpenMvsSpecTest(unittest.TestCase):
    def test_runner_flags_and_densify_flags(self):
        method = rb.parse_method_spec(
            "omvs=openmvs --repeats 5 --resolution_level=1 "
            "--number-views 8 --max_threads 2")
        self.assertEqual(method.name, "omvs")
        self.assertEqual(method.kind, "openmvs")
        self.assertEqual(method.options, {"repeats": 5, "resolution_level": 1,
                                          "max_threads": 2})
        self.assertEqual(method.kernel_flags, ["--number-views", "8"])
        self.assertEqual(method.prior_flags, [])
        self.assertFalse(method.run_priors)
        plain = rb.parse_method_spec("openmvs")
        self.assertEqual((plain.name, plain.kind, plain.options),
                         ("openmvs", "openmvs", {}))

    def test_errors(self):
        for spec, needle in (
                ("o=openmvs --repeats 0", "at least 1"),
                ("o=openmvs --repeats two", "--repeats takes"),
                ("o=openmvs --repeats 1 2", "--repeats takes"),
                ("o=openmvs --resolution_level -1", "at least 0"),
                ("o=openmvs --PatchMatchStereo.window_radius 5", "not for"),
                ("o=openmvs --input_type geometric", "not for"),
                ("o=openmvs --resolution-level 2", "use --resolution_level"),
                ("o=openmvs --max-resolution 640", "--max_image_size"),
                ("o=openmvs '--filter-point-cloud 1 2'", "whitespace")):
            with self.subTest(spec=spec):
                with self.assertRaisesRegex(rb.BenchmarkError, needle):
                    rb.parse_method_spec(spec)

    def test_preset_line(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "p.txt"
            path.write_text("stock=stock\nomvs=openmvs --repeats 2\n")
            methods = rb.read_preset(str(path))
        self.assertEqual([(m.name, m.kind) for m in methods],
                         [("stock", "stock"), ("omvs", "openmvs")])
        self.assertEqual(methods[1].options, {"repeats": 2})
        peers = {m.name: m.kind for m in rb.read_preset("peers")}
        self.assertEqual(peers.get("openmvs"), "openmvs")

    def test_command(self):
        args = rb.parse_args(["--scene", "/s", "--output", "/o",
                              "--colmap", "/no/colmap", "--max_image_size",
                              "640", "--openmvs_dir", "/peers/openmvs"])
        openmvs = rb.OpenMvs.__new__(rb.OpenMvs)
        openmvs.script = Path("/peers/openmvs/run_openmvs.sh")
        openmvs.bin = Path("/peers/openmvs/bin")
        method = rb.parse_method_spec(
            "o=openmvs --resolution_level 1 --max_threads 2 --number-views 8")
        command = [str(c) for c in rb.openmvs_command(
            method, args, openmvs, Path("/o/o"), Path("/o/o/runs/run_1"))]
        self.assertEqual(command[0], "env")
        self.assertEqual(command[-4:], ["/peers/openmvs/run_openmvs.sh",
                                        "/o/o", "/o/o/runs/run_1", "1"])
        env = command[1:-4]
        self.assertIn("OPENMVS_BIN=/peers/openmvs/bin", env)
        self.assertIn("THREADS=2", env)
        self.assertIn("DENSIFY_ARGS=--number-views 8", env)
        self.assertIn("MAX_RES=640", env)
        # No colmap binary: the script hands .bin models to OpenMVS itself.
        self.assertFalse(any(e.startswith("COLMAP=") for e in env))
        self.assertEqual(rb.openmvs_settings(method, args),
                         {"repeats": 3, "resolution_level": 1,
                          "max_threads": 2})

    def test_dir_from_environment(self):
        saved = os.environ.get(rb.OPENMVS_ENV)
        os.environ[rb.OPENMVS_ENV] = "/elsewhere/openmvs"
        try:
            args = rb.parse_args(["--scene", "/s", "--output", "/o"])
        finally:
            if saved is None:
                del os.environ[rb.OPENMVS_ENV]
            else:
                os.environ[rb.OPENMVS_ENV] = saved
        self.assertEqual(args.openmvs_dir, Path("/elsewhere/openmvs"))
        self.assertEqual(args.openmvs_repeats, 3)


class RepeatsTest(unittest.TestCase):
    @staticmethod
    def runs(f1s, points=None):
        points = points or [100] * len(f1s)
        return [{"run": i + 1, "f1": f1,
                 "f1_wide": None if f1 is None else f1 + 10,
                 "textureless_completeness": None if f1 is None else f1 / 2,
                 "densify_seconds": 10.0 * (i + 1), "import_seconds": 1.0,
                 "points": n, "peak_rss_mb": 100.0 + i}
                for i, (f1, n) in enumerate(zip(f1s, points))]

    def test_median_mean_and_range(self):
        summary = rb.summarize_repeats(self.runs([30.0, 10.0, 20.0]))
        self.assertEqual(summary["count"], 3)
        self.assertEqual(summary["headline_run"], 3)  # F1 20: the median
        self.assertEqual(summary["headline_rule"], "median F1 2 cm")
        self.assertAlmostEqual(summary["mean"]["f1"], 20.0)
        self.assertEqual(summary["range"]["f1"], [10.0, 30.0])
        self.assertAlmostEqual(summary["mean"]["textureless_completeness"],
                               10.0)
        self.assertEqual(summary["range"]["densify_seconds"], [10.0, 30.0])
        self.assertEqual(len(summary["runs"]), 3)

    def test_even_count_takes_the_lower_middle_run(self):
        summary = rb.summarize_repeats(self.runs([10.0, 40.0, 20.0, 30.0]))
        self.assertEqual(summary["headline_run"], 3)
        self.assertAlmostEqual(summary["mean"]["f1"], 25.0)
        self.assertEqual(rb.summarize_repeats(self.runs([7.0]))
                         ["headline_run"], 1)

    def test_without_ground_truth_by_points(self):
        runs = self.runs([None, None, None], points=[5, 9, 7])
        summary = rb.summarize_repeats(runs)
        self.assertEqual(summary["headline_run"], 3)
        self.assertEqual(summary["headline_rule"], "median fused points")
        self.assertIsNone(summary["mean"]["f1"])
        self.assertIsNone(summary["range"]["f1"])


# Stands in for shared/peers/openmvs/run_openmvs.sh: DENSE OUTDIR [LEVEL].
# Run k writes a cloud of the k-th count of points.txt (so that the fake
# evaluator below gives each run its own F1) and its timing.
FAKE_RUN_OPENMVS = r"""#!/usr/bin/env python3
import json, os, pathlib, sys
here = pathlib.Path(__file__).parent
dense, outdir = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
assert (dense / "images").is_dir() and (dense / "sparse").is_dir(), dense
calls = here / "calls.txt"
done = len(calls.read_text().splitlines()) if calls.exists() else 0
with open(calls, "a") as f:
    f.write(json.dumps({"argv": sys.argv[1:], "bin": os.environ.get("OPENMVS_BIN"),
                        "threads": os.environ.get("THREADS"),
                        "densify_args": os.environ.get("DENSIFY_ARGS")}) + "\n")
if "--fail" in os.environ.get("DENSIFY_ARGS", ""):
    print("DensifyPointCloud failed", file=sys.stderr)
    sys.exit(1)
counts = [int(n) for n in (here / "points.txt").read_text().split()]
n = counts[done % len(counts)]
(outdir / "work").mkdir(parents=True, exist_ok=True)
(outdir / "work" / "depth0000.dmap").write_bytes(b"DR")
(outdir / "work" / "densify.log").write_text("densified")
(outdir / "openmvs.ply").write_bytes(
    b"ply\nformat binary_little_endian 1.0\nelement vertex %d\n"
    b"property float x\nproperty float y\nproperty float z\nend_header\n" % n
    + b"\0" * (12 * n))
(outdir / "openmvs_timing.json").write_text(json.dumps(
    {"import_s": 0.5, "densify_s": float(n) / 10, "points": n,
     "peak_rss_mb": 100.0 + n}))
"""

# InterfaceCOLMAP and DensifyPointCloud for the probe: present and loadable
# (a --help that fails without naming missing shared libraries still runs;
# the fake run_openmvs.sh above does the work).
FAKE_OPENMVS_BINARY = "#!/bin/sh\necho 'usage: DensifyPointCloud [options]'\nexit 1\n"

# Scores a --fused_path cloud: F1 2 cm = its number of points; no depth maps.
FAKE_EVALUATE_CLOUD = r"""#!/usr/bin/env python3
import json, re, sys, pathlib
args = sys.argv[1:]
fused = pathlib.Path(args[args.index("--fused_path") + 1])
n = int(re.search(rb"element vertex (\d+)", fused.read_bytes()).group(1))
pathlib.Path(args[args.index("--output_json") + 1]).write_text(json.dumps({
    "num_fused_points": n, "num_depth_maps_found": 0, "fused_path": str(fused),
    "cloud": {"tolerances": [0.02, 0.1], "f1": [float(n), n + 10.0],
              "accuracy": [60.0, 95.0], "completeness": [40.0, 85.0],
              "textureless_completeness": [n / 2.0, 20.0]}}))
"""


def make_executable(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    path.chmod(path.stat().st_mode | stat.S_IEXEC)


class OpenMvsRunTest(unittest.TestCase):
    """Whole runs of openmvs methods against a fake peer folder."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        root = Path(self.tmp.name)
        self.scene = root / "scene"
        for folder in ("images", "sparse", "stereo", "gt/depth_maps"):
            (self.scene / folder).mkdir(parents=True)
        (self.scene / "images" / "view_000.png").write_bytes(b"img")
        (self.scene / "sparse" / "cameras.bin").write_bytes(b"cam")
        (self.scene / "stereo" / "patch-match.cfg").write_text(
            "view_000.png\n__auto__, 20\n")
        self.peer = root / "peers" / "openmvs"
        make_executable(self.peer / "run_openmvs.sh", FAKE_RUN_OPENMVS)
        for binary in rb.OpenMvs.BINARIES:
            make_executable(self.peer / "bin" / binary, FAKE_OPENMVS_BINARY)
        (self.peer / "points.txt").write_text("30 10 20")
        self.evaluate = root / "bin" / "dvp_evaluate"
        make_executable(self.evaluate, FAKE_EVALUATE_CLOUD)
        self.output = root / "out"

    def tearDown(self):
        self.tmp.cleanup()

    def run_main(self, *extra, peer=None):
        out, err = io.StringIO(), io.StringIO()
        with redirect_stdout(out), redirect_stderr(err):
            # No colmap at all: OpenMVS needs none of its commands.
            code = rb.main(["--scene", str(self.scene), "--output",
                            str(self.output), "--colmap",
                            str(self.output / "no_colmap"),
                            "--evaluate", str(self.evaluate),
                            "--openmvs_dir", str(peer or self.peer)]
                           + list(extra))
        return code, out.getvalue(), err.getvalue()

    def calls(self):
        path = self.peer / "calls.txt"
        return [json.loads(line) for line in path.read_text().splitlines()] \
            if path.exists() else []

    def test_repeats_scored_and_the_median_run_is_the_headline(self):
        code, out, err = self.run_main(
            "--method", "omvs=openmvs --number-views 8")
        self.assertEqual(code, 0, out + err)
        calls = self.calls()
        self.assertEqual(len(calls), 3)  # --openmvs_repeats defaults to 3
        workspace = self.output / "omvs"
        for index, call in enumerate(calls, 1):
            self.assertEqual(call["argv"], [
                str(workspace),
                str(workspace / "runs" / ("run_%d" % index)), "0"])
            self.assertEqual(call["bin"], str(self.peer / "bin"))
            self.assertEqual(call["densify_args"], "--number-views 8")
        result = json.loads((workspace / "result.json").read_text())
        self.assertEqual(result["status"], "ok")
        repeats = result["repeats"]
        self.assertEqual([r["f1"] for r in repeats["runs"]],
                         [30.0, 10.0, 20.0])
        self.assertEqual([r["textureless_completeness"]
                          for r in repeats["runs"]], [15.0, 5.0, 10.0])
        self.assertEqual([r["densify_seconds"] for r in repeats["runs"]],
                         [3.0, 1.0, 2.0])
        self.assertEqual([r["points"] for r in repeats["runs"]], [30, 10, 20])
        self.assertAlmostEqual(repeats["mean"]["f1"], 20.0)
        self.assertEqual(repeats["range"]["f1"], [10.0, 30.0])
        # Run 3 has the median F1 (20): the headline evaluation, cloud,
        # kernel seconds (its densify) and memory are its.
        self.assertEqual(repeats["headline_run"], 3)
        self.assertEqual(result["evaluation"]["cloud"]["f1"][0], 20.0)
        self.assertEqual(result["fused_points"], 20)
        self.assertEqual(result["kernel_seconds"], 2.0)
        self.assertEqual(result["import_seconds"], 0.5)
        self.assertEqual(result["peak_rss_mb"], 120.0)
        self.assertIn("n/a", result["depth_maps"])
        self.assertEqual((workspace / "fused.ply").read_bytes(),
                         (workspace / "runs" / "run_3" / "openmvs.ply")
                         .read_bytes())
        self.assertEqual(json.loads((workspace / "evaluation.json")
                                    .read_text())["num_fused_points"], 20)
        # OpenMVS's depth maps are dropped once scored, its logs kept.
        work = workspace / "runs" / "run_1" / "work"
        self.assertFalse((work / "depth0000.dmap").exists())
        self.assertTrue((work / "densify.log").is_file())
        # Each run was scored on its own cloud.
        evaluations = [c for c in result["commands"] if "--fused_path" in c]
        self.assertEqual(len(evaluations), 3)
        self.assertTrue(evaluations[1][evaluations[1].index("--fused_path")
                                       + 1].endswith("run_2/openmvs.ply"))
        table = (self.output / "results.md").read_text()
        self.assertIn("| omvs | 20.00 |", table)
        self.assertIn("ok (median of 3 runs, F1 2 cm 10.00–30.00)", table)
        # No depth maps: no preview column for OpenMVS.
        report = json.loads((self.output / "results.json").read_text())
        self.assertEqual(report["side_by_side"], [])

    def test_repeat_flags_and_resume(self):
        code, _, err = self.run_main("--openmvs_repeats", "2",
                                     "--method", "a=openmvs",
                                     "--method", "b=openmvs --repeats 1")
        self.assertEqual(code, 0, err)
        self.assertEqual(len(self.calls()), 3)
        by_name = {m["name"]: m for m in json.loads(
            (self.output / "results.json").read_text())["methods"]}
        self.assertEqual(by_name["a"]["repeats"]["count"], 2)
        self.assertEqual(by_name["b"]["repeats"]["count"], 1)
        (self.peer / "calls.txt").unlink()
        code, out, _ = self.run_main("--resume", "--openmvs_repeats", "2",
                                     "--method", "a=openmvs",
                                     "--method", "b=openmvs --repeats 1")
        self.assertEqual(code, 0)
        self.assertEqual(self.calls(), [])
        self.assertIn("== a: reusing", out)
        # Another repeat count is another definition: run again.
        code, out, _ = self.run_main("--resume", "--method", "a=openmvs")
        self.assertNotIn("reusing", out)
        self.assertEqual(len(self.calls()), 3)

    def test_missing_binaries_say_so_in_one_line(self):
        missing = Path(self.tmp.name) / "nowhere"
        code, out, err = self.run_main("--method", "omvs=openmvs",
                                       peer=missing)
        self.assertEqual(code, 0, err)
        lines = [line for line in out.splitlines()
                 if "not available" in line and not line.startswith("|")]
        self.assertEqual(len(lines), 1, out)
        self.assertIn(str(missing / "run_openmvs.sh"), lines[0])
        self.assertIn(rb.OPENMVS_ENV, lines[0])
        report = json.loads((self.output / "results.json").read_text())
        self.assertEqual(report["methods"][0]["status"], "not available")
        self.assertIsNone(report["methods"][0]["evaluation"])

    def test_binaries_that_cannot_start_are_not_available(self):
        make_executable(self.peer / "bin" / "DensifyPointCloud",
                        "#!/bin/sh\necho 'DensifyPointCloud: error while "
                        "loading shared libraries: libopencv_core.so.406' "
                        ">&2\nexit 127\n")
        code, out, _ = self.run_main("--method", "omvs=openmvs")
        self.assertEqual(code, 0)
        report = json.loads((self.output / "results.json").read_text())
        message = report["methods"][0]["message"]
        self.assertEqual(report["methods"][0]["status"], "not available")
        self.assertIn("libopencv_core.so.406", message)
        self.assertIn("runtime packages", message)
        self.assertEqual(self.calls(), [])

    def test_failed_run_is_reported(self):
        code, _, _ = self.run_main("--method", "omvs=openmvs --fail")
        self.assertEqual(code, 1)
        result = json.loads((self.output / "omvs" / "result.json")
                            .read_text())
        self.assertEqual(result["status"], "failed")
        self.assertIn("OpenMVS run 1 exited with 1", result["message"])
        self.assertIn("openmvs_run1.log", result["message"])
        self.assertEqual(len(self.calls()), 1)  # no run after a failure


if __name__ == "__main__":
    unittest.main()
