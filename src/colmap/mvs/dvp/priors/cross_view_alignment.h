// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Cross-view refit of the monocular alignment (ours, beyond the paper).
//
// AlignToPoints fits 1/z = scale * w + shift to a view's SfM points. When
// the points span little of the view's depth (a close view of a plain wall
// whose only texture is one poster), they fix only one combination of scale
// and shift, and the fit misses the rest of the view by several percent
// (benchmark/RESULTS.md: up to 9 % on the suite's close-up views). The
// other views' aligned coarse depth, seen from this view, covers what the
// points do not. The refit minimizes, with Cauchy weights on relative
// inverse-depth residuals, the view's SfM residuals (total weight 1) plus
// the residuals against the other views' depth (total weight `weight`), so
// a direction the points pin down barely moves and one they leave free is
// set by the other views.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "colmap/mvs/dvp/priors/mono_depth.h"
#include "colmap/mvs/dvp/priors/region_planes.h"
#include "colmap/mvs/dvp/util/compact_sparse_model.h"
#include "colmap/mvs/dvp/util/grid.h"

namespace colmap {
namespace mvs {
namespace dvp {

// One view's unaligned coarse inverse depth on a coarse grid, its camera and
// its alignment to its own points.
struct CoarseView {
  // Sample (u, v) lies at image position ((u + 0.5) step, (v + 0.5) step),
  // COLMAP's pixel convention; NaN where the map has no value.
  Grid<float> samples;
  int step = 1;
  PinholeIntrinsics intrinsics;  // of the full image
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // cam_from_world
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  std::vector<DepthObservation> points;
  Alignment alignment;  // to the points alone
};

// Samples `inverse_depth` (the image's size) with a step that leaves at most
// `max_samples` samples along the longer side.
Grid<float> SampleCoarse(const Grid<float>& inverse_depth, int max_samples, int* step);

struct CrossViewFit {
  double scale = 1;
  double shift = 0;
  int num_samples = 0;  // other views' samples that landed in the view
  int num_views = 0;    // views they came from
};

// The refit of views[view] against views[neighbors] (unaligned neighbours
// and the view itself are skipped). Returns the view's own alignment, with
// no samples, when it is not aligned, `weight` <= 0, or fewer than
// `min_samples` samples land in it.
CrossViewFit RefitAcrossViews(const std::vector<CoarseView>& views,
                              int view,
                              const std::vector<int>& neighbors,
                              double weight,
                              int min_samples = 100);

// The (at most) max_views views that share the most SfM points with
// `view`, most first (ties: the smaller image id first). `model` holds the
// observations (SparseModelParts::kWithObservations).
std::vector<int> MostOverlappingViews(const CompactSparseModel& model, int view, int max_views);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
