#!/usr/bin/env bash
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
# colmap-dvp's front door: installs what is missing, builds, and runs.
#
#   ./dvp.sh demo     generate the tiny scene, run the dense pipeline on it,
#                     print the evaluation table
#   ./dvp.sh test     build and run every test (ctest)
#   ./dvp.sh build    build only
#   ./dvp.sh bundle   build the self-contained tarball for GPU nodes
#   ./dvp.sh deps     install the Debian packages only
#
# Environment: DVP_BUILD_DIR (default ./build), DVP_JOBS (default: all cores),
# DVP_CMAKE_ARGS (extra configure flags, e.g. -DDVP_CUDA_ARCHITECTURES=90).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build_dir=${DVP_BUILD_DIR:-$here/build}
jobs=${DVP_JOBS:-$(nproc)}

readonly debian_packages=(
  cmake ninja-build ccache git g++ pkg-config
  libeigen3-dev libgoogle-glog-dev libgflags-dev libceres-dev libflann-dev
  libfreeimage-dev libmetis-dev libsqlite3-dev libsuitesparse-dev libglew-dev
  libboost-program-options-dev libboost-filesystem-dev libboost-system-dev
  libboost-graph-dev libboost-test-dev libgtest-dev libgmock-dev
  pybind11-dev python3-dev python3-numpy)

log() { printf '\033[1m[dvp] %s\033[0m\n' "$*" >&2; }

install_deps() {
  local missing=()
  for pkg in "${debian_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' ||
      missing+=("$pkg")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  log "installing Debian packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { log "need root or sudo to install: ${missing[*]}"; exit 1; }
    sudo=sudo
  fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  if [ ! -x /usr/local/cuda/bin/nvcc ] && ! command -v nvcc >/dev/null; then
    log "no CUDA toolkit at /usr/local/cuda: building the CPU backend only" \
        "(install NVIDIA's CUDA Toolkit for the GPU kernels)"
  fi
}

build() {
  install_deps
  mkdir -p "$build_dir"
  if [ ! -f "$build_dir/build.ninja" ]; then
    log "configuring in $build_dir"
    # shellcheck disable=SC2086
    cmake -S "$here" -B "$build_dir" -GNinja -DCMAKE_BUILD_TYPE=Release ${DVP_CMAKE_ARGS:-}
  fi
  log "building (ninja -j$jobs)"
  cmake --build "$build_dir" -- -j"$jobs"
}

run_tests() {
  build
  log "running the tests"
  local status=0
  ctest --test-dir "$build_dir" --output-on-failure --timeout 1800 -j"$jobs" "$@" || status=$?
  # What ctest keeps in its log only: why tests (and fault catalogue cases)
  # were skipped, and the end-to-end scores.
  local last="$build_dir/Testing/Temporary/LastTest.log"
  if [ -f "$last" ]; then
    grep -h -B1 '^\[  SKIPPED \] [A-Za-z]' "$last" | grep -v -e '^--$' -e 'SKIPPED' |
      sort -u | sed 's/^/[dvp] skipped because: /' >&2 || true
    grep -h '^SKIP [a-z_0-9]*: ' "$last" | sed 's/^SKIP /[dvp] fault catalogue case skipped: /' >&2 || true
    grep -h -e '^F1 at 2 cm' -e '^textureless completeness at 2 cm' "$last" |
      sed 's/^/[dvp] tiny scene, CPU backend: /' >&2 || true
  fi
  return $status
}

case "${1:-}" in
  deps) install_deps ;;
  build) build ;;
  test) shift; run_tests "$@" ;;
  demo) shift; build; exec "$here/benchmark/demo.sh" "$build_dir" "$@" ;;
  bundle) build; cmake --build "$build_dir" --target bundle ;;
  *) sed -n '3,16p' "$0"; exit 2 ;;
esac
