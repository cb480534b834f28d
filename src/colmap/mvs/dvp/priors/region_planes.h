// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Region-wise planarization: a RANSAC plane per region in (x, y, inverse
// depth) image space, its inlier ratio r, and the plane similarity that
// erosion and dilation compare with sigma.
//
// Units (the paper names none):
// - A plane is held as inverse depth over pixel-index coordinates,
//   w(x, y) = a x + b y + c. A 3D plane is exactly such a plane, whatever the
//   (unknown) scale and shift of a monocular inverse depth.
// - Distances to a plane, and so delta and the RANSAC threshold, are
//   Euclidean in the space (x [px], y [px], 100 * w / s), s being the median
//   inverse depth of the plane's own region. For the gentle slopes of most
//   planes in that space this is the residual in percent of the region's
//   inverse depth: delta = 0.8 accepts a pixel 0.8 % off the plane. Dividing
//   by s makes it independent of the map's scale and of how far the region
//   is.
// - Plane similarity (the paper's formula grows with the offset difference,
//   contradicting its use, so we define one that serves its intent):
//     sim(pi_i, pi_j) = n_i . n_j - min(1, gap_ij / offset_scale)
//   n is the unit 3D normal in the camera frame (from the image-space plane
//   and the intrinsics), and gap_ij the median, over the pixels where the two
//   regions meet, of |w_i - w_j| / ((w_i + w_j) / 2): the relative jump in
//   inverse depth between the two planes there. Equal planes give 1; planes
//   meeting at a right-angled crease give about 0 (no gap, orthogonal
//   normals); parallel planes with a depth step of offset_scale (10 %) or
//   more give at most 0. sim is invariant to the scale of w; its shift must
//   be right, which is why monocular depth is aligned first.
//   Monocular maps bend planes by up to ~10 %, so two planes fit to parts of
//   one bent surface can lie 10 % apart where the parts meet although the
//   surface is continuous there. With the map at hand (SimilarityData), each
//   plane is therefore shifted onto its own region's data next to each
//   meeting pixel (by the median residual of that region's pixels within
//   kGapRadius) before w_i and w_j are compared: a bend then shows no gap, a
//   depth step still does. On an exactly planar map this changes nothing.
#pragma once

#include "colmap/mvs/dvp/util/grid.h"

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace colmap {
namespace mvs {
namespace dvp {

// COLMAP convention: the centre of pixel (0, 0) is at (0.5, 0.5).
struct PinholeIntrinsics {
  double fx = 1;
  double fy = 1;
  double cx = 0;
  double cy = 0;
};

struct RegionPlane {
  bool valid = false;
  // w(x, y) = a x + b y + c, x and y pixel indices (column, row).
  double a = 0;
  double b = 0;
  double c = 0;
  // Median inverse depth of the region: the unit of Distance().
  double scale = 1;
  // r: fraction of the region's pixels with depth that lie within the
  // inlier threshold.
  double inlier_ratio = 0;
  int num_valid = 0;

  double InverseDepthAt(double x, double y) const { return a * x + b * y + c; }
  // Distance of the pixel (x, y) with inverse depth w to the plane, in the
  // units of delta (see above).
  double Distance(double x, double y, double w) const;
  // Unit normal in the camera frame, pointing away from the camera.
  Eigen::Vector3d Normal(const PinholeIntrinsics& intrinsics) const;
};

struct PlaneFitOptions {
  double inlier_threshold = 0.8;  // units of delta
  int max_iterations = 200;
};

// Regions with depth at fewer than this fraction of their pixels get no
// plane: a fit to a few islands says little about the region.
constexpr double kMinDepthFraction = 0.25;

// RANSAC (adaptive, capped at max_iterations) on the pixels (indices into
// the grid) that have depth, then total-least-squares refinement on the
// inliers. Deterministic for given inputs. Invalid when fewer than 3 pixels,
// or fewer than kMinDepthFraction of them, have depth.
RegionPlane FitRegionPlane(const Grid<float>& inverse_depth,
                           const std::vector<int>& pixels,
                           const PlaneFitOptions& options);

// Total least squares on all pixels with depth (no RANSAC), for small
// patches; inlier_ratio is left 0. Invalid with fewer than 3 such pixels or
// when they are collinear.
RegionPlane FitPlaneLeastSquares(const Grid<float>& inverse_depth,
                                 const std::vector<int>& pixels);

// Fraction of the pixels with depth whose distance is <= threshold.
double InlierRatio(const RegionPlane& plane,
                   const Grid<float>& inverse_depth,
                   const std::vector<int>& pixels,
                   double threshold);

// The map and region membership for the local offset correction of the
// gap (see above): pixels of region i have membership == id_i, of region j
// membership == id_j.
struct SimilarityData {
  const Grid<float>* inverse_depth = nullptr;
  const Grid<int32_t>* membership = nullptr;
  int32_t id_i = 0;
  int32_t id_j = 1;
};
constexpr int kGapRadius = 4;

// sim(pi_i, pi_j) as defined above, the gap taken at `meeting_pixels`
// (indices into a grid of the given width). Without meeting pixels, or where
// a plane passes behind the camera, the gap term is its maximum, 1. Invalid
// planes give -2, below any sigma: callers check validity before erosion.
double PlaneSimilarity(const RegionPlane& plane_i,
                       const RegionPlane& plane_j,
                       const std::vector<int>& meeting_pixels,
                       int width,
                       const PinholeIntrinsics& intrinsics,
                       double offset_scale,
                       const SimilarityData* data = nullptr);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
