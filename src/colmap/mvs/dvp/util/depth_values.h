// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// What a camera-z depth map may hold: 0 (no depth) or a positive, finite
// depth. Every writer of ours writes nothing else, so a map with a negative
// or non-finite value was damaged or written by something else (a sign
// flipped by a script), and resume must not take it as finished.
#pragma once

#include <string>
#include <vector>

namespace colmap {
namespace mvs {
namespace dvp {

// Why the first `width * height` values of `values` (row-major) are no
// depth map, naming `path` and the first offending pixel, or "" when every
// value is finite and >= 0.
std::string DescribeInvalidDepths(const std::vector<float>& values, int width,
                                  const std::string& path);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
