// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Per-view depth-map metrics against GT depth, at GT resolution (a smaller
// estimate, from max_image_size, is sampled at the nearest pixel).
// Percentages, over:
//   completeness[t]             GT-valid pixels whose estimate is within t
//                               metres (no estimate counts as a miss);
//   textureless_completeness[t] the same over GT-valid textureless pixels;
//   accuracy[t]                 pixels with both a GT and an estimate, whose
//                               estimate is within t;
//   coverage                    GT-valid pixels that have an estimate;
//   edge fattening              estimated background pixels beside an
//                               occluding edge that took the foreground's
//                               depth (edge_fattening.h).
#pragma once

#include "edge_fattening.h"
#include "scene_io.h"

#include <limits>
#include <string>
#include <vector>

namespace colmap {
namespace dvp_eval {

struct DepthMetricsOptions {
  std::vector<double> tolerances = {0.02, 0.10};
  EdgeFatteningOptions edge;
  void Check() const;
};

struct ViewDepthMetrics {
  std::string name;
  bool has_estimate = false;
  size_t num_gt_pixels = 0;
  size_t num_textureless_pixels = 0;
  double coverage = 0.0;
  std::vector<double> completeness;
  // Empty when the view has no textureless pixels (or no mask).
  std::vector<double> textureless_completeness;
  std::vector<double> accuracy;
  // Metres, over pixels with both; NaN when there are none.
  double mean_absolute_error = std::numeric_limits<double>::quiet_NaN();
  // Degrees between estimated and GT normals over pixels with both; NaN
  // when either normal map is missing.
  double mean_normal_error_deg = std::numeric_limits<double>::quiet_NaN();
  // The mean pools the views' counts, so small bands weigh little.
  EdgeFattening edge_fattening;
};

// estimate/textureless/normal maps may be null. A null estimate gives 0
// completeness and coverage (the method produced nothing for the view).
ViewDepthMetrics ComputeViewDepthMetrics(const std::string& name,
                                         const FloatMap& gt_depth,
                                         const FloatMap* estimate,
                                         const ByteMap* textureless,
                                         const FloatMap* gt_normals,
                                         const FloatMap* estimated_normals,
                                         const DepthMetricsOptions& options);

// Means over views. Views without an estimate count with their zeros in
// completeness and coverage; accuracy and the error means are over the
// views with estimates, textureless means over views with textureless
// pixels.
ViewDepthMetrics AverageDepthMetrics(
    const std::vector<ViewDepthMetrics>& views, size_t num_tolerances);

}  // namespace dvp_eval
}  // namespace colmap
