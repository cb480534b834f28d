#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Tests of run_suite.py and of the runner's bootstrap for scenes without
monocular depth. Standard library only:
python3 -m unittest benchmark/run_suite_test.py"""

import io
import json
import stat
import sys
import tempfile
import unittest
from contextlib import redirect_stdout, redirect_stderr
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run_benchmark as rb  # noqa: E402
import run_suite as rs  # noqa: E402
from run_benchmark_test import FAKE_COLMAP, FAKE_EVALUATE  # noqa: E402

# Renders a scene whose images, sparse model and configs run_benchmark.py
# accepts; the scene's seed becomes its fake F1 through the evaluator below.
FAKE_MAKE_SCENE = r'''#!/usr/bin/env python3
import sys, pathlib
args = sys.argv[1:]
out = pathlib.Path(args[args.index("--output_path") + 1])
for folder in ("images", "sparse", "stereo", "gt/depth_maps", "mono_depth"):
    (out / folder).mkdir(parents=True, exist_ok=True)
(out / "images" / "view_000.png").write_bytes(b"img")
(out / "sparse" / "cameras.bin").write_bytes(b"cam")
(out / "stereo" / "patch-match.cfg").write_text("view_000.png\n__auto__, 2\n")
(out / "gt" / "depth_maps" / "view_000.png.bin").write_bytes(b"g")
(out / "mono_depth" / "view_000.npy").write_bytes(b"m")
(out / "gt" / "scene.json").write_text("{}")
with open(pathlib.Path(__file__).with_name("renders.txt"), "a") as f:
    f.write(" ".join(args) + "\n")
'''


class SuiteFileTest(unittest.TestCase):
    def write(self, text):
        tmp = tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False)
        tmp.write(text)
        tmp.close()
        self.addCleanup(Path(tmp.name).unlink)
        return tmp.name

    def test_parses_generated_and_real_scenes(self):
        scenes = rs.read_suite(self.write(
            "# comment\n\na: gen --preset small --seed 3  # trailing\n"
            "b: real data/ws\n"))
        self.assertEqual([s.name for s in scenes], ["a", "b"])
        self.assertEqual(scenes[0].kind, "gen")
        self.assertEqual(scenes[0].args, ["--preset", "small", "--seed", "3"])
        self.assertEqual(scenes[1].args, ["data/ws"])

    def test_errors_name_the_line(self):
        for text, needle in (("a gen --seed 1\n", ":1"),
                             ("a: fly\n", "neither gen nor real"),
                             ("a: real x y\n", "one workspace path"),
                             ("a: gen --output_path x\n", "--output_path"),
                             ("a: gen\na: gen\n", "twice"),
                             ("# nothing\n", "no scene")):
            with self.assertRaises(rb.BenchmarkError) as caught:
                rs.read_suite(self.write(text))
            self.assertIn(needle, str(caught.exception))

    def test_default_suite_has_eight_generated_scenes_and_three_real(self):
        scenes = rs.read_suite("default")
        self.assertGreaterEqual(sum(s.kind == "gen" for s in scenes), 8)
        self.assertEqual(sum(s.kind == "real" for s in scenes), 3)

    def test_holdout_suite_is_the_default_kinds_with_unseen_seeds(self):
        def seeds(scenes):
            return {s.name: s.args[s.args.index("--seed") + 1] for s in scenes
                    if s.kind == "gen"}
        default, holdout = seeds(rs.read_suite("default")), seeds(rs.read_suite("holdout"))
        self.assertEqual(set(holdout), set(default))
        self.assertFalse(set(holdout.values()) & set(default.values()))


class BootstrapTest(unittest.TestCase):
    def test_without_mono_depth_a_first_run_feeds_the_prior(self):
        colmap = rb.Colmap.__new__(rb.Colmap)
        colmap.path = "colmap"
        colmap._options = {"dvp_patch_match_stereo": set(),
                           "dvp_prior_extractor": set()}
        method = rb.parse_method_spec("d=dvp --DvpPatchMatchStereo.seed 1")
        steps = rb.method_commands(method, colmap, Path("/ws"), [],
                                   has_mono=False)
        self.assertEqual([s for s, _ in steps],
                         ["bootstrap", "priors", "kernel"])
        self.assertIn("--DvpPatchMatchStereo.geom_consistency",
                      steps[0][1])
        kernel = steps[2][1]
        self.assertIn("--DvpPatchMatchStereo.overwrite", kernel)
        self.assertEqual(kernel[-2:], ["--DvpPatchMatchStereo.seed", "1"])
        with_mono = rb.method_commands(method, colmap, Path("/ws"), [],
                                       has_mono=True)
        self.assertEqual([s for s, _ in with_mono], ["priors", "kernel"])
        no_priors = rb.parse_method_spec("d=dvp --no_priors")
        self.assertEqual([s for s, _ in rb.method_commands(
            no_priors, colmap, Path("/ws"), [], has_mono=False)], ["kernel"])


def write_results(output, scene, methods):
    folder = output / scene
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "results.json").write_text(json.dumps(
        {"gpu": "Fake GPU", "methods": methods}))


def gen_method(name, f1, textureless, fattening=None):
    return {"name": name, "status": "ok", "kernel_seconds": 1.0,
            "peak_gpu_mib": 100, "fused_points": 10, "evaluation": {
                "cloud": {"tolerances": [0.02, 0.1], "f1": [f1, f1 + 10],
                          "textureless_completeness": [textureless, 0]},
                "depth_maps": {"mean": {"edge_fattening": fattening}}}}


def real_method(name, agreement, points):
    return {"name": name, "status": "ok", "kernel_seconds": 1.0,
            "peak_gpu_mib": 100, "fused_points": points, "evaluation": {
                "consistency": {"mean": {"coverage": 50.0,
                                         "agreement": agreement}}}}


class ReportTest(unittest.TestCase):
    def test_mean_and_minimum_against_the_baseline(self):
        with tempfile.TemporaryDirectory() as tmp:
            output = Path(tmp)
            write_results(output, "a", [gen_method("stock", 20, 2),
                                        gen_method("dvp", 40, 10, 30.0)])
            write_results(output, "b", [gen_method("stock", 60, 4),
                                        gen_method("dvp", 58, 2, 50.0)])
            # A scene the method lacks leaves the ratio's pairing alone.
            write_results(output, "d", [gen_method("stock", 50, 30)])
            write_results(output, "r", [real_method("stock", 80, 1000),
                                        real_method("dvp", 85, 900)])
            scenes = [rs.Scene("a", "gen", [], ""),
                      rs.Scene("b", "gen", [], ""),
                      rs.Scene("d", "gen", [], ""),
                      rs.Scene("r", "real", ["x"], ""),
                      rs.Scene("c", "gen", [], "")]
            markdown, report = rs.suite_report(scenes, output, "stock")
        dvp = report["generated_summary"]["dvp"]
        self.assertAlmostEqual(dvp["mean_delta_f1"], 9.0)
        self.assertAlmostEqual(dvp["min_delta_f1"], -2.0)
        self.assertAlmostEqual(dvp["mean_f1"], 49.0)
        self.assertAlmostEqual(dvp["textureless_ratio"], 2.0)
        self.assertAlmostEqual(dvp["mean_fattening"], 40.0)
        self.assertIsNone(report["generated_summary"]["stock"]["mean_fattening"])
        real = report["real_summary"]["dvp"]
        self.assertAlmostEqual(real["min_delta_agreement"], 5.0)
        self.assertAlmostEqual(real["min_points_ratio"], 0.9)
        self.assertEqual(report["missing"], ["c"])
        self.assertIn("| a | dvp | 40.00 | 50.00 | 10.00 | 30.0 | 20.00 |", markdown)
        self.assertIn("| dvp | 2 | 49.00 | 9.00 | -2.00 | 6.00 | 2.00 |",
                      markdown)
        self.assertIn("- GPU: Fake GPU", markdown)


def openmvs_method(name, f1s, textureless):
    """An openmvs result as run_benchmark.py writes it: its runs, their
    mean and range, the median run's evaluation, no depth maps."""
    runs = [{"run": i + 1, "f1": f1, "f1_wide": f1 + 10,
             "textureless_completeness": textureless,
             "densify_seconds": 20.0 + i, "points": 1000}
            for i, f1 in enumerate(f1s)]
    summary = rb.summarize_repeats(runs)
    headline = runs[summary["headline_run"] - 1]
    result = gen_method(name, headline["f1"], textureless, fattening=0.0)
    result["evaluation"]["num_depth_maps_found"] = 0
    result["kernel_seconds"] = headline["densify_seconds"]
    result["repeats"] = summary
    return result


