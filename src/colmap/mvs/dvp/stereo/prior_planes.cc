// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/prior_planes.h"

#include <algorithm>
#include <cmath>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Back-projected point of pixel (x, y); false without depth.
bool PriorPoint(const HostImage& depth, const Intrinsics& K, int x, int y, Vec3* X) {
  const float d = depth.data[static_cast<size_t>(y) * depth.width + x];
  if (!(d > 0)) return false;
  *X = d * PixelRay(K, static_cast<float>(x), static_cast<float>(y));
  return true;
}

// Tangent between the neighbours lo and hi along one axis (a point pair),
// or false at the border, without depth, or across a depth jump.
bool Tangent(const HostImage& depth, const Intrinsics& K, int x0, int y0, int x1, int y1,
             const PriorPlaneOptions& options, Vec3* t) {
  if (x0 < 0 || y0 < 0 || x1 >= depth.width || y1 >= depth.height) return false;
  Vec3 a, b;
  if (!PriorPoint(depth, K, x0, y0, &a) || !PriorPoint(depth, K, x1, y1, &b)) return false;
  if (std::fabs(a.z - b.z) > options.max_rel_jump * std::min(a.z, b.z)) return false;
  *t = b - a;
  return true;
}

}  // namespace

std::vector<Plane> PlanesFromPriorDepth(const HostImage& depth, const Intrinsics& K,
                                        const PriorPlaneOptions& options) {
  std::vector<Plane> planes(depth.data.size());
  const int s = options.step;
  for (int y = 0; y < depth.height; ++y) {
    for (int x = 0; x < depth.width; ++x) {
      Plane& plane = planes[static_cast<size_t>(y) * depth.width + x];
      plane.depth = depth.data[static_cast<size_t>(y) * depth.width + x];
      plane.n = MakeVec3(0, 0, 0);
      Vec3 tu, tv;
      if (!(plane.depth > 0) || !Tangent(depth, K, x - s, y, x + s, y, options, &tu) ||
          !Tangent(depth, K, x, y - s, x, y + s, options, &tv)) {
        continue;
      }
      Vec3 n = Normalized(Cross(tu, tv));
      const Vec3 ray = Normalized(PixelRay(K, static_cast<float>(x), static_cast<float>(y)));
      if (Dot(n, ray) > 0) n = -n;
      if (std::fabs(Dot(n, ray)) >= options.min_abs_cos) plane.n = n;
    }
  }
  return planes;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
