#!/usr/bin/env bash
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
# The GPU call: one command on a GPU node, from the bundle, that answers the
# open GPU questions most important first and leaves compact results under
# OUT, so that a call cut short still answers the first ones.
#
#   benchmark/gpu_call.sh --bundle colmap-dvp-bundle.tar.xz --out "$OUT" \
#       [--deadline_s 540] [--work /tmp/dvp-gpu-call] [--previous TAR] \
#       [--peers acmmp-apd-sm90.tar.xz] [--commit SHA] [--bin DIR] [--dry_run]
#
# Stages, in this order. Each one that finishes leaves results/done/NAME in
# the work folder, and a later call skips it: on a warm machine through the
# work folder itself, on a fresh one through --previous, the results.tar.xz
# an earlier call brought back. A stage cut short by the deadline resumes
# inside (run_suite.py reuses every method that finished).
#   cuda_tests      the bundled tests, --gtest_filter='*Cuda*:*MultiWorker*'
#   suite_default   the default suite's generated scenes at 768x480: stock,
#                   dvp, dvp_paper (presets/headline.txt), 3 scenes at a time
#   stock_cpu_size  stock alone on the default and held-out suites at the CPU
#                   suite's 256x160 (under a minute; every CPU session needs it)
#   memory          stock then dvp, one at a time, nothing else on the GPU:
#                   kernel time and peak GPU memory at 768x480 (furnished_a)
#                   and at 1536x1024 (the scale suite's mem1536)
#   ncu             Nsight Compute on one launch of DVP's update kernel
#   suite_holdout   the held-out suite at 768x480, as suite_default
#   acmmp           ACMMP (a peer, with its own fusion) on the default suite's
#                   generated scenes, scored by dvp_evaluate; with --peers only
# After the suites, stock's records go to results/baselines/ in the format
# of benchmark/baselines/ (stock_baselines.py). OUT gets summary.md (also
# printed) and results.tar.xz. Without --bundle the programs come from --bin
# (default: the local build/bin). --dry_run prints every command and runs
# none of the benchmark's.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)

bundle="" out="" previous="" peers="" commit="" dry_run=0 bin=$repo/build/bin
work=/tmp/dvp-gpu-call
deadline_s=540
while [ $# -gt 0 ]; do
  case "$1" in
    --bundle) bundle=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --deadline_s) deadline_s=$2; shift 2 ;;
    --previous) previous=$2; shift 2 ;;
    --peers) peers=$2; shift 2 ;;
    --commit) commit=$2; shift 2 ;;
    --bin) bin=$(cd "$2" && pwd); shift 2 ;;
    --dry_run) dry_run=1; shift ;;
    *) sed -n 3,33p "$0"; exit 2 ;;
  esac
done
[ -n "$out" ] || { echo "gpu_call.sh: --out is required" >&2; exit 2; }
start=$(date +%s)
# Packing and the summary take well under this.
readonly pack_margin_s=25
mkdir -p "$out" "$work/results/done"
results=$work/results
log() { printf '[gpu_call %4ds] %s\n' "$(( $(date +%s) - start ))" "$*"; }
remaining() { echo $(( deadline_s - ($(date +%s) - start) - pack_margin_s )); }

readonly suite_dirs="suite_default stock256_default stock256_holdout memory768 memory1536 suite_holdout"
if [ -n "$previous" ] && [ -f "$previous" ]; then
  # The suites' finished results go back where run_suite.py resumes from.
  tar -C "$work" -xf "$previous"
  for dir in $suite_dirs; do
    [ -d "$results/$dir" ] && mkdir -p "$work/$dir" && cp -rn "$results/$dir/." "$work/$dir/"
  done
  log "resumed from $previous: done $(ls "$results/done" | tr '\n' ' ')"
fi

# The programs: the bundle's on a GPU node, else --bin's (no bundled tests).
if [ -n "$bundle" ]; then
  [ -x "$work/colmap-dvp/bin/colmap" ] || tar -C "$work" -xf "$bundle"
  bin=$work/colmap-dvp/bin
  run_tests() { "$work/colmap-dvp/run" ctest "$@"; }
else
  run_tests() { echo "no bundle: the bundled tests ($*) are not run"; }
fi
for tool in colmap dvp_evaluate dvp_make_scene; do
  [ -x "$bin/$tool" ] || { echo "gpu_call.sh: no $bin/$tool (--bundle, or build first)" >&2; exit 2; }
done
card=$(nvidia-smi --query-gpu=name --format=csv,noheader 2>/dev/null | head -1 || true)
card=${card:-none}
log "card: $card; deadline ${deadline_s} s; work $work"
nvidia-smi -L > "$results/card.txt" 2>&1 || echo "no nvidia-smi" > "$results/card.txt"

suite() {  # suite NAME OUTPUT_DIR [run_suite.py flags]
  local name=$1 dir=$2
  shift 2
  local gen
  gen=$(python3 -c "import sys; sys.path.insert(0, '$here'); import run_suite as r; \
print(','.join(s.name for s in r.read_suite('$name') if s.kind == 'gen'))")
  local flags=(--suite "$name" --output "$dir" --colmap "$bin/colmap"
               --evaluate "$bin/dvp_evaluate" --make_scene "$bin/dvp_make_scene"
               --num_preview_views 0 --baselines "")
  case " $* " in *" --only "*) ;; *) flags+=(--only "$gen") ;; esac
  [ $dry_run = 1 ] && flags+=(--dry_run)
  PYTHONUNBUFFERED=1 python3 "$here/run_suite.py" "${flags[@]}" "$@"
}

