#!/usr/bin/env bash
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
# Runs the benchmark suite on a GPU node from the bundle and leaves compact
# results (tables, per-method result.json, a few previews) in one tarball.
#
#   benchmark/gpu_suite.sh BUNDLE.tar.xz RESULTS.tar.xz [run_suite.py flags]
#
# Environment: DVP_SUITE_WORK (default /tmp/dvp-suite) holds the unpacked
# bundle, the rendered scenes and the workspaces; DVP_SUITE_PREVIOUS, a
# tarball this script made before, is unpacked first so that --resume
# (always on in run_suite.py) skips the methods that finished then.
set -euo pipefail
bundle=$1
results=$2
shift 2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=${DVP_SUITE_WORK:-/tmp/dvp-suite}
mkdir -p "$work/out"
[ -x "$work/colmap-dvp/bin/colmap" ] || tar -C "$work" -xf "$bundle"
if [ -n "${DVP_SUITE_PREVIOUS:-}" ] && [ -f "$DVP_SUITE_PREVIOUS" ]; then
  tar -C "$work/out" -xf "$DVP_SUITE_PREVIOUS"
fi
bin=$work/colmap-dvp/bin
status=0
# DVP_SUITE_TIMEOUT (seconds, 0: none) stops the suite early enough to pack
# what finished; the next call resumes from it.
PYTHONUNBUFFERED=1 timeout "${DVP_SUITE_TIMEOUT:-0}" python3 "$here/run_suite.py" --colmap "$bin/colmap" \
  --evaluate "$bin/dvp_evaluate" --make_scene "$bin/dvp_make_scene" \
  --output "$work/out" "$@" || status=$?
# Compact: what the tables are made of, not the maps.
(cd "$work/out" && find . -maxdepth 3 \( -name result.json -o -name results.json \
   -o -name results.md -o -name 'suite.*' -o -name '*.log' -path './logs/*' \) -print0 |
   tar --null -T - -cJf "$results.tmp") && mv "$results.tmp" "$results"
exit $status
