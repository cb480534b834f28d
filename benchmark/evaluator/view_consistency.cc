// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "view_consistency.h"

#include "parallel.h"

#include "colmap/util/logging.h"

#include <cmath>

namespace colmap {
namespace dvp_eval {
namespace {

// Whether the depth at (col, row) of `ref` survives the round trip through
// `source` (both views already sized to their maps).
bool AgreesWith(const View& ref,
                const View& source,
                const FloatMap& source_depth,
                const int col,
                const int row,
                const double depth,
                const ConsistencyOptions& options) {
  const Eigen::Vector3d world = ref.PixelToWorld(col, row, depth);
  const Eigen::Vector3d in_source = source.WorldToPixel(world);
  if (in_source.z() <= 0.0) return false;
  const int source_col = static_cast<int>(std::lround(in_source.x()));
  const int source_row = static_cast<int>(std::lround(in_source.y()));
  if (source_col < 0 || source_row < 0 ||
      source_col >= static_cast<int>(source_depth.GetWidth()) ||
      source_row >= static_cast<int>(source_depth.GetHeight())) {
    return false;
  }
  const float source_z = source_depth.Get(source_row, source_col);
  if (!IsValidDepth(source_z)) return false;
  const Eigen::Vector3d back = ref.WorldToPixel(
      source.PixelToWorld(in_source.x(), in_source.y(), source_z));
  if (back.z() <= 0.0) return false;
  const double reprojection =
      std::hypot(back.x() - col, back.y() - row);
  return reprojection <= options.max_reprojection_px &&
         std::abs(back.z() - depth) <= options.max_relative_depth * depth;
}

}  // namespace

void ConsistencyOptions::Check() const {
  THROW_CHECK_GT(max_relative_depth, 0.0);
  THROW_CHECK_GT(max_reprojection_px, 0.0);
  THROW_CHECK_GT(num_neighbors, 0);
}

std::vector<ViewConsistency> ComputeViewConsistency(
    const std::vector<View>& views,
    const std::vector<std::optional<FloatMap>>& depth_maps,
    const std::vector<std::vector<int>>& neighbors,
    const ConsistencyOptions& options) {
  options.Check();
  THROW_CHECK_EQ(views.size(), depth_maps.size());
  THROW_CHECK_EQ(views.size(), neighbors.size());
  std::vector<View> sized;
  for (size_t v = 0; v < views.size(); ++v) {
    sized.push_back(depth_maps[v] ? views[v].Resized(
                                        depth_maps[v]->GetWidth(),
                                        depth_maps[v]->GetHeight())
                                  : views[v]);
  }

  std::vector<ViewConsistency> results(views.size());
  for (size_t v = 0; v < views.size(); ++v) {
    ViewConsistency& result = results[v];
    result.name = views[v].Name();
    std::vector<int> sources;
    for (const int n : neighbors[v]) {
      if (static_cast<int>(result.neighbors.size()) >= options.num_neighbors) {
        break;
      }
      result.neighbors.push_back(views[n].Name());
      if (depth_maps[n]) sources.push_back(n);
    }
    if (!depth_maps[v]) continue;
    result.has_map = true;
    const FloatMap& depth = *depth_maps[v];
    const int width = static_cast<int>(depth.GetWidth());
    const int height = static_cast<int>(depth.GetHeight());
    std::vector<size_t> valid_per_row(height, 0);
    std::vector<size_t> agree_per_row(height, 0);
    ParallelForRanges(
        height, options.num_threads, [&](const size_t begin, const size_t end) {
          for (size_t row = begin; row < end; ++row) {
            for (int col = 0; col < width; ++col) {
              const float z = depth.Get(row, col);
              if (!IsValidDepth(z)) continue;
              ++valid_per_row[row];
              for (const int s : sources) {
                if (AgreesWith(sized[v], sized[s], *depth_maps[s], col,
                               static_cast<int>(row), z, options)) {
                  ++agree_per_row[row];
                  break;
                }
              }
            }
          }
        });
    size_t valid = 0;
    size_t agree = 0;
    for (int row = 0; row < height; ++row) {
      valid += valid_per_row[row];
      agree += agree_per_row[row];
    }
    result.coverage = 100.0 * valid / (static_cast<double>(width) * height);
    result.agreement = valid == 0 ? 0.0 : 100.0 * agree / valid;
  }
  return results;
}

ViewConsistency AverageConsistency(const std::vector<ViewConsistency>& views) {
  ViewConsistency mean;
  mean.name = "mean";
  size_t count = 0;
  for (const ViewConsistency& view : views) {
    if (!view.has_map) continue;
    ++count;
    mean.coverage += view.coverage;
    mean.agreement += view.agreement;
  }
  mean.has_map = count > 0;
  if (count > 0) {
    mean.coverage /= count;
    mean.agreement /= count;
  }
  return mean;
}

}  // namespace dvp_eval
}  // namespace colmap
