#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Runs stock COLMAP and DVP-MVS methods over a suite of scenes and prints
one table: per scene and method, then the mean and the minimum of each
method minus the baseline (stock).

A suite file has one scene per line (`#` starts a comment):
  NAME: gen FLAGS...     a scene dvp_make_scene renders with FLAGS
  NAME: real PATH        a COLMAP dense workspace (real photographs, no
                         ground truth); PATH is relative to --data_root
Generated scenes are rendered into OUTPUT/scenes/NAME once and reused.
Each scene's methods run through run_benchmark.py into OUTPUT/NAME/, always
with --resume, so a suite cut short continues where it stopped, and
--report_only rebuilds the table from the finished results.
Standard library only.
"""

import argparse
import concurrent.futures
import json
import shlex
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run_benchmark as rb  # noqa: E402
import stock_baselines  # noqa: E402

SUITE_DIR = Path(__file__).resolve().parent / "suites"
KINDS = ("gen", "real")
HEADLINE = 0.02
WIDE = 0.10


class Scene:
    def __init__(self, name, kind, args, source):
        self.name = name
        self.kind = kind
        self.args = args  # dvp_make_scene flags, or [PATH]
        self.source = source


def parse_suite_line(line, source):
    name, sep, rest = line.partition(":")
    name = name.strip()
    tokens = shlex.split(rest)
    if not sep or not rb.NAME_PATTERN.match(name) or not tokens:
        raise rb.BenchmarkError(
            "%s: expected 'NAME: gen FLAGS...' or 'NAME: real PATH', got %r"
            % (source, line))
    kind, args = tokens[0], tokens[1:]
    if kind not in KINDS:
        raise rb.BenchmarkError("%s: scene kind %r is neither gen nor real"
                                % (source, kind))
    if kind == "real" and len(args) != 1:
        raise rb.BenchmarkError("%s: a real scene takes one workspace path"
                                % source)
    if kind == "gen" and "--output_path" in args:
        raise rb.BenchmarkError("%s: the suite chooses --output_path itself"
                                % source)
    return Scene(name, kind, args, source)


def read_suite(path):
    path = Path(path)
    if not path.is_file() and (SUITE_DIR / (str(path) + ".txt")).is_file():
        path = SUITE_DIR / (str(path) + ".txt")
    if not path.is_file():
        raise rb.BenchmarkError("suite file %s not found (give a path or a "
                                "name in benchmark/suites/)" % path)
    scenes = []
    for number, raw in enumerate(path.read_text().splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if line:
            scenes.append(parse_suite_line(line, "%s:%d" % (path, number)))
    names = [s.name for s in scenes]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise rb.BenchmarkError("%s names scenes twice: %s"
                                % (path, ", ".join(duplicates)))
    if not scenes:
        raise rb.BenchmarkError("%s lists no scene" % path)
    return scenes


def suite_name(suite):
    """The name baselines are filed under: the suite file's stem."""
    return Path(suite).stem


def scene_path(scene, args):
    if scene.kind == "real":
        path = Path(scene.args[0])
        return path if path.is_absolute() else args.data_root / path
    return args.output / "scenes" / scene.name


def render_scene(scene, path, args):
    if (path / "gt" / "scene.json").is_file():
        return 0  # scene.json is written last: the scene is complete
    command = [str(args.make_scene)] + scene.args + args.gen_flags + [
        "--output_path", str(path)]
    print("== render %s: %s" % (scene.name, " ".join(command)), flush=True)
    if args.dry_run:
        return 0
    path.parent.mkdir(parents=True, exist_ok=True)
    log = args.output / "logs" / ("render_%s.log" % scene.name)
    returncode, _ = rb.run_logged(command, log, False)
    if returncode != 0:
        print("  render failed; see %s" % log, flush=True)
    return returncode


def benchmark_argv(scene, path, args):
    argv = ["--scene", str(path), "--output", str(args.output / scene.name),
            "--colmap", str(args.colmap), "--evaluate", str(args.evaluate),
            "--resume", "--num_preview_views", str(args.num_preview_views)]
    for spec in args.method:
        argv += ["--method", spec]
    for preset in args.preset:
        argv += ["--preset", preset]
    if args.max_image_size is not None and scene.kind == "real":
        argv += ["--max_image_size", str(args.max_image_size)]
    if args.gpu_index >= 0:
        argv += ["--gpu_index", str(args.gpu_index)]
    if args.dry_run:
        argv.append("--dry_run")
    return argv


