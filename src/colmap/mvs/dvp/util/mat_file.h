// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// COLMAP's Mat<float> file format (depth, normal and label maps): the ASCII
// header `W&H&D&`, then W*H*D little-endian float32, channel-planar,
// row-major. The one strict reader and the one checked writer of it.
#pragma once

#include <string>
#include <vector>

namespace colmap {
namespace mvs {
namespace dvp {

struct FloatMat {
  int width = 0;
  int height = 0;
  int depth = 0;
  std::vector<float> data;  // data[(c * height + y) * width + x]
};

// Reads `path`. Throws std::invalid_argument naming `what` and the file
// when it is missing, unreadable, has no valid header, an implausible size,
// or fewer or more data bytes than its header says (truncated or padded).
// Values are not checked.
FloatMat ReadMatFile(const std::string& path, const std::string& what);

// The file's bytes, and the atomic, checked write of them
// (WriteFileAtomically).
std::string MatFileBytes(const FloatMat& mat);
void WriteMatFile(const std::string& path, const FloatMat& mat);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
