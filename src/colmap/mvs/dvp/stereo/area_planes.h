// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The planar prior's monocular part: each homogeneous area's plane in the
// aligned monocular depth, for the kernel to try and to pull unreliable
// pixels towards (KernelParams::planar_prior_weight).
#pragma once

#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"

namespace colmap {
namespace mvs {
namespace dvp {

struct AreaPlaneOptions {
  // Areas with fewer pixels of valid depth get no plane.
  int min_pixels = 64;
  // Pixels within this relative inverse-depth residual are inliers of the
  // refit; an area whose inliers are fewer than min_inlier_ratio is no plane
  // (a curved or broken surface).
  double max_rel_residual = 0.03;
  double min_inlier_ratio = 0.6;
  int num_refits = 2;
};

// Per pixel (row-major, labels' size), the plane of its area (label >= 0)
// through the depth map, fitted as 1/z = a u + b v + c by least squares and
// refitted on its inliers; depth <= 0 where the pixel has no area or its
// area no plane. `depth` has the labels' size; K is at that size.
std::vector<Plane> AreaPriorPlanes(const HostImage& labels,
                                   const HostImage& depth,
                                   const Intrinsics& K,
                                   const AreaPlaneOptions& options);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
