// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Atomic file writing, the one helper behind every file colmap-dvp writes: a
// crash or a full disk leaves the old file or none, never half of one.
#pragma once

#include <functional>
#include <string>

namespace colmap {
namespace mvs {
namespace dvp {

// Writes via `<path>.tmp` + rename, creating missing parent folders. `write`
// receives the temporary path and returns false (or throws) on failure; then
// the temporary file is removed and std::invalid_argument names `path`.
void WriteAtomically(const std::string& path,
                     const std::function<bool(const std::string&)>& write);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
