// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Every output goes to a unique temporary first, checked, and is renamed over
// `path` (colmap_dvp_util's WriteFileAtomically, which also creates the
// folder), so a crash or a full disk never leaves a half-written result.
#pragma once

#include <string>

namespace colmap {
class Bitmap;
namespace dvp_eval {

void WriteFileAtomically(const std::string& path, const std::string& contents);

// PNG whatever the extension of `path`.
void WritePngAtomically(const std::string& path, const Bitmap& bitmap);

}  // namespace dvp_eval
}  // namespace colmap
