// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/depth_range.h"

#include <algorithm>
#include <cmath>

namespace colmap {
namespace mvs {
namespace dvp {

DepthRange StretchedDepthRange(std::vector<float>* depths) {
  if (depths->empty()) return {-1.0f, -1.0f};
  std::sort(depths->begin(), depths->end());
  const float kMinPercentile = 0.01f;
  const float kMaxPercentile = 0.99f;
  DepthRange range((*depths)[depths->size() * kMinPercentile],
                   (*depths)[depths->size() * kMaxPercentile]);
  const float kStretchRatio = 0.25f;
  range.first *= (1.0f - kStretchRatio);
  range.second *= (1.0f + kStretchRatio);
  return range;
}

DepthRange DepthMapRange(const HostImage& depth, int max_samples) {
  const double pixels = static_cast<double>(depth.width) * depth.height;
  const int step = std::max(1, static_cast<int>(std::ceil(std::sqrt(pixels / max_samples))));
  std::vector<float> depths;
  for (int y = 0; y < depth.height; y += step) {
    for (int x = 0; x < depth.width; x += step) {
      const float d = depth.data[static_cast<size_t>(y) * depth.width + x];
      if (d > 0 && std::isfinite(d)) depths.push_back(d);
    }
  }
  return StretchedDepthRange(&depths);
}

DepthRange UnionOfRanges(const DepthRange& a, const DepthRange& b) {
  if (!(a.first > 0)) return b;
  if (!(b.first > 0)) return a;
  return {std::min(a.first, b.first), std::max(a.second, b.second)};
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