baselines() {  # baselines SUITE OUTPUT_DIR [gen flags]
  [ $dry_run = 1 ] && return 0
  python3 "$here/stock_baselines.py" extract --suite "$1" --suite_output "$2" \
    --card "$card" --commit "$commit" --gen_flags "${3:-}" \
    --baselines "$results/baselines" || true
}

keep_suite() {  # copies a suite's tables and per-method results into results/
  local dir=$1
  [ -d "$dir" ] || return 0
  (cd "$work" && find "$(basename "$dir")" -maxdepth 3 \( -name result.json \
     -o -name results.json -o -name 'suite.md' -o -name 'suite.json' \) -print0 |
     tar --null -T - -cf - | tar -C "$results" -xf -)
}

stage_cuda_tests() {
  set -o pipefail
  run_tests --gtest_filter='*Cuda*:*MultiWorker*' 2>&1 | tee "$results/cuda_tests.txt"
}

stage_suite_default() {
  suite default "$work/suite_default" --preset headline --jobs 3
  baselines default "$work/suite_default"
}

stage_stock_cpu_size() {
  local name
  for name in default holdout; do
    suite "$name" "$work/stock256_$name" --method stock=stock --jobs 3 \
      --gen_flags "--width 256 --height 160"
    baselines "$name" "$work/stock256_$name" "--width 256 --height 160"
  done
}

stage_memory() {
  # --jobs 1 and one method at a time: nvidia-smi then sees one process.
  suite default "$work/memory768" --only furnished_a --method stock=stock \
    --method dvp=dvp --jobs 1
  suite scale "$work/memory1536" --only mem1536 --method stock=stock \
    --method dvp=dvp --jobs 1
}

find_ncu() {
  command -v ncu && return 0
  ls /usr/local/cuda/bin/ncu /opt/nvidia/nsight-compute/*/ncu 2>/dev/null | head -1
}

stage_ncu() {
  local ws=$work/memory768/furnished_a/dvp ncu
  ncu=$(find_ncu || true)
  if [ $dry_run = 0 ] && { [ -z "$ncu" ] || [ ! -d "$ws/stereo" ]; }; then
    echo "ncu stage: no ncu (${ncu:-not found}) or no DVP workspace at $ws" | tee "$results/ncu.txt"
    return 1
  fi
  local command=("${ncu:-ncu}" --clock-control none --target-processes all
    --kernel-name regex:UpdateKernel --launch-count 1
    --section SpeedOfLight --section LaunchStats --section Occupancy
    --section MemoryWorkloadAnalysis --section ComputeWorkloadAnalysis
    "$bin/colmap" dvp_patch_match_stereo --workspace_path "$ws"
    --workspace_format COLMAP --DvpPatchMatchStereo.overwrite 1)
  echo "+ ${command[*]}"
  [ $dry_run = 1 ] && return 0
  "${command[@]}" > "$results/ncu.txt" 2>&1
}

stage_suite_holdout() {
  suite holdout "$work/suite_holdout" --preset headline --jobs 3
  baselines holdout "$work/suite_holdout"
}

stage_acmmp() {
  [ -n "$peers" ] || { echo "acmmp stage: no --peers tarball"; return 0; }
  [ -d "$work/peers" ] || tar -C "$work" -xf "$peers"
  local scene name
  for scene in "$work/suite_default/scenes/"*/; do
    name=$(basename "$scene")
    [ -f "$results/acmmp/$name.json" ] && continue
    echo "+ run_acmmp.sh $scene"
    [ $dry_run = 1 ] && continue
    mkdir -p "$work/acmmp/$name" "$results/acmmp"
    "$work/peers/run_acmmp.sh" "$scene" "$work/acmmp/$name" > "$work/acmmp/$name.log" 2>&1 || continue
    "$bin/dvp_evaluate" --scene_path "$scene" --workspace_path "$work/acmmp/$name" \
      --fused_path "$work/acmmp/$name/acmmp.ply" \
      --output_json "$results/acmmp/$name.json" > "$work/acmmp/$name.eval.log" 2>&1 || true
    cp "$work/acmmp/$name/acmmp_timing.json" "$results/acmmp/$name.timing.json" 2>/dev/null || true
  done
}

pack() {
  local dir
  for dir in $suite_dirs; do
    keep_suite "$work/$dir"
  done
  python3 "$here/gpu_call_summary.py" --work "$work" --card "$card" \
    --commit "$commit" > "$out/summary.md" || true
  cat "$out/summary.md"
  (cd "$work" && tar -cJf "$out/results.tar.xz.tmp" results) &&
    mv "$out/results.tar.xz.tmp" "$out/results.tar.xz"
  log "packed $(du -h "$out/results.tar.xz" | cut -f1) into $out"
}
trap pack EXIT

status=0
for name in cuda_tests suite_default stock_cpu_size memory ncu suite_holdout acmmp; do
  if [ -f "$results/done/$name" ]; then
    log "$name: done in an earlier call"
    continue
  fi
  left=$(remaining)
  if [ "$left" -lt 30 ]; then
    log "$name: no time left (${left} s); a later call resumes here"
    status=3
    break
  fi
  log "$name: starting (${left} s left)"
  stage_start=$(date +%s)
  code=0
  # Each stage runs in its own process, so that the deadline can stop it.
  export -f "stage_$name" suite baselines find_ncu run_tests log
  export here bin work results card commit dry_run start peers
  timeout "$left" bash -c "stage_$name" > "$results/$name.log" 2>&1 || code=$?
  log "$name: exit $code after $(( $(date +%s) - stage_start )) s (log results/$name.log)"
  if [ $code -eq 124 ]; then
    status=3
    break
  fi
  [ $dry_run = 1 ] || touch "$results/done/$name"
  [ $code -eq 0 ] || status=1
done
exit $status
