#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""CPU speed of the DVP pipeline (issue 27): a measurement, not a test.

Renders fixed scenes with dvp_make_scene, then runs, each --repeat times on
a fresh copy of the workspace,

  colmap dvp_prior_extractor     (priors)
  colmap dvp_patch_match_stereo  (kernel, --DvpPatchMatchStereo.backend cpu)
  colmap stereo_fusion           (fusion)

and reports per step the median wall seconds (with the range), CPU seconds,
peak RSS (each process's own, from wait4), and for the kernel pixel
iterations per second: reference pixels times iterations over every pass
of the schedule (--DvpPatchMatchStereo.list_passes 1), over its wall time.
With --evaluate it scores the last run's geometric cloud (F1 at 2 cm); with
--openmvs it times OpenMVS's DensifyPointCloud on the same workspace
(/work/shared/peers/openmvs/run_openmvs.sh) and the kernel/OpenMVS ratio,
and with both it scores each OpenMVS run's cloud too, so that the time
ratio and the two F1s come from the same run.

    benchmark/cpu_speed.py --output /tmp/cpu_speed --repeat 3 --evaluate --openmvs

Scenes: room18 (18 views of 320x214, the furnished room: the issue's
office-like room) and small11 (the suite's 768x480, 8 views, seed 11).
Writes OUTPUT/cpu_speed.json and prints a markdown table. Standard library
only. Timings on a shared machine are noisy: compare medians of runs made
back to back, and say what else ran.
"""

import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run_benchmark as rb  # noqa: E402

REPO_ROOT = Path(__file__).resolve().parent.parent

SCENES = {
    "room18": ["--preset", "medium", "--width", "320", "--height", "214",
               "--num_views", "18", "--seed", "0"],
    "small11": ["--preset", "small", "--seed", "11"],
}

STEPS = ("priors", "kernel", "fusion")


def run_measured(command, log_path, env=None):
    """Runs a command; returns (returncode, wall s, cpu s, peak RSS MB)."""
    with open(log_path, "w") as log:
        log.write(" ".join(str(c) for c in command) + "\n")
        log.flush()
        start = time.monotonic()
        process = subprocess.Popen([str(c) for c in command], stdout=log,
                                   stderr=subprocess.STDOUT, env=env)
        # wait4 gives this child's own rusage (getrusage(RUSAGE_CHILDREN)
        # would give the largest RSS of every child so far).
        _, status, usage = os.wait4(process.pid, 0)
        wall = time.monotonic() - start
        process.returncode = os.waitstatus_to_exitcode(status)
    return (process.returncode, wall, usage.ru_utime + usage.ru_stime,
            usage.ru_maxrss / 1024.0)


def render_scene(make_scene, name, scenes_dir):
    scene = scenes_dir / name
    if (scene / "gt" / "scene.json").is_file():
        return scene
    if scene.exists():
        shutil.rmtree(scene)
    scenes_dir.mkdir(parents=True, exist_ok=True)
    command = [make_scene] + SCENES[name] + ["--output_path", scene]
    print("rendering %s: %s" % (name, " ".join(map(str, command))), flush=True)
    subprocess.run([str(c) for c in command], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return scene


def step_commands(colmap, workspace, threads, kernel_flags):
    base = ["--workspace_path", workspace]
    kernel = [colmap, "dvp_patch_match_stereo"] + base + [
        "--workspace_format", "COLMAP",
        "--DvpPatchMatchStereo.backend", "cpu",
        "--DvpPatchMatchStereo.num_threads", str(threads)] + kernel_flags
    return {
        "priors": [colmap, "dvp_prior_extractor"] + base + [
            "--DvpPriors.num_threads", str(threads)],
        "kernel": kernel,
        "fusion": [colmap, "stereo_fusion"] + base + [
            "--workspace_format", "COLMAP", "--input_type", "geometric",
            "--output_path", workspace / "fused.ply",
            "--StereoFusion.num_threads", str(threads)],
    }


def image_size(scene):
    width, height = json.loads(
        (scene / "gt" / "scene.json").read_text())["image_size"]
    return int(width), int(height)


def pixel_iterations(colmap, workspace, scene, kernel_flags, log_path):
    """Reference pixels x iterations over the kernel's whole schedule."""
    command = [colmap, "dvp_patch_match_stereo", "--workspace_path",
               workspace, "--workspace_format", "COLMAP",
               "--DvpPatchMatchStereo.backend", "cpu",
               "--DvpPatchMatchStereo.list_passes", "1"] + kernel_flags
    output = subprocess.run([str(c) for c in command], capture_output=True,
                            text=True)
    log_path.write_text(output.stdout + output.stderr)
    scales = [(int(m.group(1)), int(m.group(2))) for m in re.finditer(
        r"pass \d+ scale (\d+)/(\d+)", output.stdout + output.stderr)]
    iterations = 3
    for i, flag in enumerate(kernel_flags[:-1]):
        if flag == "--DvpPatchMatchStereo.num_iterations":
            iterations = int(kernel_flags[i + 1])
    # patch-match.cfg: a reference's name, then its sources, line by line.
    lines = (workspace / "stereo" / "patch-match.cfg").read_text().splitlines()
    num_images = len([line for line in lines[0::2] if line.strip()])
    width, height = image_size(scene)
    total = 0
    for scale, num_scales in scales:
        # Scale s of n (from 1) halves the image n - s times (image_pyramid.cc).
        w, h = width, height
        for _ in range(num_scales - scale):
            w, h = max(1, w // 2), max(1, h // 2)
        total += w * h * iterations * num_images
    return total, len(scales), num_images


def run_openmvs(script, workspace, output, colmap, threads):
    env = dict(os.environ, COLMAP=str(colmap), THREADS=str(threads))
    code, wall, _, rss = run_measured(["bash", script, workspace, output],
                                      output.parent / (output.name + ".log"),
                                      env=env)
    timing_path = output / "openmvs_timing.json"
    if code != 0 or not timing_path.is_file():
        return {"status": "failed (%d)" % code, "wall": wall}
    timing = json.loads(timing_path.read_text())
    return {"status": "ok", "wall": wall, "timing": timing, "peak_rss_mb": rss}


def evaluate(evaluator, scene, workspace, log_path, cloud=None):
    """F1 at 2 cm (percent) of the workspace's fused geometric cloud, or of
    `cloud` (another program's, scored against the same scene), or None.
    Only the cloud's F1 is read: the report's depth-map metrics are always
    the workspace's maps."""
    report = (cloud.parent if cloud else workspace) / "evaluation.json"
    command = [evaluator, "--scene_path", scene, "--workspace_path",
               workspace, "--input_type", "geometric", "--output_json", report]
    if cloud:
        command += ["--fused_path", cloud]
    code, _, _, _ = run_measured(command, log_path)
    if code != 0 or not report.is_file():
        return None
    cloud = json.loads(report.read_text()).get("cloud") or {}
    for tolerance, f1 in zip(cloud.get("tolerances", []), cloud.get("f1", [])):
        if abs(tolerance - 0.02) < 1e-9:
            return f1
    return None


def summary(values):
    return {"median": statistics.median(values), "min": min(values),
            "max": max(values), "runs": values}


def markdown(results):
    rows = ["| scene | step | wall s, median (min-max) | CPU s | peak RSS MB "
            "| pixel iterations / s |",
            "|---|---|---|---|---|---|"]
    for name, scene in results["scenes"].items():
        for step, s in scene["steps"].items():
            rate = ""
            if step == "kernel" and scene.get("pixel_iterations"):
                rate = "%.3g" % (scene["pixel_iterations"] / s["wall"]["median"])
            rows.append("| %s | %s | %.1f (%.1f-%.1f) | %.1f | %s | %s |" % (
                name, step, s["wall"]["median"], s["wall"]["min"],
                s["wall"]["max"], s["cpu"]["median"],
                "%.0f" % s["peak_rss_mb"] if s.get("peak_rss_mb") else "",
                rate))
        if scene.get("f1_2cm") is not None:
            rows.append("| %s | F1 at 2 cm (last run) | %.2f | | | |" % (
                name, scene["f1_2cm"]))
        openmvs = scene.get("openmvs")
        if openmvs and openmvs.get("densify_wall"):
            rows.append("| %s | OpenMVS DensifyPointCloud | %s | | %s | |" % (
                name, "%.1f (%.1f-%.1f)" % (
                    openmvs["densify_wall"]["median"],
                    openmvs["densify_wall"]["min"],
                    openmvs["densify_wall"]["max"]),
                "%.0f" % openmvs["peak_rss_mb"] if openmvs.get(
                    "peak_rss_mb") else ""))
            rows.append("| %s | kernel / OpenMVS densify | %.2f | | | |" % (
                name, scene["steps"]["kernel"]["wall"]["median"] /
                openmvs["densify_wall"]["median"]))
        if openmvs and openmvs.get("f1_2cm"):
            f1 = openmvs["f1_2cm"]
            rows.append("| %s | OpenMVS F1 at 2 cm, median (min-max) | %.2f "
                        "(%.2f-%.2f) | | | |" % (name, f1["median"], f1["min"],
                                                 f1["max"]))
    return "\n".join(rows)


def densify_seconds(openmvs_result):
    timing = openmvs_result.get("timing") or {}
    return timing.get("densify_s")


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--output", type=Path, required=True)
    parser.add_argument("--build", type=Path, default=REPO_ROOT / "build")
    parser.add_argument("--scene", action="append", choices=sorted(SCENES),
                        help="scene to run (repeatable; default: all)")
    parser.add_argument("--scenes_dir", type=Path,
                        help="where the scenes are rendered once "
                        "(default OUTPUT/scenes; share it between builds)")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--steps", default=",".join(STEPS),
                        help="comma-separated subset of %s" % ",".join(STEPS))
    parser.add_argument("--kernel_flag", action="append", default=[],
                        help="extra dvp_patch_match_stereo argument "
                        "(repeatable, e.g. --kernel_flag=--DvpPatchMatch"
                        "Stereo.num_iterations --kernel_flag=2)")
    parser.add_argument("--evaluate", action="store_true",
                        help="score the last run with dvp_evaluate")
    parser.add_argument("--openmvs", action="store_true",
                        help="time OpenMVS DensifyPointCloud as well")
    parser.add_argument("--openmvs_script", type=Path, default=Path(
        "/work/shared/peers/openmvs/run_openmvs.sh"))
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    colmap = args.build / "bin" / "colmap"
    steps = [s for s in args.steps.split(",") if s]
    results = {"commit": subprocess.run(
        ["git", "-C", str(REPO_ROOT), "rev-parse", "HEAD"],
        capture_output=True, text=True).stdout.strip(),
        "threads": args.threads, "nproc": os.cpu_count(),
        "load_average_start": os.getloadavg(), "scenes": {}}
    for name in args.scene or sorted(SCENES):
        scene = render_scene(args.build / "bin" / "dvp_make_scene", name,
                             args.scenes_dir or args.output / "scenes")
        runs = {step: [] for step in steps}
        record = {"steps": {}}
        for repeat in range(args.repeat):
            workspace = args.output / "runs" / name / "ws"
            logs = args.output / "runs" / name / ("logs%d" % repeat)
            logs.mkdir(parents=True, exist_ok=True)
            rb.prepare_workspace(scene, workspace)
            commands = step_commands(colmap, workspace, args.threads,
                                     args.kernel_flag)
            if repeat == 0 and "kernel" in steps:
                (record["pixel_iterations"], record["num_passes"],
                 record["num_images"]) = pixel_iterations(
                     colmap, workspace, scene, args.kernel_flag,
                     logs / "list_passes.log")
            for step in steps:
                code, wall, cpu, rss = run_measured(commands[step],
                                                    logs / (step + ".log"))
                if code != 0:
                    sys.exit("%s %s exited with %d; see %s" % (
                        name, step, code, logs / (step + ".log")))
                runs[step].append((wall, cpu, rss))
                print("%s run %d %s: %.1f s wall, %.1f s CPU, %.0f MB" % (
                    name, repeat, step, wall, cpu, rss), flush=True)
        for step in steps:
            record["steps"][step] = {
                "wall": summary([r[0] for r in runs[step]]),
                "cpu": summary([r[1] for r in runs[step]]),
                "peak_rss_mb": max(r[2] for r in runs[step])}
        totals = [sum(runs[step][i][j] for step in steps)
                  for j in range(2) for i in range(args.repeat)]
        record["steps"]["total"] = {
            "wall": summary(totals[:args.repeat]),
            "cpu": summary(totals[args.repeat:]),
            "peak_rss_mb": max(record["steps"][s]["peak_rss_mb"]
                               for s in steps)}
        if args.evaluate and "fusion" in steps:
            record["f1_2cm"] = evaluate(args.build / "bin" / "dvp_evaluate",
                                        scene, workspace,
                                        args.output / "runs" / name /
                                        "evaluate.log")
        if args.openmvs:
            walls, f1s, last = [], [], None
            for repeat in range(args.repeat):
                run_dir = args.output / "runs" / name / ("openmvs%d" % repeat)
                last = run_openmvs(args.openmvs_script, workspace, run_dir,
                                   colmap, args.threads)
                seconds = densify_seconds(last)
                if seconds is not None:
                    walls.append(seconds)
                # OpenMVS is not deterministic: every run's cloud is scored.
                f1 = None
                if args.evaluate and last["status"] == "ok":
                    f1 = evaluate(args.build / "bin" / "dvp_evaluate", scene,
                                  workspace, run_dir.parent /
                                  ("openmvs%d_evaluate.log" % repeat),
                                  cloud=run_dir / "openmvs.ply")
                if f1 is not None:
                    f1s.append(f1)
                print("%s OpenMVS run %d: %s s, F1 %s" % (name, repeat,
                                                          seconds, f1),
                      flush=True)
            timing = last.get("timing") or {}
            record["openmvs"] = {"status": last["status"], "timing": timing,
                                 "peak_rss_mb": timing.get(
                                     "densify_peak_rss_mb")}
            if walls:
                record["openmvs"]["densify_wall"] = summary(walls)
            if f1s:
                record["openmvs"]["f1_2cm"] = summary(f1s)
        results["scenes"][name] = record
    results["load_average_end"] = os.getloadavg()
    (args.output / "cpu_speed.json").write_text(
        json.dumps(results, indent=1, default=str) + "\n")
    print(markdown(results))


if __name__ == "__main__":
    main()
