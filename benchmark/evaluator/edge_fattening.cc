// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "edge_fattening.h"

#include "colmap/util/logging.h"

#include <cmath>
#include <limits>

namespace colmap {
namespace dvp_eval {
namespace {

// The nearest valid GT depth within the disc around (row, col), or +inf.
float NearestDepthAround(const FloatMap& gt, int row, int col, int radius) {
  const int width = static_cast<int>(gt.GetWidth());
  const int height = static_cast<int>(gt.GetHeight());
  float nearest = std::numeric_limits<float>::infinity();
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      if (dx * dx + dy * dy > radius * radius) continue;
      const int r = row + dy, c = col + dx;
      if (r < 0 || c < 0 || r >= height || c >= width) continue;
      const float d = gt.Get(r, c);
      if (IsValidDepth(d) && d < nearest) nearest = d;
    }
  }
  return nearest;
}

}  // namespace

void EdgeFatteningOptions::Check() const {
  THROW_CHECK_GT(radius, 0) << "the edge band's radius is at least 1 px.";
  THROW_CHECK(min_jump > 0.0 && min_jump < 1.0) << "the edge's depth jump is in (0, 1).";
}

double EdgeFattening::FattenedPercent() const {
  return num_estimated == 0 ? std::numeric_limits<double>::quiet_NaN()
                            : 100.0 * num_fattened / num_estimated;
}

EdgeFattening ComputeEdgeFattening(const FloatMap& gt_depth, const FloatMap* estimate,
                                   const EdgeFatteningOptions& options) {
  options.Check();
  const int width = static_cast<int>(gt_depth.GetWidth());
  const int height = static_cast<int>(gt_depth.GetHeight());
  EdgeFattening result;
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      const float gt = gt_depth.Get(row, col);
      if (!IsValidDepth(gt)) continue;
      const float front = NearestDepthAround(gt_depth, row, col, options.radius);
      if (!(front < (1.0 - options.min_jump) * gt)) continue;
      ++result.num_band_pixels;
      if (estimate == nullptr) continue;
      const float depth = SampleNearest(*estimate, width, height, col, row);
      if (!IsValidDepth(depth)) continue;
      ++result.num_estimated;
      result.num_fattened += std::abs(depth - front) < std::abs(depth - gt);
    }
  }
  return result;
}

}  // namespace dvp_eval
}  // namespace colmap