def run_scene(scene, args):
    """Renders (generated scenes) and benchmarks one scene; its exit code.
    With --jobs > 1 the benchmark runs as a child process logging to
    OUTPUT/logs/NAME.log, so that parallel scenes do not mix their output."""
    path = scene_path(scene, args)
    if scene.kind == "gen" and render_scene(scene, path, args) != 0:
        return 1
    argv = benchmark_argv(scene, path, args)
    if args.dry_run and not (path / "stereo").is_dir():
        # Not rendered (a dry run renders nothing): the runner would refuse it.
        print("== %s: run_benchmark.py %s" % (scene.name, " ".join(argv)),
              flush=True)
        return 0
    if args.jobs <= 1:
        return rb.main(argv)
    log = args.output / "logs" / ("%s.log" % scene.name)
    print("== %s: running, log %s" % (scene.name, log), flush=True)
    code, _ = rb.run_logged([sys.executable, str(Path(rb.__file__))] + argv,
                            log, False)
    print("== %s: finished with %d" % (scene.name, code), flush=True)
    return code


def load_results(output, scene):
    path = output / scene.name / "results.json"
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def scene_metrics(result, kind):
    """The suite's numbers of one method on one scene; None where missing."""
    evaluation = result.get("evaluation") if result.get("status") == "ok" \
        else None
    metrics = {"kernel_seconds": result.get("kernel_seconds"),
               "peak_gpu_mib": result.get("peak_gpu_mib"),
               "fused_points": result.get("fused_points")}
    if kind == "gen":
        metrics["f1"] = rb.metric_at(evaluation, "f1", HEADLINE)
        metrics["f1_wide"] = rb.metric_at(evaluation, "f1", WIDE)
        metrics["textureless"] = rb.metric_at(
            evaluation, "textureless_completeness", HEADLINE)
        depth_mean = ((evaluation or {}).get("depth_maps") or {}).get("mean") or {}
        metrics["fattening"] = depth_mean.get("edge_fattening")
    else:
        mean = ((evaluation or {}).get("consistency") or {}).get("mean") or {}
        metrics["coverage"] = mean.get("coverage")
        metrics["agreement"] = mean.get("agreement")
    repeats = result.get("repeats") if evaluation is not None else None
    if repeats:
        # OpenMVS is not deterministic (F1 2 cm 1.4-3.8 points apart over
        # three identical runs of one room, see README):
        # its numbers are the means over its runs, F1 with their range.
        mean, spread = repeats["mean"], repeats["range"]
        metrics["kernel_seconds"] = mean.get("densify_seconds")
        if kind == "gen":
            metrics.update(f1=mean.get("f1"), f1_range=spread.get("f1"),
                           f1_wide=mean.get("f1_wide"),
                           textureless=mean.get("textureless_completeness"))
    if evaluation is not None and evaluation.get("num_depth_maps_found") == 0:
        # No COLMAP depth maps (OpenMVS): the depth-map numbers would only
        # count every pixel a miss.
        for key in ("fattening", "coverage", "agreement"):
            if key in metrics:
                metrics[key] = None
    return metrics


def collect(scenes, output, lookup=None, scene_dirs=None):
    """{scene name: {method name: metrics}}, in suite order. Where stock
    has no result of its own (no GPU here), lookup supplies its recorded
    one for the scene rendered at scene_dirs[name], if still valid."""
    table = {}
    for scene in scenes:
        report = load_results(output, scene)
        methods = {} if report is None else {
            m["name"]: scene_metrics(m, scene.kind)
            for m in report.get("methods", [])}
        if lookup is not None and scene.kind == "gen" and \
                (methods.get(stock_baselines.METHOD) or {}).get("f1") is None:
            record = lookup.find(scene.name, scene_dirs[scene.name])
            if record is not None:
                methods = dict(methods)
                methods[stock_baselines.METHOD] = scene_metrics(
                    stock_baselines.as_method_result(record), scene.kind)
        if methods:
            table[scene.name] = methods
    return table


def summarize(values):
    values = [v for v in values if v is not None]
    if not values:
        return None, None
    return sum(values) / len(values), min(values)


def method_names(table):
    names = []
    for methods in table.values():
        for name in methods:
            if name not in names:
                names.append(name)
    return names


def fmt(value, digits=2):
    return rb.format_value(value, digits)


def fmt_f1(metrics):
    """F1, and for a method run several times the range of its runs:
    '35.30 (35.00–36.50)'."""
    spread = metrics.get("f1_range")
    if metrics.get("f1") is None or not spread:
        return fmt(metrics.get("f1"))
    return "%s (%s–%s)" % (fmt(metrics["f1"]), fmt(spread[0]), fmt(spread[1]))


def difference(metrics, base, key):
    """metrics[key] - base[key], None where either is missing."""
    if metrics.get(key) is None or base.get(key) is None:
        return None
    return metrics[key] - base[key]


