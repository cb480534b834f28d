// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Erosion's pre-division of a region into two sub-regions (the paper leaves
// the method open). Both functions take the region's pixels (indices into
// the image grid) and, on success, give one class (0 or 1) per pixel,
// spatially coherent after a 5x5 majority vote; false means the region
// shows no second plane to split off.
#pragma once

#include "colmap/mvs/dvp/util/grid.h"
#include "colmap/mvs/dvp/priors/region_planes.h"

#include <cstdint>
#include <vector>

namespace colmap {
namespace mvs {
namespace dvp {

// By depth residuals: the region's RANSAC plane against a second RANSAC
// plane fit to its outliers, pixels going to the plane with the smaller
// inverse-depth residual (three rounds of refitting). Finds steps, and
// creases where the map's planes are flat.
bool ResidualPartition(const std::vector<int>& pixels,
                       const RegionPlane& plane,
                       const Grid<float>& inverse_depth,
                       const PlaneFitOptions& fit,
                       std::vector<uint8_t>* classes);

// By orientation: least-squares planes of small square blocks (about 100
// per region, 6 to 32 px wide), their 3D normals split by spherical 2-means;
// within one block of the clusters' border the residuals to the two
// clusters' planes decide pixel by pixel. A monocular map bends large planes
// by a few percent, so a single plane and its outliers may cut a wall
// anywhere; local normals still tell two walls meeting at a crease apart.
bool OrientationPartition(const std::vector<int>& pixels,
                          const Grid<float>& inverse_depth,
                          const PinholeIntrinsics& intrinsics,
                          std::vector<uint8_t>* classes);

// The majority vote both use: `classes` holds 0, 1 or 2 (unknown) per
// pixel and ends with 0 or 1 everywhere (unknowns without classified
// neighbours join class 0).
void SmoothPartition(const std::vector<int>& pixels,
                     int width,
                     std::vector<uint8_t>* classes);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
