// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Metrics that need no ground truth, for real scenes (and reported on
// generated ones too):
//   coverage   share of a map's pixels with a valid depth;
//   agreement  share of those whose 3D point, projected into a neighbouring
//              view and lifted with that view's depth, lands back within
//              max_reprojection_px of the pixel with a depth within
//              max_relative_depth of its own, for at least one of the
//              neighbours (the forward-backward check of COLMAP's
//              geometric consistency, with neighbour maps as they are).
// Percentages.
#pragma once

#include "scene_io.h"

#include <optional>
#include <string>
#include <vector>

namespace colmap {
namespace dvp_eval {

struct ConsistencyOptions {
  double max_relative_depth = 0.01;
  double max_reprojection_px = 1.0;
  int num_neighbors = 4;
  int num_threads = -1;
  void Check() const;
};

struct ViewConsistency {
  std::string name;
  bool has_map = false;
  double coverage = 0.0;
  double agreement = 0.0;
  std::vector<std::string> neighbors;
};

// views: full-size views; depth_maps: one per view (nullopt = missing, e.g.
// the method skipped it); neighbors: per view, indices into views.
std::vector<ViewConsistency> ComputeViewConsistency(
    const std::vector<View>& views,
    const std::vector<std::optional<FloatMap>>& depth_maps,
    const std::vector<std::vector<int>>& neighbors,
    const ConsistencyOptions& options);

// Means over views that have a map; both 0 when none has.
ViewConsistency AverageConsistency(const std::vector<ViewConsistency>& views);

}  // namespace dvp_eval
}  // namespace colmap
