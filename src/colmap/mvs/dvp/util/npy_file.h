// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// NumPy .npy files of float32 maps, as numpy.save writes them: the one
// writer, of the monocular depth of the benchmark's scenes and of the tests.
// The reader is the priors' (priors/mono_depth.h's ReadScalarMap), which
// also takes the other layouts tools write.
#pragma once

#include <string>

#include "colmap/mvs/dvp/util/grid.h"

namespace colmap {
namespace mvs {
namespace dvp {

// The bytes before the data of a C-order little-endian float32 array of
// shape (rows, cols): magic, version 1.0, the header's length and the
// header, padded with spaces and a newline to a multiple of 64 bytes.
std::string NpyFloat32Header(int rows, int cols);

// `map` as a (height, width) array, written atomically (WriteFileAtomically).
void WriteNpy(const std::string& path, const Grid<float>& map);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
