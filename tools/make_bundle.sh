#!/usr/bin/env bash
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
# Makes a self-contained tarball for GPU nodes that lack development packages:
# colmap (with the dvp commands), our test and benchmark executables, every
# non-glibc shared library they load, and a launcher that sets the library path.
#
# Usage: make_bundle.sh <build_dir> [output.tar.xz]
# On the node: tar xf colmap-dvp-bundle.tar.xz; colmap-dvp/run colmap help
#              colmap-dvp/run ctest   (runs the bundled tests, GPU ones included)
set -euo pipefail
build_dir=$(cd "$1" && pwd)
out=${2:-$build_dir/colmap-dvp-bundle.tar.xz}
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
root=$stage/colmap-dvp
mkdir -p "$root/bin" "$root/libexec" "$root/lib" "$root/tests"

# Executables: colmap, the benchmark tools, and every test binary. bin/
# holds launchers of the same names, so `colmap-dvp/bin/colmap` just works.
cp "$build_dir/bin/"* "$root/libexec/"
for exe in "$root/libexec/"*; do
  cat > "$root/bin/$(basename "$exe")" <<'WRAPPER'
#!/bin/sh
here=$(dirname "$(readlink -f "$0")")/..
LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" exec "$here/libexec/$(basename "$0")" "$@"
WRAPPER
  chmod +x "$root/bin/$(basename "$exe")"
done
while IFS= read -r test_bin; do
  cp "$test_bin" "$root/tests/"
done < <(find "$build_dir" -path "$build_dir/_deps" -prune -o -type f -name '*_test' -perm -u+x -print)

# glibc and the dynamic loader must come from the node itself: bundling them
# breaks on a different kernel or distribution. The NVIDIA driver library
# (libcuda) must match the node's driver, so it stays behind too.
is_system_lib() {
  case "$(basename "$1")" in
    ld-linux*|libc.so*|libm.so*|libdl.so*|libpthread.so*|librt.so*|libresolv.so*|\
    libutil.so*|libnsl.so*|libanl.so*|libmvec.so*|libcuda.so*|libnvidia*) return 0 ;;
  esac
  return 1
}
for exe in "$root/libexec/"* "$root/tests/"*; do
  [ -f "$exe" ] || continue
  ldd "$exe" | awk '/=> \//{print $3}' | while read -r lib; do
    is_system_lib "$lib" && continue
    [ -e "$root/lib/$(basename "$lib")" ] || cp -L "$lib" "$root/lib/"
  done
done

cat > "$root/run" <<'LAUNCHER'
#!/usr/bin/env bash
# Runs a bundled program with the bundled libraries:
#   run colmap <command> ...     run <benchmark tool> ...
#   run ctest [gtest flags]      (e.g. --gtest_filter='*Cuda*')
# (bin/<tool> does the same for one tool.)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
export LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export PATH="$here/libexec:$PATH"
if [ "${1:-}" = ctest ]; then
  # Every bundled test binary; GPU tests run here when a GPU is present.
  shift
  status=0
  for t in "$here/tests/"*; do
    echo "== $(basename "$t")"
    "$t" --gtest_brief=1 "$@" || status=1
  done
  exit $status
fi
exec "$@"
LAUNCHER
chmod +x "$root/run"
src_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cp -r "$src_root/benchmark" "$root/benchmark"
find "$root/benchmark" \( -name '*.cc' -o -name '*.h' -o -name 'CMakeLists.txt' \) -delete 2>/dev/null || true
XZ_OPT=-T0 tar -C "$stage" -cJf "$out.tmp" colmap-dvp
mv "$out.tmp" "$out"
echo "bundle: $out ($(du -h "$out" | cut -f1))"
