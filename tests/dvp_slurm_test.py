#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Issue #18 end to end on a real SLURM: a one-node cluster on localhost
(tests/slurm_cluster.py; Debian's slurm-wlm and munge are installed when
missing), tools/dvp_slurm.py with 3 shards per step on a 64x48 scene of six
views, CPU backend, two scales (6 passes), priors included.

  1. The cluster's priors and maps equal a single process's byte for byte,
     and the run leaves no pass states behind.
  2. A task of pass 3 is killed (SIGKILL) after it finished one of its two
     problems; the steps after it are cancelled; `--resume` resubmits that
     task alone and the steps after it, the task skips the problem it had
     finished, and the maps are again those of the single process.

Prints the wall time of the cluster run and of the single process. Where
SLURM cannot be installed or started it prints `[  SKIPPED ] <reason>`.

Usage: dvp_slurm_test.py <build_dir> <work_dir>
"""
import filecmp
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from slurm_cluster import LocalCluster, Unavailable  # noqa: E402

BUILD = Path(sys.argv[1] if len(sys.argv) > 1 else "build").resolve()
WORK = Path(sys.argv[2] if len(sys.argv) > 2 else "/tmp/dvp_slurm_test").resolve()
COLMAP = BUILD / "bin" / "colmap"
DRIVER = Path(__file__).resolve().parent.parent / "tools" / "dvp_slurm.py"
PM = ["--DvpPatchMatchStereo.backend", "cpu", "--DvpPatchMatchStereo.num_iterations", "1",
      "--DvpPatchMatchStereo.coarsest_max_size", "32"]
SHARDS = 3
KILLED_PASS, KILLED_TASK = 3, 1  # its problems: view_001 and view_004
TIMEOUT = 300


def run(cmd, **kw):
    p = subprocess.run([str(c) for c in cmd], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, **kw)
    if p.returncode != 0:
        sys.exit(f"FAILED: {' '.join(map(str, cmd))} (rc {p.returncode})\n{p.stdout[-3000:]}")
    return p.stdout


def make_scene():
    shutil.rmtree(WORK, ignore_errors=True)
    WORK.mkdir(parents=True)
    run([BUILD / "bin" / "dvp_make_scene", "--preset", "tiny", "--width", "64", "--height", "48",
         "--num_views", "6", "--num_sources", "3", "--output_path", WORK / "bare"])


def single_process():
    ws = WORK / "single"
    shutil.copytree(WORK / "bare", ws)
    start = time.time()
    run([COLMAP, "dvp_prior_extractor", "--workspace_path", ws])
    run([COLMAP, "dvp_patch_match_stereo", "--workspace_path", ws] + PM)
    run([COLMAP, "stereo_fusion", "--workspace_path", ws, "--input_type", "geometric",
         "--output_path", ws / "fused.ply"])
    return ws, time.time() - start


def driver(cluster, ws, *extra):
    return run([sys.executable, DRIVER, "--workspace", ws, "--colmap", COLMAP, "--shards",
                SHARDS, "--priors", *extra, "--"] + PM, env=cluster.env)


def outputs(ws):
    stereo = ws / "stereo"
    return sorted(p.relative_to(stereo) for sub in ("depth_maps", "normal_maps", "dvp_priors")
                  for p in (stereo / sub).iterdir() if p.is_file())


def expect_identical(ws, reference, what):
    files = outputs(reference)
    if len(files) != 6 * 4 + 6 * 3 or outputs(ws) != files:
        sys.exit(f"FAILED: {what}: outputs differ in name from the single process's:\n"
                 f"{outputs(ws)}\nvs\n{files}")
    differ = [str(f) for f in files
              if not filecmp.cmp(ws / "stereo" / f, reference / "stereo" / f, shallow=False)]
    if differ:
        sys.exit(f"FAILED: {what}: differ from the single process's: {', '.join(differ)}")
    if (ws / "stereo" / "dvp_resume").exists():
        sys.exit(f"FAILED: {what}: stereo/dvp_resume was left behind")
    if not (ws / "fused.ply").is_file():
        sys.exit(f"FAILED: {what}: no fused.ply")
    print(f"PASS {what}: {len(files)} maps and priors equal the single process's", flush=True)


def wait(cluster, what):
    if not cluster.wait_idle(TIMEOUT):
        sys.exit(f"FAILED: {what}: jobs still queued after {TIMEOUT} s: {cluster.queue()}")


def check_cluster_run(cluster, reference):
    ws = WORK / "cluster"
    shutil.copytree(WORK / "bare", ws)
    start = time.time()
    out = driver(cluster, ws)
    wait(cluster, "the cluster run")
    seconds = time.time() - start
    steps = [line.split(":")[0] for line in out.splitlines() if ": job " in line]
    if steps != ["priors"] + [f"pass{p}" for p in range(6)] + ["fusion"]:
        sys.exit(f"FAILED: the driver submitted {steps}\n{out}")
    expect_identical(ws, reference, f"{SHARDS} shards per step")
    return seconds


def task_process(pass_index, task):
    """The pid of the colmap process of one array task, or None."""
    want = [f"--DvpPatchMatchStereo.pass", str(pass_index), "--DvpPatchMatchStereo.shard",
            f"{task}/{SHARDS}"]
    for pid in os.listdir("/proc"):
        try:
            args = Path(f"/proc/{pid}/cmdline").read_bytes().decode().split("\0")
        except (OSError, UnicodeDecodeError):
            continue
        if args and args[0] == str(COLMAP) and all(w in args for w in want):
            return int(pid)
    return None


def check_kill_and_resume(cluster, reference):
    ws = WORK / "killed"
    shutil.copytree(WORK / "bare", ws)
    driver(cluster, ws)
    # Killed after its first problem's state of the pass exists: mid-task.
    first = ws / "stereo" / "dvp_resume" / f"view_00{KILLED_TASK}.png.pass{KILLED_PASS}.bin"
    end, pid = time.time() + TIMEOUT, None
    while time.time() < end and not first.exists():
        pid = task_process(KILLED_PASS, KILLED_TASK) or pid
        time.sleep(0.005)
    pid = task_process(KILLED_PASS, KILLED_TASK) or pid
    if pid is None or not first.exists():
        sys.exit(f"FAILED: task {KILLED_TASK} of pass {KILLED_PASS} was not seen running")
    os.kill(pid, 9)
    wait(cluster, "the killed run")
    home = ws / "stereo" / "dvp_slurm" / "done"
    if (home / f"pass{KILLED_PASS}.{KILLED_TASK}").exists():
        sys.exit("FAILED: the killed task finished before the kill (the test's timing)")
    if (home / "fusion.0").exists() or (ws / "fused.ply").exists():
        sys.exit("FAILED: the steps after the killed task ran")
    out = driver(cluster, ws, "--resume")
    submitted = {line.split(":")[0]: line for line in out.splitlines() if ": job " in line}
    if list(submitted) != [f"pass{p}" for p in range(KILLED_PASS, 6)] + ["fusion"] or \
            not submitted[f"pass{KILLED_PASS}"].endswith(f"tasks {KILLED_TASK})"):
        sys.exit(f"FAILED: --resume did not resubmit the killed task alone, then the rest:\n{out}")
    wait(cluster, "the resumed run")
    log = (ws / "stereo" / "dvp_slurm" / "logs" / f"pass{KILLED_PASS}_{KILLED_TASK}.log")
    if "view_001.png: finished before the interruption" not in log.read_text():
        sys.exit(f"FAILED: the resubmitted task recomputed its finished problem:\n"
                 f"{log.read_text()[-2000:]}")
    expect_identical(ws, reference, "killed task resubmitted alone")


def main():
    make_scene()
    reference, single_seconds = single_process()
    try:
        with LocalCluster(cpus=2) as cluster:
            cluster_seconds = check_cluster_run(cluster, reference)
            check_kill_and_resume(cluster, reference)
    except Unavailable as reason:
        print(f"[  SKIPPED ] dvp_slurm: {reason}")
        return 0
    print(f"wall time, priors + 6 passes + fusion: {SHARDS} shards per step on the local "
          f"SLURM cluster (2 CPUs) {cluster_seconds:.1f} s, one process {single_seconds:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