class OpenMvsReportTest(unittest.TestCase):
    def test_mean_and_range_of_runs_and_the_openmvs_baseline(self):
        with tempfile.TemporaryDirectory() as tmp:
            output = Path(tmp)
            # a: OpenMVS runs 35.0, 36.5, 34.4 (mean 35.3, median 35.0).
            write_results(output, "a", [
                gen_method("stock", 20, 2),
                gen_method("dvp", 40.3, 10, 30.0),
                openmvs_method("openmvs", [35.0, 36.5, 34.4], 5)])
            write_results(output, "b", [
                gen_method("stock", 60, 4),
                gen_method("dvp", 58, 8, 50.0),
                openmvs_method("openmvs", [60.0, 61.0, 62.0], 4)])
            # c: OpenMVS missing on that machine; no delta, no ratio there.
            write_results(output, "c", [
                gen_method("stock", 50, 30), gen_method("dvp", 10, 1),
                {"name": "openmvs", "status": "not available",
                 "message": "OpenMVS not found", "evaluation": None}])
            scenes = [rs.Scene(n, "gen", [], "") for n in ("a", "b", "c")]
            markdown, report = rs.suite_report(scenes, output, "openmvs")
        metrics = report["table"]["a"]["openmvs"]
        self.assertAlmostEqual(metrics["f1"], 35.3)  # the mean, not the median
        self.assertEqual(metrics["f1_range"], [34.4, 36.5])
        self.assertAlmostEqual(metrics["kernel_seconds"], 21.0)  # mean densify
        self.assertIsNone(metrics["fattening"])  # no depth maps: n/a
        self.assertIsNone(report["table"]["c"]["openmvs"]["f1"])
        dvp = report["generated_summary"]["dvp"]
        self.assertAlmostEqual(dvp["mean_delta_f1"], (5.0 - 3.0) / 2)
        self.assertAlmostEqual(dvp["min_delta_f1"], -3.0)
        self.assertAlmostEqual(dvp["textureless_ratio"], 9.0 / 4.5)
        stock = report["generated_summary"]["stock"]
        self.assertAlmostEqual(stock["mean_delta_f1"], (-15.3 - 1.0) / 2)
        self.assertEqual(report["generated_summary"]["openmvs"]["num_scenes"],
                         2)
        self.assertIn("| a | openmvs | 35.30 (34.40–36.50) | 45.30 | 5.00 | "
                      "n/a |  | 21.0 |", markdown)
        self.assertIn("| a | dvp | 40.30 | 50.30 | 10.00 | 30.0 | 5.00 |",
                      markdown)
        self.assertIn("mean F1 − openmvs", markdown)
        self.assertIn("| dvp | 3 | 36.10 | 1.00 | -3.00 |", markdown)


