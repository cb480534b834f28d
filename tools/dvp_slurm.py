#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Dense reconstruction of one workspace across the nodes of a SLURM cluster.

DVP's schedule is a chain of passes with barriers between them, and the
problems of one pass are independent; so each pass becomes one job array
(task i runs `dvp_patch_match_stereo --DvpPatchMatchStereo.pass p
--DvpPatchMatchStereo.shard i/n`), each array waits for the one before with
afterok, and stock stereo_fusion waits for the last. With --priors a sharded
dvp_prior_extractor array comes first. The passes meet on the shared disk in
the states the commands keep in stereo/dvp_resume/, so the maps are those of
a single process, byte for byte.

    dvp_slurm.py --workspace W --colmap /shared/colmap-dvp/bin/colmap --shards 16 \\
        --partition gpu --gpus-per-task 1 --time 02:00:00 \\
        -- --DvpPatchMatchStereo.max_image_size 2400

prints one job id per step. The scripts, their logs and the record of the
submission are in W/stereo/dvp_slurm/. Each task that succeeds leaves a
marker there; after a failure, the same command with --resume resubmits only
the tasks without one (and the steps after them), and the commands skip what
those tasks had finished. --dry-run prints the scripts and submits nothing.
Standard library only.
"""
import argparse
import json
import shlex
import shutil
import struct
import subprocess
import sys
from pathlib import Path

# --Dvp.* (paper_configuration) goes to both DVP commands.
PREFIXES = {"--DvpPatchMatchStereo.": ("pm",), "--DvpPriors.": ("priors",),
            "--Dvp.": ("pm", "priors"), "--StereoFusion.": ("fusion",)}


def parse_args(argv):
    if "--" in argv:
        cut = argv.index("--")
        argv, passed = argv[:cut], argv[cut + 1:]
    else:
        passed = []
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog="Options after -- go to the commands by their section "
                                       "(--DvpPatchMatchStereo.*, --DvpPriors.*, "
                                       "--StereoFusion.*; --Dvp.* to both DVP commands).")
    p.add_argument("--workspace", required=True, type=Path,
                   help="the dense workspace, on a filesystem every node sees")
    p.add_argument("--colmap", default=shutil.which("colmap") or "colmap",
                   help="the colmap binary with the DVP commands, as the nodes see it")
    p.add_argument("--shards", type=int, default=4, help="tasks per pass (default 4)")
    p.add_argument("--array-width", type=int, default=0,
                   help="most tasks of one array running at once (0: no limit)")
    p.add_argument("--partition", help="SLURM partition")
    p.add_argument("--gpus-per-task", type=int, default=0,
                   help="GPUs per task (0: none, for --DvpPatchMatchStereo.backend cpu)")
    p.add_argument("--cpus-per-task", type=int, default=1)
    p.add_argument("--mem", help="memory per task, as sbatch --mem takes it")
    p.add_argument("--time", help="time limit per task, as sbatch --time takes it")
    p.add_argument("--sbatch-arg", action="append", default=[],
                   help="one more #SBATCH line for every script (repeatable), e.g. --account=x")
    p.add_argument("--priors", action="store_true", help="run dvp_prior_extractor first")
    p.add_argument("--fusion-output", type=Path,
                   help="the fused point cloud (default <workspace>/fused.ply)")
    p.add_argument("--no-fusion", action="store_true", help="stop after the last pass")
    p.add_argument("--resume", action="store_true",
                   help="resubmit only the tasks of the last submission that did not succeed")
    p.add_argument("--dry-run", action="store_true", help="print the scripts, submit nothing")
    p.add_argument("--sbatch", default="sbatch", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.shards < 1:
        p.error("--shards must be at least 1")
    args.workspace = args.workspace.resolve()
    args.options = split_options(passed, p)
    if any(o.startswith("--DvpPatchMatchStereo." + k) for o in args.options["pm"]
           for k in ("pass", "shard", "image_names", "overwrite", "list_passes")):
        p.error("pass, shard, image_names, overwrite and list_passes are the driver's to set")
    return args


def split_options(passed, parser):
    options = {"pm": [], "priors": [], "fusion": []}
    i = 0
    while i < len(passed):
        name = passed[i].split("=", 1)[0]
        sections = next((s for prefix, s in PREFIXES.items() if name.startswith(prefix)), None)
        if sections is None:
            parser.error(f"{passed[i]}: options after -- must be --DvpPatchMatchStereo.*, "
                         "--DvpPriors.*, --Dvp.* or --StereoFusion.*")
        take = 1 if "=" in passed[i] or i + 1 >= len(passed) else 2
        for section in sections:
            options[section] += passed[i:i + take]
        i += take
    return options


# --- image names -------------------------------------------------------------
# The commands write <workspace>/stereo/<folder>/<image name>.<suffix>, so they
# refuse an absolute name or one with a '..' component
# (src/colmap/mvs/dvp/util/image_name.h); the driver refuses them too, before
# it submits jobs that would each fail on them.

def unsafe_name_reason(name):
    if name.startswith("/"):
        return "is absolute"
    if ".." in name.split("/"):
        return "has a '..' component"
    return ""


def model_image_names(sparse):
    """(file, [names]) of the sparse model, binary when all three .bin files
    exist (as the commands read it), else text; (None, []) without one."""
    if all((sparse / f"{n}.bin").is_file() for n in ("cameras", "images", "points3D")):
        path, names = sparse / "images.bin", []
        with open(path, "rb") as f:
            (count,) = struct.unpack("<Q", f.read(8) or b"\0" * 8)
            for _ in range(count):
                f.seek(4 + 7 * 8 + 4, 1)  # image id, rotation, translation, camera id
                name = bytearray()
                while (c := f.read(1)) not in (b"\0", b""):
                    name += c
                names.append(name.decode(errors="replace"))
                (num_points,) = struct.unpack("<Q", f.read(8) or b"\0" * 8)
                f.seek(24 * num_points, 1)  # x, y, point3D id
        return path, names
    path = sparse / "images.txt"
    if not path.is_file():
        return None, []
    lines = [l for l in path.read_text(errors="replace").splitlines() if not l.startswith("#")]
    # Two lines an image: the first ends with its name (which may hold spaces).
    return path, [l.split(None, 9)[9] for l in lines[0::2] if len(l.split(None, 9)) == 10]


def config_image_names(cfg):
    """[(line number, name)] of patch-match.cfg's references and explicit sources."""
    if not cfg.is_file():
        return []
    names, reference = [], True
    for number, line in enumerate(cfg.read_text(errors="replace").splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        items = [line] if reference else [i.strip() for i in line.split(",")]
        if reference or not (items[0] in ("__all__", "__auto__")):
            names += [(number, item) for item in items if item]
        reference = not reference
    return names


def check_image_names(workspace):
    fix = (": the outputs of an image are written at <workspace>/stereo/<folder>/<image "
           "name>.<suffix>, so it would write outside the workspace. Name the image by its "
           "path relative to images/, without '..' (in the sparse model and in "
           "stereo/patch-match.cfg).")
    images, names = model_image_names(workspace / "sparse")
    for name in names:
        if unsafe_name_reason(name):
            sys.exit(f"dvp_slurm: {images}: image name '{name}' {unsafe_name_reason(name)}{fix}")
    cfg = workspace / "stereo" / "patch-match.cfg"
    for number, name in config_image_names(cfg):
        if unsafe_name_reason(name):
            sys.exit(f"dvp_slurm: {cfg}:{number}: image name '{name}' "
                     f"{unsafe_name_reason(name)}{fix}")


# --- the schedule ------------------------------------------------------------

def list_passes(args):
    """[(index, description)] and the output map type, from the command itself."""
    cmd = [args.colmap, "dvp_patch_match_stereo", "--workspace_path", str(args.workspace),
           *args.options["pm"], "--DvpPatchMatchStereo.list_passes", "1"]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        sys.exit("dvp_slurm: cannot read the schedule:\n" + p.stderr[-2000:])
    passes, output = [], "geometric"
    for line in p.stdout.splitlines():
        words = line.split()
        if words[:1] == ["pass"]:
            passes.append((int(words[1]), " ".join(words[2:])))
        elif words[:1] == ["output"]:
            output = words[1]
    if not passes:
        sys.exit("dvp_slurm: the command listed no passes:\n" + p.stdout)
    return passes, output


def steps_of(args, passes, output):
    """[(name, description, number of tasks, command line with $TASK)]."""
    ws, colmap = str(args.workspace), args.colmap
    n = args.shards
    shard = f"$SLURM_ARRAY_TASK_ID/{n}"
    steps = []
    if args.priors:
        steps.append(("priors", "dvp_prior_extractor", n,
                      [colmap, "dvp_prior_extractor", "--workspace_path", ws,
                       *args.options["priors"], "--DvpPriors.shard", shard]))
    for index, what in passes:
        steps.append((f"pass{index}", f"pass {index} of {len(passes)}, {what}", n,
                      [colmap, "dvp_patch_match_stereo", "--workspace_path", ws,
                       *args.options["pm"], "--DvpPatchMatchStereo.pass", str(index),
                       "--DvpPatchMatchStereo.shard", shard]))
    if not args.no_fusion:
        out = str(args.fusion_output or args.workspace / "fused.ply")
        steps.append(("fusion", f"stereo_fusion of the {output} maps", 1,
                      [colmap, "stereo_fusion", "--workspace_path", ws,
                       "--workspace_format", "COLMAP", "--input_type", output,
                       *args.options["fusion"], "--output_path", out]))
    return steps


# --- scripts -----------------------------------------------------------------

def quote(word):
    # $SLURM_ARRAY_TASK_ID must expand in the task's shell.
    if "$SLURM_ARRAY_TASK_ID" in word:
        return '"' + word.replace('"', '\\"') + '"'
    return shlex.quote(word)


def command_lines(cmd):
    """The command with one option (and its value) per line."""
    lines = [quote(cmd[0]) + " " + quote(cmd[1])]
    for word in cmd[2:]:
        if word.startswith("--"):
            lines.append(quote(word))
        else:
            lines[-1] += " " + quote(word)
    return " \\\n    ".join(lines)


def array_spec(tasks, width):
    ranges, start = [], None
    for k, t in enumerate(tasks):
        if start is None:
            start = t
        if k + 1 == len(tasks) or tasks[k + 1] != t + 1:
            ranges.append(str(start) if start == t else f"{start}-{t}")
            start = None
    return ",".join(ranges) + (f"%{width}" if width > 0 else "")


def script(args, step, tasks, home):
    name, what, num_tasks, cmd = step
    array = num_tasks > 1
    lines = ["#!/bin/bash",
             f"# dvp_slurm.py: {what}" + (f", {num_tasks} shards" if array else ""),
             f"#SBATCH --job-name=dvp-{name}",
             f"#SBATCH --output={home / 'logs' / name}_%a.log" if array
             else f"#SBATCH --output={home / 'logs' / name}.log",
             "#SBATCH --kill-on-invalid-dep=yes",
             f"#SBATCH --cpus-per-task={args.cpus_per_task}"]
    if array:
        lines.append(f"#SBATCH --array={array_spec(tasks, args.array_width)}")
    if args.partition:
        lines.append(f"#SBATCH --partition={args.partition}")
    if args.gpus_per_task > 0 and name != "fusion":
        lines.append(f"#SBATCH --gpus-per-task={args.gpus_per_task}")
    if args.mem:
        lines.append(f"#SBATCH --mem={args.mem}")
    if args.time:
        lines.append(f"#SBATCH --time={args.time}")
    lines += [f"#SBATCH {a}" for a in args.sbatch_arg]
    task = "$SLURM_ARRAY_TASK_ID" if array else "0"
    lines += ["set -euo pipefail",
              command_lines(cmd),
              f"touch {quote(str(home / 'done' / name))}.{quote(task) if array else '0'}", ""]
    return "\n".join(lines)


# --- submission --------------------------------------------------------------

def done_tasks(home, name, num_tasks):
    return {t for t in range(num_tasks) if (home / "done" / f"{name}.{t}").is_file()}


def queued_jobs(ids):
    p = subprocess.run(["squeue", "-h", "-o", "%F"], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        sys.exit("dvp_slurm: squeue failed: " + p.stderr.strip())
    return sorted(set(p.stdout.split()) & set(ids))


def plan(args, steps, home):
    """[(step, tasks to run)] from the first step with a task left."""
    record = {"shards": args.shards, "options": args.options, "priors": args.priors,
              "steps": [s[0] for s in steps]}
    settings = home / "settings.json"
    if args.resume:
        if not settings.is_file():
            sys.exit(f"dvp_slurm: --resume: {home} holds no submission.")
        if json.loads(settings.read_text()) != record:
            sys.exit("dvp_slurm: --resume: the last submission had other options or shards; "
                     "resubmit without --resume to start over.")
    # Two submissions at once would run the same shards twice.
    jobs = (home / "jobs.txt").read_text().split() if (home / "jobs.txt").is_file() else []
    if not args.dry_run and jobs and queued_jobs(jobs):
        sys.exit("dvp_slurm: jobs " + ", ".join(queued_jobs(jobs)) + " of the last "
                 "submission are still queued or running; wait for them or scancel them.")
    todo, started = [], False
    for step in steps:
        done = done_tasks(home, step[0], step[2]) if args.resume else set()
        tasks = [t for t in range(step[2]) if t not in done]
        started = started or bool(tasks)
        if started and tasks:
            todo.append((step, tasks))
    if not args.dry_run:
        if not args.resume:
            shutil.rmtree(home / "done", ignore_errors=True)
        for sub in ("done", "logs", "scripts"):
            (home / sub).mkdir(parents=True, exist_ok=True)
        settings.write_text(json.dumps(record, indent=1) + "\n")
    return todo


def submit(args, todo, home):
    previous, ids = None, []
    for step, tasks in todo:
        text = script(args, step, tasks, home)
        path = home / "scripts" / f"{step[0]}.sbatch"
        cmd = [args.sbatch, "--parsable"]
        if previous is not None:
            cmd.append(f"--dependency=afterok:{previous}")
        if args.dry_run:
            dep = " --dependency=afterok:<job of the step before>" if previous else ""
            print(f"# sbatch{dep} {path}\n{text}")
            previous = "?"
            continue
        path.write_text(text)
        p = subprocess.run(cmd + [str(path)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True)
        if p.returncode != 0:
            sys.exit(f"dvp_slurm: sbatch {path} failed: {p.stderr.strip()}")
        previous = p.stdout.strip().split(";")[0]
        ids.append(previous)
        shown = f"; tasks {array_spec(tasks, 0)}" if step[2] > 1 else ""
        print(f"{step[0]}: job {previous} ({step[1]}{shown})", flush=True)
    if not args.dry_run:
        (home / "jobs.txt").write_text("\n".join(ids) + "\n")


def main(argv):
    args = parse_args(argv)
    home = args.workspace / "stereo" / "dvp_slurm"
    check_image_names(args.workspace)
    passes, output = list_passes(args)
    steps = steps_of(args, passes, output)
    todo = plan(args, steps, home)
    if not todo:
        print("dvp_slurm: every task of the last submission succeeded; nothing to resubmit.")
        return 0
    submit(args, todo, home)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
