// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Scales of the coarse-to-fine schedule: images, intrinsics, label maps and
// the planes carried from a coarser scale to a finer one.
#pragma once

#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"

namespace colmap {
namespace mvs {
namespace dvp {

// Halves an image by 2x2 box averaging (odd last rows/columns are dropped).
HostImage Downsample2x(const HostImage& image);

// Nearest-neighbour resampling, for label maps and depth maps: averaging
// would invent labels and depths that exist nowhere.
HostImage ResampleNearest(const HostImage& image, int width, int height);

// Intrinsics for an image resized from (width, height) to (new_width,
// new_height), scaled as COLMAP scales them.
Intrinsics ScaleIntrinsics(const Intrinsics& K, int width, int height, int new_width,
                           int new_height);

// Planes of a coarser scale as initial planes of a finer one: each fine pixel
// takes the normal of the coarse pixel it falls in and the depth of that
// coarse plane along its own ray.
std::vector<Plane> UpsamplePlanes(const std::vector<Plane>& coarse, const Intrinsics& K_coarse,
                                  int coarse_width, int coarse_height, const Intrinsics& K_fine,
                                  int fine_width, int fine_height);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
