// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The one reader of workspace images: 8-bit grayscale through COLMAP's
// Bitmap, as patch_match_stereo reads them. Callers scale the values (the
// kernel works on 0..1, the priors on 0..255).
#pragma once

#include <cstdint>
#include <string>

#include "colmap/mvs/dvp/util/grid.h"

namespace colmap {
namespace mvs {
namespace dvp {

// Reads `path` as grayscale. Throws std::invalid_argument naming the file
// when it is missing or no image; `hint` (the fix) is appended.
Grid<uint8_t> ReadGrayImage(const std::string& path,
                            const std::string& hint = "");

// The same for an image whose camera says file_width x file_height: a file
// of another size throws naming both sizes (the workspace is inconsistent;
// rescaling it would silently change its intrinsics). The image is resized
// to width x height with Bitmap::Rescale when they differ from the file's
// (max_image_size downsizes the workspace's cameras).
Grid<uint8_t> ReadGrayImage(const std::string& path, int file_width, int file_height,
                            int width, int height, const std::string& hint = "");

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