def scenes_with_results(scenes, table, kind):
    """The names of the suite's scenes of `kind` that have results, and the
    names of the methods that ran on any of them."""
    names = [s.name for s in scenes if s.kind == kind and s.name in table]
    return names, method_names({n: table[n] for n in names})


def results(scene_names, table, methods, baseline):
    """(scene, method, its metrics, the baseline's metrics) of each result,
    scene by scene in suite order."""
    for scene in scene_names:
        base = table[scene].get(baseline, {})
        for name in methods:
            metrics = table[scene].get(name)
            if metrics is not None:
                yield scene, name, metrics, base


def generated_section(scenes, table, baseline):
    gen, names = scenes_with_results(scenes, table, "gen")
    if not gen:
        return [], {}
    header = ["scene", "method", "F1 2 cm", "F1 10 cm",
              "textureless comp 2 cm", "fattened at edges %",
              "F1 2 cm − %s" % baseline, "kernel s", "peak GPU MiB"]
    rows = []
    for scene, name, m, base in results(gen, table, names, baseline):
        rows.append([scene, name, fmt_f1(m), fmt(m["f1_wide"]),
                     fmt(m["textureless"]), fmt(m.get("fattening"), 1),
                     fmt(difference(m, base, "f1")) if name != baseline else "",
                     fmt(m["kernel_seconds"], 1),
                     fmt(m["peak_gpu_mib"], 0)])
    summary = {}
    summary_rows = []
    for name in names:
        f1 = [table[s].get(name, {}).get("f1") for s in gen]
        deltas = [difference(table[s].get(name, {}), table[s].get(baseline, {}), "f1")
                  for s in gen]
        tl = [table[s].get(name, {}).get("textureless") for s in gen]
        # The ratio compares the two methods on the scenes both have.
        paired = [s for s in gen
                  if table[s].get(name, {}).get("textureless") is not None and
                  table[s].get(baseline, {}).get("textureless") is not None]
        mean_tl, _ = summarize(tl)
        mean_paired_tl, _ = summarize(
            [table[s][name]["textureless"] for s in paired])
        mean_base_tl, _ = summarize(
            [table[s][baseline]["textureless"] for s in paired])
        mean_delta, min_delta = summarize(deltas)
        mean_fat, _ = summarize([table[s].get(name, {}).get("fattening") for s in gen])
        ratio = (mean_paired_tl / mean_base_tl) if mean_paired_tl is not None \
            and mean_base_tl else None
        entry = {"mean_f1": summarize(f1)[0], "mean_delta_f1": mean_delta,
                 "min_delta_f1": min_delta, "mean_textureless": mean_tl,
                 "textureless_ratio": ratio, "mean_fattening": mean_fat,
                 "num_scenes": sum(v is not None for v in f1)}
        summary[name] = entry
        summary_rows.append([
            name, str(entry["num_scenes"]), fmt(entry["mean_f1"]),
            fmt(mean_delta) if name != baseline else "",
            fmt(min_delta) if name != baseline else "",
            fmt(mean_tl), fmt(ratio) if name != baseline else "",
            fmt(mean_fat, 1)])
    lines = ["## Generated scenes", "",
             rb.markdown_table(header, rows),
             "### Summary over the generated scenes", "",
             rb.markdown_table(
                 ["method", "scenes", "mean F1 2 cm",
                  "mean F1 − %s" % baseline, "min F1 − %s" % baseline,
                  "mean textureless comp 2 cm",
                  "textureless comp / %s" % baseline,
                  "mean fattened at edges %"], summary_rows)]
    return lines, summary


def real_section(scenes, table, baseline):
    real, names = scenes_with_results(scenes, table, "real")
    if not real:
        return [], {}
    header = ["scene", "method", "coverage %", "agreement %",
              "agreement − %s" % baseline, "fused points",
              "fused points / %s" % baseline, "kernel s", "peak GPU MiB"]
    rows = []
    summary = {name: {"min_delta_agreement": None, "min_points_ratio": None}
               for name in names}
    for scene, name, m, base in results(real, table, names, baseline):
        delta = difference(m, base, "agreement")
        ratio = (m["fused_points"] / base["fused_points"]) if (
            m.get("fused_points") is not None and
            base.get("fused_points")) else None
        entry = summary[name]
        for key, value in (("min_delta_agreement", delta),
                           ("min_points_ratio", ratio)):
            if value is not None and (entry[key] is None or
                                      value < entry[key]):
                entry[key] = value
        rows.append([scene, name, fmt(m["coverage"]), fmt(m["agreement"]),
                     fmt(delta) if name != baseline else "",
                     rb.format_count(m["fused_points"]),
                     fmt(ratio) if name != baseline else "",
                     fmt(m["kernel_seconds"], 1),
                     fmt(m["peak_gpu_mib"], 0)])
    return ["## Real scenes (no ground truth)", "",
            rb.markdown_table(header, rows)], summary


