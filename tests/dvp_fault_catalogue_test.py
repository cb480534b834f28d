#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""The fault catalogue of issue #17 (reliability), end to end on the built
`colmap` binary: a 64x48 scene of four views from dvp_make_scene, the CPU
backend, one iteration per pass.

Every case breaks one thing (a full disk, a read-only folder, a truncated or
inconsistent input, a bad option, a kill, a second process) and asserts
  * the exit code,
  * that the output names the file or option (and what is wrong),
  * that no temporary, partial or corrupt output is left (assert_clean),
and, where the fault is recoverable, that the maps then equal those of an
uninterrupted run byte for byte. A case that cannot run here (no tmpfs
mount, no unprivileged user) prints `SKIP <case>: <reason>`.

Usage: dvp_fault_catalogue_test.py <build_dir> <work_dir> [case regex]
(with a regex, only the cases whose names it matches run, e.g. 'negated|sigterm').
"""
import fcntl
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

BUILD = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("build")
WORK = Path(sys.argv[2]) if len(sys.argv) > 2 else Path("/tmp/dvp_fault_catalogue")
ONLY = re.compile(sys.argv[3]) if len(sys.argv) > 3 else None
SOURCE = Path(__file__).resolve().parent.parent
COLMAP = BUILD / "bin" / "colmap"
W, H = 64, 48
VIEWS = [f"view_{i:03d}.png" for i in range(4)]
PM = ["--DvpPatchMatchStereo.backend", "cpu", "--DvpPatchMatchStereo.num_iterations", "1"]
FULL = "the disk may be full"

results = {"passed": [], "failed": [], "skipped": []}


# --- running -----------------------------------------------------------------

def run(args, limit_bytes=None, user=None, timeout=300):
    """Runs colmap with args; returns (rc, combined output)."""
    def preexec():
        if limit_bytes is not None:
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # write(2) fails with EFBIG instead
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    cmd = [str(COLMAP)] + [str(a) for a in args]
    if user is not None:
        cmd = ["setpriv", f"--reuid={user}", f"--regid={user}", "--clear-groups"] + cmd
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       preexec_fn=preexec, timeout=timeout)
    return p.returncode, p.stdout


def pm(ws, *extra, **kw):
    return run(["dvp_patch_match_stereo", "--workspace_path", ws] + PM + list(extra), **kw)


def ex(ws, *extra, **kw):
    return run(["dvp_prior_extractor", "--workspace_path", ws] + list(extra), **kw)


# --- checking ----------------------------------------------------------------

class CaseFailure(Exception):
    pass


class Skip(Exception):
    pass


def expect(cond, what, output=""):
    if not cond:
        tail = "\n".join(output.splitlines()[-15:])
        raise CaseFailure(what + ("\n--- output tail ---\n" + tail if output else ""))


def expect_rc(rc, ok, output):
    expect((rc == 0) == ok, f"exit code {rc}, expected {'0' if ok else 'non-zero'}", output)


def expect_names(output, *needles):
    for needle in needles:
        expect(needle in output, f"the output does not name {needle!r}", output)


def mat_shape(path):
    """(W, H, D) of a COLMAP Mat file, or a CaseFailure if it is not one."""
    data = path.read_bytes()
    m = re.match(rb"(\d+)&(\d+)&(\d+)&", data)
    expect(m is not None, f"{path} has no Mat header")
    w, h, d = (int(g) for g in m.groups())
    expect(len(data) - m.end() == 4 * w * h * d, f"{path} is truncated or padded")
    return w, h, d


def assert_clean(ws):
    """No temporaries; every map, prior and pass state complete and intact."""
    for p in ws.rglob("*"):
        expect(not p.name.endswith(".tmp"), f"temporary left behind: {p}")
    stereo = ws / "stereo"
    for kind, depth in (("depth_maps", 1), ("normal_maps", 3)):
        other = "normal_maps" if kind == "depth_maps" else "depth_maps"
        for p in (stereo / kind).glob("*.bin") if (stereo / kind).is_dir() else []:
            expect(mat_shape(p) == (W, H, depth), f"{p} is not {W}x{H}x{depth}")
            expect((stereo / other / p.name).is_file(), f"{p} has no partner in {other}")
    priors = stereo / "dvp_priors"
    for view in VIEWS:
        files = [priors / f"{view}.{s}" for s in ("labels.bin", "depth.bin", "edges.png")]
        present = [f.is_file() for f in files]
        expect(all(present) or not any(present), f"partial prior of {view}")
        if all(present):
            expect(mat_shape(files[0]) == (W, H, 1) and mat_shape(files[1]) == (W, H, 1),
                   f"prior maps of {view} are not {W}x{H}")
            expect(files[2].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", f"{files[2]} is no PNG")
    for p in (stereo / "dvp_resume").glob("*.bin") if (stereo / "dvp_resume").is_dir() else []:
        expect(mat_shape(p)[2] == 4, f"{p} is no pass state")


def maps(ws):
    out = {}
    for kind in ("depth_maps", "normal_maps"):
        for p in sorted((ws / "stereo" / kind).glob("*.bin")):
            out[f"{kind}/{p.name}"] = p.read_bytes()
    return out


def expect_reference_maps(ws, reference, output=""):
    got = maps(ws)
    same = sum(1 for k, v in reference.items() if got.get(k) == v)
    expect(same == len(reference) and len(got) == len(reference),
           f"{same} of {len(reference)} maps equal the uninterrupted run's", output)
    return same


# --- the workspaces ----------------------------------------------------------

def fresh(name, src="base"):
    ws = WORK / "cases" / name
    shutil.rmtree(ws, ignore_errors=True)
    shutil.copytree(WORK / src, ws, symlinks=True)
    return ws


def to_text_model(ws):
    sparse = ws / "sparse"
    rc, out = run(["model_converter", "--input_path", sparse, "--output_path", sparse,
                   "--output_type", "TXT"])
    expect(rc == 0, "model_converter failed", out)
    for name in ("cameras.bin", "images.bin", "points3D.bin"):
        (sparse / name).unlink()


def write_gray_png(path, w, h):
    """An 8-bit grayscale PNG of w x h, without any image library."""
    import struct
    import zlib
    raw = b"".join(b"\x00" + bytes((x * 4 + y) % 256 for x in range(w)) for y in range(h))
    def chunk(tag, data):
        return (struct.pack(">I", len(data)) + tag + data +
                struct.pack(">I", zlib.crc32(tag + data) & 0xffffffff))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)) +
           chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
    path.write_bytes(png)


def write_mat(path, w, h, d, value):
    import struct
    path.write_bytes(f"{w}&{h}&{d}&".encode() + struct.pack("<f", value) * (w * h * d))


def write_npy_zeros(path, w, h):
    header = "{'descr': '<f4', 'fortran_order': False, 'shape': (%d, %d), }" % (h, w)
    header += " " * (63 - len(header)) + "\n"
    path.write_bytes(b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") +
                     header.encode() + b"\x00" * (4 * w * h))


def write_npy(path, w, h, value_at):
    """A float32 .npy of shape (h, w) holding value_at(x, y)."""
    import struct
    header = "{'descr': '<f4', 'fortran_order': False, 'shape': (%d, %d), }" % (h, w)
    header += " " * (63 - len(header)) + "\n"
    data = b"".join(struct.pack("<f", value_at(x, y)) for y in range(h) for x in range(w))
    path.write_bytes(b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") +
                     header.encode() + data)


def negate_mat(path):
    """Flips the sign of every value of a COLMAP Mat file, in place."""
    import array
    data = path.read_bytes()
    m = re.match(rb"(\d+)&(\d+)&(\d+)&", data)
    values = array.array("f", data[m.end():])
    path.write_bytes(data[:m.end()] + array.array("f", (-v for v in values)).tobytes())


def tmpfs(path, size):
    """Mounts a tmpfs of `size` at path, or raises Skip with the reason."""
    path.mkdir(parents=True, exist_ok=True)
    p = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(path)],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        raise Skip(f"cannot mount a tmpfs here ({p.stdout.strip() or 'mount failed'}; "
                   "needs root or CAP_SYS_ADMIN)")


def umount(path):
    subprocess.run(["umount", str(path)], check=False)


def unprivileged_user(ws):
    """A user that permissions apply to, owning ws; or Skip."""
    if os.geteuid() != 0:
        return None  # we are unprivileged already
    if shutil.which("setpriv") is None:
        raise Skip("running as root and setpriv is missing, so permissions cannot bite")
    subprocess.run(["chown", "-R", "65534:65534", str(ws)], check=True)
    return "65534"


# --- kill and resume ---------------------------------------------------------

def kill_when(ws, extra, condition):
    """Starts dvp_patch_match_stereo, kill -9s it once condition(ws) holds,
    and returns what had been written by then."""
    p = subprocess.Popen([str(COLMAP), "dvp_patch_match_stereo", "--workspace_path", str(ws)] +
                         PM + list(extra), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    while p.poll() is None and not condition(ws):
        time.sleep(0.001)
    p.send_signal(signal.SIGKILL)
    p.wait()
    if p.returncode != -signal.SIGKILL:
        raise MissedKillPoint()
    states = sorted(x.name for x in (ws / "stereo" / "dvp_resume").glob("*.bin"))
    written = sorted(maps(ws))
    return f"{len(states)} pass states ({', '.join(states)}), {len(written)} maps"


class MissedKillPoint(Exception):
    """The run finished before the poller saw the kill point: a short pass on a
    loaded machine can come and go between two polls."""


def has(pattern):
    def holds(ws):
        try:
            return any((ws / "stereo").glob(pattern))
        except FileNotFoundError:  # the run removed dvp_resume/ mid-glob
            return False
    return holds


# --- the catalogue -----------------------------------------------------------

CASES = []


def case(fn):
    CASES.append(fn)
    return fn


# Disk full and short writes.

@case
def pm_disk_full_tmpfs():
    ws = fresh("pm_disk_full")
    target = ws / "stereo" / "depth_maps"
    shutil.rmtree(target)
    tmpfs(target, "16k")  # the first depth map fits, the second does not
    try:
        rc, out = pm(ws)
        expect_rc(rc, False, out)
        expect_names(out, str(target) + "/", FULL)
        assert_clean(ws)
    finally:
        umount(target)
    rc, out = pm(ws)  # space freed: the run resumes to the uninterrupted maps
    expect_rc(rc, True, out)
    expect_reference_maps(ws, REFERENCE, out)
    assert_clean(ws)


@case
def pm_short_write_file_size_limit():
    ws = fresh("pm_short_write")
    rc, out = pm(ws, limit_bytes=20000)  # a normal map is 37 kB
    expect_rc(rc, False, out)
    expect_names(out, "Cannot write " + str(ws / "stereo" / "normal_maps"), FULL)
    assert_clean(ws)
    rc, out = pm(ws)
    expect_rc(rc, True, out)
    expect_reference_maps(ws, REFERENCE, out)


@case
def ex_disk_full_tmpfs():
    ws = fresh("ex_disk_full", "bare")
    target = ws / "stereo" / "dvp_priors"
    tmpfs(target, "8k")  # no prior depth map (12 kB) fits
    try:
        rc, out = ex(ws)
        expect_rc(rc, False, out)
        expect_names(out, str(target) + "/", ".depth.bin", FULL)
        assert_clean(ws)
    finally:
        umount(target)


@case
def ex_short_write_file_size_limit():
    ws = fresh("ex_short_write", "bare")
    rc, out = ex(ws, limit_bytes=4000)
    expect_rc(rc, False, out)
    expect_names(out, "Cannot write " + str(ws / "stereo" / "dvp_priors"), FULL)
    assert_clean(ws)


# Read-only outputs.

@case
def pm_read_only_depth_maps():
    ws = fresh("pm_read_only")
    user = unprivileged_user(ws)
    (ws / "stereo" / "depth_maps").chmod(0o555)
    rc, out = pm(ws, user=user)
    expect_rc(rc, False, out)
    expect_names(out, str(ws / "stereo" / "depth_maps"), "Permission denied")
    expect("Is the path a directory" not in out, "the old misleading message", out)
    expect(not any((ws / "stereo" / "normal_maps").iterdir()), "orphan normal map", out)
    assert_clean(ws)


@case
def ex_read_only_priors():
    ws = fresh("ex_read_only", "bare")
    (ws / "stereo" / "dvp_priors").mkdir(parents=True, exist_ok=True)
    user = unprivileged_user(ws)
    (ws / "stereo" / "dvp_priors").chmod(0o555)
    rc, out = ex(ws, user=user)
    expect_rc(rc, False, out)
    expect_names(out, str(ws / "stereo" / "dvp_priors"), "Permission denied")
    assert_clean(ws)


# Resume validates what it skips.

def damaged_final_map(name, damage, kind="depth_maps"):
    ws = fresh(name, "done")
    path = ws / "stereo" / kind / f"{VIEWS[1]}.geometric.bin"
    damage(path)
    rc, out = pm(ws)
    expect_rc(rc, True, out)
    if path.exists() or kind == "depth_maps":
        expect_names(out, str(path))
    expect_names(out, "recomputing " + VIEWS[1])
    expect("finished 1 problems" in out, "not exactly the damaged problem was recomputed", out)
    assert_clean(ws)


@case
def pm_resume_truncated_depth_map():
    damaged_final_map("pm_truncated_depth", lambda p: p.write_bytes(p.read_bytes()[:5000]))


@case
def pm_resume_empty_depth_map():
    damaged_final_map("pm_empty_depth", lambda p: p.write_bytes(b""))


@case
def pm_resume_wrong_size_depth_map():
    damaged_final_map("pm_wrong_size", lambda p: write_mat(p, W // 2, H, 1, 2.0))


@case
def pm_resume_nan_depth_map():
    damaged_final_map("pm_nan_depth", lambda p: write_mat(p, W, H, 1, float("nan")))


@case
def pm_resume_negated_depth_map():
    # Finite, of the right size, and wrong: no run writes a negative depth.
    damaged_final_map("pm_negated_depth", negate_mat)


@case
def pm_resume_truncated_normal_map():
    damaged_final_map("pm_truncated_normal", lambda p: p.write_bytes(p.read_bytes()[:9000]),
                      kind="normal_maps")


@case
def pm_resume_missing_normal_map():
    damaged_final_map("pm_missing_normal", lambda p: p.unlink(), kind="normal_maps")


def damaged_prior(name, suffix, damage):
    ws = fresh(name)
    path = ws / "stereo" / "dvp_priors" / f"{VIEWS[2]}.{suffix}"
    before = path.read_bytes()
    damage(path)
    rc, out = ex(ws)
    expect_rc(rc, True, out)
    expect_names(out, str(path), "recomputing its prior", "1 written, 3 done earlier")
    expect(path.read_bytes() == before, f"{path} was not recomputed to its bytes", out)
    assert_clean(ws)


@case
def ex_resume_truncated_labels():
    damaged_prior("ex_truncated_labels", "labels.bin",
                  lambda p: p.write_bytes(p.read_bytes()[:3000]))


@case
def ex_resume_wrong_size_prior_depth():
    damaged_prior("ex_wrong_size_depth", "depth.bin", lambda p: write_mat(p, W, W, 1, 1.0))


@case
def ex_resume_corrupt_edges():
    damaged_prior("ex_corrupt_edges", "edges.png", lambda p: p.write_bytes(b"not a png"))


# Kill -9 and resume: byte for byte the uninterrupted run.

KILLS = []


KILL_ATTEMPTS = 4


def killed_in_fresh(name, *kills):
    """A fresh workspace `name` with each (extra, condition) kill applied in
    turn; starts over when a kill point is missed. Returns (ws, wheres)."""
    for attempt in range(KILL_ATTEMPTS):
        ws = fresh(name)
        try:
            return ws, [kill_when(ws, extra, condition) for extra, condition in kills]
        except MissedKillPoint:
            pass
    raise CaseFailure(f"the run finished before the kill point, {KILL_ATTEMPTS} times")


def kill_and_resume(name, condition, extra=(), reference=None):
    ws, (where,) = killed_in_fresh(name, (extra, condition))
    rc, out = pm(ws, *extra)
    expect_rc(rc, True, out)
    expect_names(out, "Resuming an interrupted run at pass")
    same = expect_reference_maps(ws, reference or REFERENCE, out)
    assert_clean(ws)
    expect(not (ws / "stereo" / "dvp_resume").exists(), "pass states left after the run")
    KILLS.append(f"{name}: killed at {where}; {same}/{same} maps identical")


@case
def pm_kill_during_photometric_pass():
    kill_and_resume("kill_photometric", has("dvp_resume/*.pass0.bin"))


@case
def pm_kill_during_first_geometric_pass():
    kill_and_resume("kill_geometric", has("dvp_resume/*.pass1.bin"))


@case
def pm_kill_after_first_geometric_maps():
    kill_and_resume("kill_geometric_final", has("depth_maps/*.geometric.bin"))


@case
def pm_kill_twice_in_geometric_passes():
    ws, (first, second) = killed_in_fresh(
        "kill_twice", ((), has("dvp_resume/*.pass1.bin")), ((), has("depth_maps/*.geometric.bin")))
    rc, out = pm(ws)
    expect_rc(rc, True, out)
    same = expect_reference_maps(ws, REFERENCE, out)
    assert_clean(ws)
    KILLS.append(f"kill_twice: killed at {first}, then at {second}; {same}/{same} identical")


TWO_SCALES = ("--DvpPatchMatchStereo.coarsest_max_size", "32")


@case
def pm_kill_in_coarse_geometric_pass_of_two_scales():
    kill_and_resume("kill_two_scales", has("dvp_resume/*.pass2.bin"), TWO_SCALES,
                    REFERENCE_TWO_SCALES)


@case
def pm_kill_in_fine_geometric_pass_of_two_scales():
    kill_and_resume("kill_two_scales_fine", has("dvp_resume/*.pass4.bin"), TWO_SCALES,
                    REFERENCE_TWO_SCALES)


# Inputs as strict as the extractor's.

@case
def pm_reference_image_smaller_than_its_camera():
    ws = fresh("pm_small_image")
    write_gray_png(ws / "images" / VIEWS[0], 32, 21)  # as 160x107 for 320x214
    rc, out = pm(ws)
    expect_rc(rc, False, out)
    expect_names(out, f"{VIEWS[0]} is 32x21 but its camera in sparse/ is {W}x{H}")
    assert_clean(ws)


@case
def pm_source_image_square_against_its_camera():
    ws = fresh("pm_square_source")
    (ws / "stereo" / "patch-match.cfg").write_text(f"{VIEWS[0]}\n{VIEWS[1]}, {VIEWS[3]}\n")
    write_gray_png(ws / "images" / VIEWS[3], H, H)  # a source only
    rc, out = pm(ws)
    expect_rc(rc, False, out)
    expect_names(out, f"{VIEWS[3]} is {H}x{H} but its camera in sparse/ is {W}x{H}")
    assert_clean(ws)


@case
def ex_image_smaller_than_its_camera():
    ws = fresh("ex_small_image", "bare")
    write_gray_png(ws / "images" / VIEWS[0], 32, 21)
    rc, out = ex(ws)
    expect_rc(rc, False, out)
    expect_names(out, f"is 32x21 but its camera in sparse/ is {W}x{H}")
    assert_clean(ws)


def run_cfg(name, cfg):
    ws = fresh(name)
    (ws / "stereo" / "patch-match.cfg").write_text(cfg)
    rc, out = pm(ws)
    expect_rc(rc, True, out)
    assert_clean(ws)
    return ws, out


@case
def pm_reference_listed_as_its_own_source():
    _, out = run_cfg("pm_self_source", f"{VIEWS[0]}\n{VIEWS[0]}, {VIEWS[1]}\n")
    expect_names(out, f"patch-match.cfg:2: {VIEWS[0]} is listed as a source of itself",
                 f"{VIEWS[0]} ({W}x{H}, 1 sources)")


@case
def pm_duplicate_reference_entries():
    _, out = run_cfg("pm_duplicate_entries",
                     f"{VIEWS[0]}\n{VIEWS[1]}\n{VIEWS[0]}\n{VIEWS[2]}\n")
    expect_names(out, f"patch-match.cfg:3: reference {VIEWS[0]} was listed at line 1")
    expect(out.count(f"photometric] {VIEWS[0]}") == 1, "computed more than once", out)


@case
def pm_duplicate_source_entries():
    _, out = run_cfg("pm_duplicate_source", f"{VIEWS[0]}\n{VIEWS[1]}, {VIEWS[1]}\n")
    expect_names(out, f"source {VIEWS[1]} is listed twice", f"{VIEWS[0]} ({W}x{H}, 1 sources)")


def bad_option(name, *args):
    ws = fresh(name)
    rc, out = pm(ws, *args)
    expect_rc(rc, False, out)
    expect_names(out, "--DvpPatchMatchStereo.gpu_index")
    expect(not maps(ws), "maps written despite the bad option", out)
    assert_clean(ws)


@case
def pm_gpu_index_not_an_integer():
    bad_option("pm_gpu_abc", "--DvpPatchMatchStereo.gpu_index", "abc")


@case
def pm_gpu_index_on_the_cpu_backend():
    bad_option("pm_gpu_5_cpu", "--DvpPatchMatchStereo.gpu_index", "5")


@case
def pm_gpu_index_that_does_not_exist_with_backend_auto():
    ws = fresh("pm_gpu_5_auto")
    rc, out = run(["dvp_patch_match_stereo", "--workspace_path", ws,
                   "--DvpPatchMatchStereo.gpu_index", "5"])
    expect_rc(rc, False, out)
    expect_names(out, "--DvpPatchMatchStereo.gpu_index 5")
    assert_clean(ws)


def broken_model(name, command, breakage, needle):
    ws = fresh(name, "bare" if command is ex else "base")
    to_text_model(ws)
    breakage(ws / "sparse")
    rc, out = command(ws)
    expect_rc(rc, False, out)
    expect_names(out, *needle(ws / "sparse"))
    expect("unordered_map::at" not in out, "the old nameless error", out)
    assert_clean(ws)


def truncate_images(sparse):
    lines = (sparse / "images.txt").read_text().splitlines(keepends=True)
    (sparse / "images.txt").write_text("".join(lines[:6]))  # the header and one image


@case
def pm_truncated_images_txt():
    broken_model("pm_truncated_images", pm, truncate_images,
                 lambda s: [f"{s / 'images.txt'} says it holds 4 images but 1 were read"])


@case
def ex_truncated_images_txt():
    broken_model("ex_truncated_images", ex, truncate_images,
                 lambda s: [f"{s / 'images.txt'} says it holds 4 images but 1 were read"])


@case
def pm_empty_points3d_txt():
    broken_model("pm_empty_points", pm, lambda s: (s / "points3D.txt").write_text(""),
                 lambda s: [f"{s / 'points3D.txt'} lacks"])


@case
def ex_empty_points3d_txt():
    broken_model("ex_empty_points", ex, lambda s: (s / "points3D.txt").write_text(""),
                 lambda s: [f"{s / 'points3D.txt'} lacks"])


@case
def ex_mono_depth_path_that_does_not_exist():
    ws = fresh("ex_mono_path", "bare")
    rc, out = ex(ws, "--DvpPriors.mono_depth_path", ws / "no_such_folder")
    expect_rc(rc, False, out)
    expect_names(out, f"--DvpPriors.mono_depth_path {ws / 'no_such_folder'} does not exist")
    expect(not (ws / "stereo" / "dvp_priors").exists() or
           not any((ws / "stereo" / "dvp_priors").iterdir()), "priors written", out)
    assert_clean(ws)


@case
def ex_all_zero_monocular_map():
    ws = fresh("ex_zero_mono", "bare")
    write_npy_zeros(ws / "mono_depth" / f"{Path(VIEWS[0]).stem}.npy", W, H)
    rc, out = ex(ws)
    expect_rc(rc, True, out)
    expect_names(out, f"Image {VIEWS[0]}: no positive scale maps its monocular map onto its")
    warning = next(line for line in out.splitlines() if f"Image {VIEWS[0]}:" in line)
    expect("need" not in warning, "the warning still contradicts itself", warning)
    assert_clean(ws)


@case
def ex_all_negative_monocular_map():
    # Depth Anything's relative inverse depth is >= 0: an all-negative map is
    # a negated one, which a positive-scale fit would turn inside out.
    ws = fresh("ex_negative_mono", "bare")
    path = ws / "mono_depth" / f"{Path(VIEWS[0]).stem}.npy"
    write_npy(path, W, H, lambda x, y: -(0.5 + 0.01 * x + 0.002 * y))
    rc, out = ex(ws)
    expect_rc(rc, False, out)
    expect_names(out, f"Depth map {path} holds no positive value ({W * H} of {W * H} pixels "
                 "negative", "it is negated", "--DvpPriors.mono_depth_type depth")
    expect(not (ws / "stereo" / "dvp_priors" / f"{VIEWS[0]}.labels.bin").exists(),
           "a prior was written from the negated map", out)
    assert_clean(ws)


@case
def pm_prior_path_that_does_not_exist():
    ws = fresh("pm_prior_path")
    missing = ws / "no_such_priors"
    rc, out = pm(ws, "--DvpPatchMatchStereo.prior_path", missing)
    expect_rc(rc, False, out)
    expect_names(out, f"--DvpPatchMatchStereo.prior_path {missing} does not exist",
                 "Fix the path, or leave it empty")
    expect(not maps(ws), "maps written without the prior that was asked for", out)
    assert_clean(ws)


def text_model_beside_binary(ws, drop_last_image):
    """Writes sparse/*.txt beside sparse/*.bin; with drop_last_image, the
    text model lacks the binary's last image (a stale or edited copy)."""
    sparse = ws / "sparse"
    rc, out = run(["model_converter", "--input_path", sparse, "--output_path", sparse,
                   "--output_type", "TXT"])
    expect(rc == 0, "model_converter failed", out)
    if drop_last_image:
        lines = (sparse / "images.txt").read_text().splitlines(keepends=True)
        header = [l for l in lines if l.startswith("#")]
        body = [l for l in lines if not l.startswith("#")]
        n = len(body) // 2
        header = [re.sub(r"# Number of images: \d+", f"# Number of images: {n - 1}", l)
                  for l in header]
        (sparse / "images.txt").write_text("".join(header + body[:2 * (n - 1)]))


def disagreeing_models(name, command):
    ws = fresh(name, "bare" if command is ex else "base")
    text_model_beside_binary(ws, drop_last_image=True)
    rc, out = command(ws)
    expect_rc(rc, False, out)
    sparse = ws / "sparse"
    expect_names(out, f"{sparse / 'images.bin'} holds {len(VIEWS)} images but "
                 f"{sparse / 'images.txt'} says {len(VIEWS) - 1}", "two models that disagree")
    assert_clean(ws)


@case
def pm_binary_and_text_models_that_disagree():
    disagreeing_models("pm_two_models", pm)


@case
def ex_binary_and_text_models_that_disagree():
    disagreeing_models("ex_two_models", ex)


@case
def pm_binary_and_text_copies_of_one_model():
    ws = fresh("pm_model_copies", "done")
    text_model_beside_binary(ws, drop_last_image=False)
    rc, out = pm(ws)
    expect_rc(rc, True, out)
    sparse = ws / "sparse"
    expect_names(out, "holds a binary and a text model",
                 f"{sparse / 'images.bin'} beside {sparse / 'images.txt'}", "reading the binary one")


# Image names that would read or write outside the workspace.

def rename_in_text_model(ws, old, new):
    to_text_model(ws)
    images = ws / "sparse" / "images.txt"
    images.write_text(images.read_text().replace(f" {old}\n", f" {new}\n"))


@case
def pm_dotdot_image_name_in_the_sparse_model():
    ws = fresh("pm_dotdot_model")
    rename_in_text_model(ws, VIEWS[1], f"../{VIEWS[1]}")
    rc, out = pm(ws)
    expect_rc(rc, False, out)
    expect_names(out, f"{ws / 'sparse' / 'images.txt'}: image name '../{VIEWS[1]}' has a '..' "
                 "component", "would write outside the workspace")
    expect(not maps(ws), "maps written", out)
    assert_clean(ws)


@case
def ex_absolute_image_name_in_the_sparse_model():
    ws = fresh("ex_absolute_model", "bare")
    absolute = str(ws / "images" / VIEWS[2])
    rename_in_text_model(ws, VIEWS[2], absolute)
    rc, out = ex(ws)
    expect_rc(rc, False, out)
    expect_names(out, f"{ws / 'sparse' / 'images.txt'}: image name '{absolute}' is absolute")
    expect(not (ws / "stereo" / "dvp_priors").exists() or
           not any((ws / "stereo" / "dvp_priors").iterdir()), "priors written", out)
    assert_clean(ws)


@case
def pm_dotdot_and_absolute_names_in_patch_match_cfg():
    for cfg, needle in ((f"../images/{VIEWS[0]}\n__auto__, 3\n",
                         f"patch-match.cfg:1: image name '../images/{VIEWS[0]}' has a '..' "
                         "component"),
                        (f"{VIEWS[0]}\n{VIEWS[1]}, /{VIEWS[2]}\n",
                         f"patch-match.cfg:2: image name '/{VIEWS[2]}' is absolute")):
        ws = fresh("pm_dotdot_cfg")
        (ws / "stereo" / "patch-match.cfg").write_text(cfg)
        rc, out = pm(ws)
        expect_rc(rc, False, out)
        expect_names(out, needle)
        expect(not maps(ws), "maps written", out)
        assert_clean(ws)


@case
def slurm_driver_refuses_dotdot_names_before_submitting():
    ws = fresh("slurm_dotdot")
    (ws / "stereo" / "patch-match.cfg").write_text(f"{VIEWS[0]}\n../{VIEWS[1]}, {VIEWS[2]}\n")
    p = subprocess.run([sys.executable, str(SOURCE / "tools" / "dvp_slurm.py"), "--workspace",
                        str(ws), "--colmap", str(COLMAP), "--dry-run", "--shards", "2",
                        "--", "--DvpPatchMatchStereo.backend", "cpu"],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=120)
    expect_rc(p.returncode, False, p.stdout)
    expect_names(p.stdout, f"dvp_slurm: {ws / 'stereo' / 'patch-match.cfg'}:2: image name "
                 f"'../{VIEWS[1]}' has a '..' component")
    expect(not (ws / "stereo" / "dvp_slurm").exists(), "the driver wrote its scripts", p.stdout)


# Interrupted by a signal: one line, the shell's status, and a rerun resumes.

def interrupt_when(command, ws, extra, condition, sig):
    """Starts command, sends sig once condition(ws) holds; (rc, output)."""
    p = subprocess.Popen([str(COLMAP), command, "--workspace_path", str(ws)] + list(extra),
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    while p.poll() is None and not condition(ws):
        time.sleep(0.001)
    p.send_signal(sig)
    out = p.communicate()[0]
    if p.returncode == 0:
        raise MissedKillPoint()
    return p.returncode, out


def expect_quiet_interruption(rc, out, command, sig):
    name = signal.Signals(sig).name
    expect(rc == 128 + sig, f"exit code {rc}, expected {128 + sig} (128 + {name})", out)
    expect_names(out, f"{command} interrupted ({name}); rerun the same command to resume.")
    for crash in ("*** ", "stack trace", "@ 0x"):
        expect(crash not in out, f"the output reads like a crash ({crash!r})", out)


def interrupted_in_fresh(name, src, command, extra, condition, sig):
    """A fresh workspace with command interrupted by sig; starts over when
    the run ends before the signal. Returns (ws, rc, output)."""
    for attempt in range(KILL_ATTEMPTS):
        ws = fresh(name, src)
        try:
            return (ws,) + interrupt_when(command, ws, extra, condition, sig)
        except MissedKillPoint:
            pass
    raise CaseFailure(f"the run finished before the signal, {KILL_ATTEMPTS} times")


def pm_interrupted(name, sig):
    ws, rc, out = interrupted_in_fresh(name, "base", "dvp_patch_match_stereo", PM,
                                       has("dvp_resume/*.pass0.bin"), sig)
    expect_quiet_interruption(rc, out, "dvp_patch_match_stereo", sig)
    rc, out = pm(ws)
    expect_rc(rc, True, out)
    expect_names(out, "Resuming an interrupted run at pass")
    expect_reference_maps(ws, REFERENCE, out)
    assert_clean(ws)


@case
def pm_sigterm_ends_quietly_and_resumes():
    pm_interrupted("pm_sigterm", signal.SIGTERM)


@case
def pm_sigint_ends_quietly_and_resumes():
    pm_interrupted("pm_sigint", signal.SIGINT)


@case
def ex_sigterm_ends_quietly_and_resumes():
    def locked(ws):
        lock = ws / "stereo" / ".dvp_prior_extractor.lock"
        return lock.exists() and lock.read_text().strip() != ""
    ws, rc, out = interrupted_in_fresh("ex_sigterm", "bare", "dvp_prior_extractor", [], locked,
                                       signal.SIGTERM)
    expect_quiet_interruption(rc, out, "dvp_prior_extractor", signal.SIGTERM)
    rc, out = ex(ws)
    expect_rc(rc, True, out)
    base = WORK / "base" / "stereo" / "dvp_priors"
    for view in VIEWS:
        for suffix in ("labels.bin", "depth.bin", "edges.png"):
            f = f"{view}.{suffix}"
            expect((ws / "stereo" / "dvp_priors" / f).read_bytes() == (base / f).read_bytes(),
                   f"{f} differs from an uninterrupted run's", out)
    assert_clean(ws)


# Concurrency: one process at a time per workspace, the others refused.

@case
def pm_two_processes_on_one_workspace():
    ws = fresh("pm_concurrent")
    # A few seconds, so that the second starts while the first runs.
    slow = ["--DvpPatchMatchStereo.backend", "cpu", "--DvpPatchMatchStereo.num_iterations", "3"]
    first = subprocess.Popen([str(COLMAP), "dvp_patch_match_stereo", "--workspace_path",
                              str(ws)] + slow, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
    lock = ws / "stereo" / ".dvp_patch_match_stereo.lock"
    while first.poll() is None and not (lock.exists() and lock.read_text().strip()):
        time.sleep(0.005)
    rc, out = run(["dvp_patch_match_stereo", "--workspace_path", ws] + slow)
    first_out = first.communicate()[0]
    expect(first.returncode == 0, "the first process failed", first_out)
    expect_rc(rc, False, out)
    expect_names(out, f"Another dvp_patch_match_stereo (pid {first.pid}) is running", str(lock))
    expect(len(maps(ws)) == 4 * len(VIEWS), "the first run's maps are incomplete", first_out)
    assert_clean(ws)


@case
def ex_three_processes_on_one_workspace():
    ws = fresh("ex_concurrent", "bare")
    procs = [subprocess.Popen([str(COLMAP), "dvp_prior_extractor", "--workspace_path", str(ws)],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
             for _ in range(3)]
    outs = [(p.communicate()[0], p.returncode) for p in procs]
    ok = [o for o, rc in outs if rc == 0]
    refused = [o for o, rc in outs if rc != 0]
    expect(ok, "no extractor succeeded", "\n".join(o for o, _ in outs))
    for out in refused:
        expect_names(out, "Another dvp_prior_extractor (pid")
    assert_clean(ws)
    expect(all((ws / "stereo" / "dvp_priors" / f"{v}.labels.bin").is_file() for v in VIEWS),
           "priors missing after a success", "\n".join(ok))


@case
def ex_refused_while_another_holds_the_lock():
    ws = fresh("ex_locked", "bare")
    lock = ws / "stereo" / ".dvp_prior_extractor.lock"
    with open(lock, "w") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        f.write(f"{os.getpid()}\n")
        f.flush()
        rc, out = ex(ws)
    expect_rc(rc, False, out)
    expect_names(out, f"Another dvp_prior_extractor (pid {os.getpid()})", str(lock))
    expect(not (ws / "stereo" / "dvp_priors").exists(), "priors written", out)


@case
def pm_stale_lock_file_and_temporaries_of_a_killed_run():
    ws = fresh("pm_stale")
    dead = subprocess.Popen(["true"])
    dead.wait()
    (ws / "stereo" / ".dvp_patch_match_stereo.lock").write_text(f"{dead.pid}\n")
    orphan = ws / "stereo" / "depth_maps" / f"{VIEWS[0]}.geometric.bin.{dead.pid}-0123abcd-0.tmp"
    orphan.write_bytes(b"half a map")
    rc, out = pm(ws)
    expect_rc(rc, True, out)
    expect_names(out, f"Removed {orphan}")
    expect_reference_maps(ws, REFERENCE, out)
    assert_clean(ws)


# --- main --------------------------------------------------------------------

def prepare():
    shutil.rmtree(WORK, ignore_errors=True)
    WORK.mkdir(parents=True)
    subprocess.run([str(BUILD / "bin" / "dvp_make_scene"), "--preset", "tiny", "--width", str(W),
                    "--height", str(H), "--num_views", str(len(VIEWS)), "--num_sources", "3",
                    "--output_path", str(WORK / "bare")], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    shutil.copytree(WORK / "bare", WORK / "base")
    rc, out = ex(WORK / "base")
    expect(rc == 0, "the extractor failed on the clean scene", out)
    shutil.copytree(WORK / "base", WORK / "done")
    rc, out = pm(WORK / "done")
    expect(rc == 0, "patch match failed on the clean scene", out)
    two = WORK / "cases" / "reference_two_scales"
    shutil.copytree(WORK / "base", two)
    rc, out = pm(two, *TWO_SCALES)
    expect(rc == 0 and "2 scale(s)" in out, "the two-scale reference run failed", out)
    return maps(WORK / "done"), maps(two)


def main():
    global REFERENCE, REFERENCE_TWO_SCALES
    start = time.time()
    REFERENCE, REFERENCE_TWO_SCALES = prepare()
    for fn in CASES:
        name = fn.__name__
        if ONLY is not None and not ONLY.search(name):
            continue
        try:
            fn()
            results["passed"].append(name)
            print(f"PASS {name}", flush=True)
        except Skip as s:
            results["skipped"].append(name)
            print(f"SKIP {name}: {s}", flush=True)
        except (CaseFailure, subprocess.SubprocessError, OSError) as e:
            results["failed"].append(name)
            print(f"FAIL {name}: {e}", flush=True)
    for line in KILLS:
        print(f"kill and resume: {line}")
    ran = sum(len(v) for v in results.values())
    print(f"fault catalogue: {ran} cases, {len(results['passed'])} passed, "
          f"{len(results['skipped'])} skipped, {len(results['failed'])} failed "
          f"in {time.time() - start:.0f} s")
    return 1 if results["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
