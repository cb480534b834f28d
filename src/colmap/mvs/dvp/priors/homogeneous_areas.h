// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The region-level erosion-dilation strategy and the pixel-wise filtering
// that turn dispersed regions into homogeneous areas (the label map).
//
// Choices the paper leaves open, made here:
// - Regions with at most eta pixels, and edge pixels, start as boundary (-1);
//   only filtering can bring them into an area.
// - Erosion pre-divides a region into two sub-regions in two ways and keeps
//   the one that passes the paper's test (sim <= sigma and
//   (r_i + r_j) / (2 r_k) >= gamma) with the larger gain:
//   (a) by residuals: the region's RANSAC plane against a second RANSAC
//       plane fit to its outliers, pixels going to the plane with the
//       smaller inverse-depth residual (three rounds of refitting); finds
//       steps, and creases on flat maps;
//   (b) by orientation: least-squares planes of small square blocks, their
//       3D normals split by spherical 2-means, pixels near the clusters'
//       border decided by residuals; finds creases on monocular maps, whose
//       bending makes (a) cut a wall at arbitrary places.
//   Either ends with a 5x5 majority vote for spatially coherent sub-regions.
//   A kept split turns each 4-connected piece with more than eta pixels into
//   a region, eroded again; smaller pieces become boundary. Regions with
//   r_k > 1 / gamma are not tried, since no split can pass the gamma test.
// - Dilation merges adjacent regions (pixels of both within 3 px of a pixel
//   between them, or touching) when sim >= sigma and both r >= kappa, most
//   similar pairs first. The merged region's plane is refit; it merges on
//   only while its own r >= kappa.
// - Filtering grows reliable areas (r >= kappa) into boundary pixels, one
//   4-neighbour step at a time, taking a pixel when its distance to the
//   area's plane is <= delta and it is homogeneous: |grad w| / w <= epsilon
//   (central differences, per pixel). Heterogeneous pixels, on depth edges,
//   stay boundary.
#pragma once

#include "colmap/mvs/dvp/util/grid.h"
#include "colmap/mvs/dvp/priors/prior_options.h"
#include "colmap/mvs/dvp/priors/region_planes.h"

#include <cstdint>
#include <vector>

namespace colmap {
namespace mvs {
namespace dvp {

struct Region {
  bool alive = true;
  std::vector<int> pixels;  // indices into the image grid
  RegionPlane plane;
};

// Regions and the grid that names, for each pixel, its region (index into
// `regions`) or -1.
struct RegionSet {
  Grid<int32_t> labels;
  std::vector<Region> regions;
  int NumAlive() const;
};

// 1 where |grad w| / w > epsilon or w is missing (the set H), 0 else (M).
Grid<uint8_t> HeterogeneousPixels(const Grid<float>& inverse_depth,
                                  double epsilon);

PlaneFitOptions PlaneFitOptionsFrom(const DvpPriorOptions& options);

// Keeps the dispersed regions with more than eta pixels and planarizes them.
RegionSet PlanarizeRegions(const Grid<int32_t>& dispersed,
                           const Grid<float>& inverse_depth,
                           const DvpPriorOptions& options);

// Each returns how many splits, merges or pixels it made.
int ErodeRegions(const Grid<float>& inverse_depth,
                 const PinholeIntrinsics& intrinsics,
                 const DvpPriorOptions& options,
                 RegionSet* set);
int DilateRegions(const Grid<float>& inverse_depth,
                  const PinholeIntrinsics& intrinsics,
                  const DvpPriorOptions& options,
                  RegionSet* set);
int FilterPixels(const Grid<float>& inverse_depth,
                 const Grid<uint8_t>& heterogeneous,
                 const DvpPriorOptions& options,
                 RegionSet* set);

// Renumbers the alive regions 0..N-1 in raster order of first appearance.
Grid<int32_t> CompactLabels(const RegionSet& set, int* num_areas);

struct HomogeneousAreas {
  // Compact label grids after each stage (-1 = boundary).
  Grid<int32_t> dispersed;
  Grid<int32_t> eroded;
  Grid<int32_t> dilated;
  Grid<int32_t> labels;
  int num_dispersed = 0;  // regions with more than eta pixels
  int num_areas = 0;
  int num_splits = 0;
  int num_merges = 0;
  int num_filtered = 0;
  int num_reliable = 0;  // areas with r >= kappa
};

// The whole strategy, honouring the erosion / dilation / filtering switches.
HomogeneousAreas ComputeHomogeneousAreas(const Grid<uint8_t>& edges,
                                         const Grid<float>& inverse_depth,
                                         const PinholeIntrinsics& intrinsics,
                                         const DvpPriorOptions& options);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