def gpu_of(scenes, output):
    for scene in scenes:
        report = load_results(output, scene)
        if report and report.get("gpu"):
            return report["gpu"]
    return None


def suite_report(scenes, output, baseline, lookup=None, scene_dirs=None):
    table = collect(scenes, output, lookup, scene_dirs)
    gen_lines, gen_summary = generated_section(scenes, table, baseline)
    real_lines, real_summary = real_section(scenes, table, baseline)
    missing = [s.name for s in scenes if s.name not in table]
    lines = ["# Suite: %d scenes" % len(scenes), "",
             "- GPU: %s" % (gpu_of(scenes, output) or "n/a"),
             "- baseline: %s" % baseline]
    if missing:
        lines.append("- no results yet: %s" % ", ".join(missing))
    if lookup is not None:
        lines += lookup.notes()
    lines.append("")
    lines += gen_lines + real_lines
    return "\n".join(lines) + "\n", {
        "table": table, "generated_summary": gen_summary,
        "real_summary": real_summary, "missing": missing}


def parse_args(argv):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("--suite", required=True,
                        help="suite file, or a name in benchmark/suites/")
    parser.add_argument("--output", required=True, type=Path)
    parser.add_argument("--method", action="append", default=[],
                        help="as run_benchmark.py (repeatable)")
    parser.add_argument("--preset", action="append", default=[],
                        help="as run_benchmark.py (repeatable)")
    parser.add_argument("--only", default="",
                        help="comma-separated scene names to run")
    parser.add_argument("--baseline", default="stock",
                        help="method the differences are taken against")
    parser.add_argument("--data_root", type=Path, default=Path.cwd(),
                        help="where real scenes' relative paths start")
    parser.add_argument("--max_image_size", type=int, default=None,
                        help="for the real scenes only")
    parser.add_argument("--colmap", type=Path,
                        default=rb.REPO_ROOT / "build" / "bin" / "colmap")
    parser.add_argument("--evaluate", type=Path,
                        default=rb.REPO_ROOT / "build" / "bin" / "dvp_evaluate")
    parser.add_argument("--make_scene", type=Path,
                        default=rb.REPO_ROOT / "build" / "bin" / "dvp_make_scene")
    parser.add_argument("--gen_flags", type=shlex.split, default=[],
                        help="dvp_make_scene flags appended to every "
                        "generated scene's, e.g. '--width 256 --height 160' "
                        "for a suite the CPU backend runs in minutes")
    parser.add_argument("--baselines", default=str(stock_baselines.BASELINE_ROOT),
                        help="recorded stock results shown where stock has "
                        "none of its own ('' for none)")
    parser.add_argument("--gpu_index", type=int, default=-1)
    parser.add_argument("--num_preview_views", type=int, default=2)
    parser.add_argument("--jobs", type=int, default=1,
                        help="scenes run at once (kernel times and GPU "
                        "peaks are then shared and not comparable)")
    parser.add_argument("--report_only", action="store_true",
                        help="only rebuild the table from finished results")
    parser.add_argument("--dry_run", action="store_true")
    args = parser.parse_args(argv)
    args.output = args.output.resolve()
    args.data_root = args.data_root.resolve()
    return args


def main(argv=None):
    args = parse_args(argv)
    try:
        scenes = read_suite(args.suite)
        only = [n for n in args.only.split(",") if n]
        unknown = sorted(set(only) - {s.name for s in scenes})
        if unknown:
            raise rb.BenchmarkError("--only names scenes the suite lacks: %s"
                                    % ", ".join(unknown))
    except rb.BenchmarkError as error:
        print("run_suite.py: %s" % error, file=sys.stderr)
        return 2
    status = 0
    if not args.report_only:
        args.output.mkdir(parents=True, exist_ok=True)
        todo = [s for s in scenes if not only or s.name in only]
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            codes = list(pool.map(lambda s: run_scene(s, args), todo))
        status = max([0] + [1 if code else 0 for code in codes])
    if args.dry_run:
        return status
    lookup = stock_baselines.Lookup(args.baselines, suite_name(args.suite))
    scene_dirs = {s.name: scene_path(s, args) for s in scenes}
    markdown, report = suite_report(scenes, args.output, args.baseline,
                                    lookup, scene_dirs)
    print(markdown)
    rb.write_atomically(args.output / "suite.md", markdown)
    rb.write_atomically(args.output / "suite.json",
                        json.dumps(report, indent=2) + "\n")
    return status


if __name__ == "__main__":
    sys.exit(main())
