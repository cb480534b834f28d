// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Atomic file writing, the one helper behind every file colmap-dvp writes: a
// crash or a full disk leaves the old file or none, never half of one, and
// every step of the write is checked.
#pragma once

#include <string>

namespace colmap {
namespace mvs {
namespace dvp {

// Writes `bytes` to a temporary beside `path` (TemporaryPath), flushes it
// to the disk and renames it over `path`, creating missing parent folders.
// A failed open, a short write, a failed flush or a failed rename throws
// std::invalid_argument naming `path` and the system's reason (and that the
// disk may be full where it may be); the temporary is removed.
void WriteFileAtomically(const std::string& path, const std::string& bytes);

// `<path>.<pid>-<random>-<counter>.tmp`: unique per process and call, so
// that two processes (or threads) writing one file never share a temporary,
// and ending in .tmp, so that a crash's leftovers are recognisable.
std::string TemporaryPath(const std::string& path);

// Removes the temporaries under `dir` (recursively) whose process no longer
// runs: what a killed run left. The caller holds the lock of the folder's
// command, so no live writer of another host shares it. Returns how many.
int RemoveStaleTemporaries(const std::string& dir);

// Creates `dir` if needed and checks that files can be created in it, before
// any work is done. Throws std::invalid_argument naming the folder and the
// reason (read-only, permission denied, full).
void CheckWritableDir(const std::string& dir);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