class WholeSuiteTest(unittest.TestCase):
    def test_renders_once_runs_each_scene_and_resumes(self):
        # First with two scenes at once, then serially from the results.
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)
            tools = {}
            for name, text in (("colmap", FAKE_COLMAP),
                               ("dvp_evaluate", FAKE_EVALUATE),
                               ("dvp_make_scene", FAKE_MAKE_SCENE)):
                path = root / "bin" / name
                path.parent.mkdir(exist_ok=True)
                path.write_text(text)
                path.chmod(path.stat().st_mode | stat.S_IEXEC)
                tools[name] = path
            suite = root / "suite.txt"
            suite.write_text("x: gen --preset small --seed 1\n"
                             "y: gen --preset small --seed 2\n")
            argv = ["--suite", str(suite), "--output", str(root / "out"),
                    "--colmap", str(tools["colmap"]),
                    "--evaluate", str(tools["dvp_evaluate"]),
                    "--make_scene", str(tools["dvp_make_scene"]),
                    "--method", "stock=stock", "--method", "s2=stock",
                    "--gen_flags", "--width 64 --height 40"]
            out, err = io.StringIO(), io.StringIO()
            with redirect_stdout(out), redirect_stderr(err):
                code = rs.main(argv + ["--jobs", "2"])  # scenes in parallel
            self.assertEqual(code, 0, err.getvalue())
            renders = (root / "bin" / "renders.txt").read_text().splitlines()
            self.assertEqual(len(renders), 2)
            self.assertIn("--seed 1 --width 64 --height 40 --output_path",
                          renders[0] + renders[1])
            report = json.loads((root / "out" / "suite.json").read_text())
            self.assertEqual(sorted(report["table"]), ["x", "y"])
            self.assertAlmostEqual(
                report["generated_summary"]["s2"]["mean_delta_f1"], 0.0)
            # Again: nothing is rendered or run a second time.
            (root / "bin" / "calls.txt").unlink()
            with redirect_stdout(io.StringIO()), redirect_stderr(io.StringIO()):
                self.assertEqual(rs.main(argv), 0)
            self.assertEqual(len((root / "bin" / "renders.txt").read_text()
                                 .splitlines()), 2)
            self.assertFalse((root / "bin" / "calls.txt").exists())


if __name__ == "__main__":
    unittest.main()
