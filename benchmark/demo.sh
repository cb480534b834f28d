#!/usr/bin/env bash
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
# The demo (README command 1): renders the tiny benchmark scene, runs the
# dense pipeline on it (the DVP commands; stock patch_match_stereo beside
# them when a GPU is present) and prints the evaluation table.
#
# Usage: benchmark/demo.sh <build_dir> [--preset tiny|medium|large]
set -euo pipefail
build_dir=$(cd "$1" && pwd)
shift
preset=tiny
if [ "${1:-}" = "--preset" ]; then preset=$2; shift 2; fi
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
demo_dir=$build_dir/demo
scene=$demo_dir/scene_$preset

if [ ! -f "$scene/gt/scene.json" ]; then
  echo "[demo] rendering the $preset scene into $scene"
  rm -rf "$scene"
  "$build_dir/bin/dvp_make_scene" --preset "$preset" --output_path "$scene"
fi

methods=(--method 'dvp=dvp')
if command -v nvidia-smi >/dev/null 2>&1 && nvidia-smi -L >/dev/null 2>&1; then
  echo "[demo] GPU found: stock patch_match_stereo and dvp_patch_match_stereo on CUDA"
  methods=(--method 'stock=stock' "${methods[@]}")
else
  echo "[demo] no GPU: dvp_patch_match_stereo on its CPU backend" \
       "(stock patch_match_stereo needs CUDA, so it is left out)"
fi
exec python3 "$here/run_benchmark.py" --scene "$scene" --output "$demo_dir/results_$preset" \
  --colmap "$build_dir/bin/colmap" --evaluate "$build_dir/bin/dvp_evaluate" "${methods[@]}" "$@"
