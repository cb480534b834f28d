#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""The summary of a gpu_call.sh work folder's results/, in markdown on stdout: the
card, the CUDA tests, each suite's table against stock, GPU memory and
kernel time against stock, the ncu summary and ACMMP's scores. It reads
only what the stages left, so it works on a call cut short.

    gpu_call_summary.py --work /tmp/dvp-gpu-call [--card C] [--commit SHA]

Standard library only.
"""

import argparse
import json
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run_benchmark as rb  # noqa: E402

SUITES = (("suite_default", "default suite, 768x480"),
          ("suite_holdout", "held-out suite, 768x480"),
          ("stock256_default", "default suite, 256x160, stock only"),
          ("stock256_holdout", "held-out suite, 256x160, stock only"))
MEMORY = (("memory768", "furnished_a", "768x480"),
          ("memory1536", "mem1536", "1536x1024"))
NCU_KEYS = re.compile(
    r"^\s*(Duration|Elapsed Cycles|SM Frequency|Memory Throughput|DRAM Throughput|"
    r"Compute \(SM\) Throughput|L1/TEX Hit Rate|L2 Hit Rate|Registers Per Thread|"
    r"Block Size|Grid Size|Threads|Waves Per SM|Theoretical Occupancy|"
    r"Achieved Occupancy|Block Limit Registers|Local Memory|Stack Size|"
    r"Executed Ipc Active|Issue Slots Busy|  [A-Za-z]+Kernel)\b")
TEST_LINE = re.compile(r"^\[\s+(PASSED|FAILED|SKIPPED)\s+\]\s+(\S+)")


def load_json(path):
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return None


def fmt(value, digits=2):
    return rb.format_value(value, digits)


def cuda_tests_section(results):
    text_path = results / "cuda_tests.txt"
    if not text_path.is_file():
        return ["## CUDA tests", "", "not run", ""]
    counts = {"PASSED": 0, "FAILED": 0, "SKIPPED": 0}
    failed = []
    for line in text_path.read_text(errors="replace").splitlines():
        match = TEST_LINE.match(line)
        # gtest's own totals ("[  PASSED  ] 3 tests.") are not test names.
        if match and not match.group(2)[0].isdigit():
            counts[match.group(1)] += 1
            if match.group(1) == "FAILED":
                failed.append(match.group(2))
    lines = ["## CUDA tests", "",
             "passed %d, failed %d, skipped %d" % (
                 counts["PASSED"], counts["FAILED"], counts["SKIPPED"])]
    if failed:
        lines.append("failed: " + ", ".join(sorted(set(failed))))
    return lines + [""]


def suite_section(results, folder, title):
    report = load_json(results / folder / "suite.json")
    if report is None:
        return []
    table = report.get("table", {})
    methods = []
    for scene_methods in table.values():
        for name in scene_methods:
            if name not in methods:
                methods.append(name)
    rows = [[scene] + [fmt(table[scene].get(m, {}).get("f1")) for m in methods]
            for scene in table]
    lines = ["## %s: F1 at 2 cm" % title, "",
             rb.markdown_table(["scene"] + methods, rows)]
    summary = report.get("generated_summary", {})
    summary_rows = [[m, str(s.get("num_scenes")), fmt(s.get("mean_f1")),
                     fmt(s.get("mean_delta_f1")), fmt(s.get("min_delta_f1")),
                     fmt(s.get("mean_textureless")),
                     fmt(s.get("textureless_ratio"))]
                    for m, s in summary.items()]
    if summary_rows:
        lines += [rb.markdown_table(
            ["method", "scenes", "mean F1", "mean − stock", "min − stock",
             "textureless comp 2 cm", "textureless / stock"], summary_rows)]
    return lines


def memory_section(results):
    rows = []
    for folder, scene, size in MEMORY:
        report = load_json(results / folder / scene / "results.json")
        if report is None:
            continue
        by_name = {m["name"]: m for m in report.get("methods", [])}
        stock, dvp = by_name.get("stock", {}), by_name.get("dvp", {})
        for name, m in (("stock", stock), ("dvp", dvp)):
            rows.append([size, name, fmt(m.get("kernel_seconds"), 1),
                         fmt(m.get("peak_gpu_mib"), 0),
                         fmt(m.get("priors_seconds"), 1),
                         fmt(rb.metric_at(m.get("evaluation"), "f1", 0.02))])

        def ratio(key):
            a, b = dvp.get(key), stock.get(key)
            return fmt(a / b) if a is not None and b else "n/a"
        rows.append([size, "dvp / stock", ratio("kernel_seconds"),
                     ratio("peak_gpu_mib"), "", ""])
    if not rows:
        return []
    return ["## Kernel time and peak GPU memory, one process at a time", "",
            rb.markdown_table(["size", "method", "kernel s", "peak GPU MiB",
                               "priors s", "F1 2 cm"], rows)]


def ncu_section(results):
    path = results / "ncu.txt"
    if not path.is_file():
        return []
    kept = [line.rstrip() for line in path.read_text(errors="replace").splitlines()
            if NCU_KEYS.match(line)]
    return ["## ncu: one launch of the update kernel", "", "```"] + (
        kept or ["(no section lines; see results/ncu.txt)"]) + ["```", ""]


def acmmp_section(results):
    folder = results / "acmmp"
    if not folder.is_dir():
        return []
    suite = (load_json(results / "suite_default" / "suite.json") or {}).get("table", {})
    rows = []
    for path in sorted(folder.glob("*.json")):
        if path.name.endswith(".timing.json"):
            continue
        scene = path.stem
        evaluation = load_json(path)
        timing = load_json(folder / (scene + ".timing.json")) or {}
        ours = suite.get(scene, {})
        rows.append([scene, fmt(rb.metric_at(evaluation, "f1", 0.02)),
                     fmt(rb.metric_at(evaluation, "textureless_completeness", 0.02)),
                     fmt(ours.get("dvp", {}).get("f1")),
                     fmt(ours.get("stock", {}).get("f1")),
                     fmt(timing.get("mvs_s"), 1)])
    return ["## ACMMP (peer, own fusion) on the default suite, 768x480", "",
            rb.markdown_table(["scene", "ACMMP F1 2 cm", "ACMMP textureless",
                               "dvp F1", "stock F1", "ACMMP mvs s"], rows)]


def summary(work, card, commit):
    results = work / "results"
    done = sorted(p.name for p in (results / "done").glob("*"))
    lines = ["# GPU call", "", "- card: %s" % card, "- commit: %s" % (commit or "?"),
             "- stages done: %s" % (", ".join(done) or "none"), ""]
    lines += cuda_tests_section(results)
    for folder, title in SUITES:
        lines += suite_section(results, folder, title)
    lines += memory_section(results)
    lines += ncu_section(results)
    lines += acmmp_section(results)
    return "\n".join(lines) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--work", required=True, type=Path)
    parser.add_argument("--card", default="?")
    parser.add_argument("--commit", default="")
    args = parser.parse_args(argv)
    sys.stdout.write(summary(args.work, args.card, args.commit))
    return 0


if __name__ == "__main__":
    sys.exit(main())
