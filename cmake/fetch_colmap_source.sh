#!/usr/bin/env bash
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
# Obtains the COLMAP 3.10 release tarball into a cache folder and prints its path.
#
# Order (the first that yields a tarball with the pinned checksum wins):
#   1. a copy already in the cache folder;
#   2. Debian's source archive through a private apt configuration
#      (deb-src for trixie, derived at run time from the machine's own
#      apt sources, so that no mirror host name lives in this repo);
#   3. nothing: the caller falls back to a git clone of tag 3.10.
#
# Usage: fetch_colmap_source.sh <cache_dir>
# Exit status 0 and the tarball path on stdout, or 1 when none was obtained.
set -u
cache_dir=$1
readonly tarball_name=colmap_3.10.orig.tar.gz
readonly want_sha256=61850f323e201ab6a1abbfb0e4a8b3ba1c4cedbf55e0a5716bdea1df8ae1813a
readonly want_size=3472972
mkdir -p "$cache_dir"

verified() {
  [ -f "$1" ] || return 1
  local size sha
  size=$(stat -c %s "$1")
  sha=$(sha256sum "$1" | cut -d' ' -f1)
  if [ "$size" != "$want_size" ] || [ "$sha" != "$want_sha256" ]; then
    echo "fetch_colmap_source: $1 has size $size and sha256 $sha;" \
         "expected $want_size and $want_sha256. Removing it." >&2
    rm -f "$1"
    return 1
  fi
  return 0
}

if verified "$cache_dir/$tarball_name"; then
  echo "$cache_dir/$tarball_name"
  exit 0
fi

# Debian's source archive through apt, without touching the system's apt state.
if command -v apt-get >/dev/null 2>&1; then
  apt_dir=$(mktemp -d "$cache_dir/apt.XXXXXX")
  trap 'rm -rf "$apt_dir"' EXIT
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/download"
  sources="$apt_dir/sources.list"
  # Take the Debian (not debian-security) archive URIs the machine already uses.
  uris=$( { cat /etc/apt/sources.list.d/*.sources 2>/dev/null |
              sed -n 's/^URIs:[[:space:]]*//p' | tr ' ' '\n';
            cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
              awk '$1=="deb"||$1=="deb-src"{for(i=2;i<=NF;i++) if ($i ~ /:\/\//) {print $i; break}}'; } |
          grep -v -- '-security' | grep -E '/debian/?$' | sort -u)
  for uri in $uris; do
    echo "deb-src $uri trixie main" >> "$sources"
  done
  if [ -s "$sources" ]; then
    apt_opts=(-o "Dir::Etc::SourceList=$sources" -o "Dir::Etc::SourceParts=/nonexistent"
              -o "Dir::State::Lists=$apt_dir/lists" -o "Debug::NoLocking=1"
              -o "APT::Sandbox::User=root")
    echo "fetch_colmap_source: trying Debian's source archive (trixie)" >&2
    if apt-get "${apt_opts[@]}" -qq update >&2; then
      # apt-get exits non-zero when the .debian.tar.xz is missing, even after
      # saving the orig tarball: judge by the tarball's checksum, not the exit code.
      (cd "$apt_dir/download" &&
       apt-get "${apt_opts[@]}" -qq source --download-only colmap=3.10-2 >&2) || true
      if [ -f "$apt_dir/download/$tarball_name" ]; then
        mv "$apt_dir/download/$tarball_name" "$cache_dir/$tarball_name.part"
        mv "$cache_dir/$tarball_name.part" "$cache_dir/$tarball_name"
        if verified "$cache_dir/$tarball_name"; then
          echo "$cache_dir/$tarball_name"
          exit 0
        fi
      fi
    fi
  fi
fi
exit 1
