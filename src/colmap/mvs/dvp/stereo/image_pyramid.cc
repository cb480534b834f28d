// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/image_pyramid.h"

#include <algorithm>
#include <cmath>

namespace colmap {
namespace mvs {
namespace dvp {

HostImage Downsample2x(const HostImage& image) {
  HostImage out;
  out.width = std::max(1, image.width / 2);
  out.height = std::max(1, image.height / 2);
  out.data.resize(static_cast<size_t>(out.width) * out.height);
  for (int y = 0; y < out.height; ++y) {
    const int y0 = std::min(2 * y, image.height - 1), y1 = std::min(2 * y + 1, image.height - 1);
    for (int x = 0; x < out.width; ++x) {
      const int x0 = std::min(2 * x, image.width - 1), x1 = std::min(2 * x + 1, image.width - 1);
      out.data[RowMajorOffset(x, y, out.width)] =
          0.25f * (image.data[RowMajorOffset(x0, y0, image.width)] +
                   image.data[RowMajorOffset(x1, y0, image.width)] +
                   image.data[RowMajorOffset(x0, y1, image.width)] +
                   image.data[RowMajorOffset(x1, y1, image.width)]);
    }
  }
  return out;
}

HostImage ResampleNearest(const HostImage& image, int width, int height) {
  HostImage out;
  out.width = width;
  out.height = height;
  out.data.resize(static_cast<size_t>(width) * height);
  const double sx = static_cast<double>(image.width) / width;
  const double sy = static_cast<double>(image.height) / height;
  for (int y = 0; y < height; ++y) {
    const int iy = std::min(image.height - 1, static_cast<int>((y + 0.5) * sy));
    for (int x = 0; x < width; ++x) {
      const int ix = std::min(image.width - 1, static_cast<int>((x + 0.5) * sx));
      out.data[RowMajorOffset(x, y, width)] = image.data[RowMajorOffset(ix, iy, image.width)];
    }
  }
  return out;
}

Intrinsics ScaleIntrinsics(const Intrinsics& K, int width, int height, int new_width,
                           int new_height) {
  const float sx = static_cast<float>(new_width) / width;
  const float sy = static_cast<float>(new_height) / height;
  Intrinsics out;
  out.fx = K.fx * sx;
  out.cx = K.cx * sx;
  out.fy = K.fy * sy;
  out.cy = K.cy * sy;
  return out;
}

std::vector<Plane> UpsamplePlanes(const std::vector<Plane>& coarse, const Intrinsics& K_coarse,
                                  int coarse_width, int coarse_height, const Intrinsics& K_fine,
                                  int fine_width, int fine_height) {
  std::vector<Plane> fine(static_cast<size_t>(fine_width) * fine_height);
  const double sx = static_cast<double>(coarse_width) / fine_width;
  const double sy = static_cast<double>(coarse_height) / fine_height;
  for (int y = 0; y < fine_height; ++y) {
    const int cy = std::min(coarse_height - 1, static_cast<int>((y + 0.5) * sy));
    for (int x = 0; x < fine_width; ++x) {
      const int cx = std::min(coarse_width - 1, static_cast<int>((x + 0.5) * sx));
      const Plane& c = coarse[RowMajorOffset(cx, cy, coarse_width)];
      Plane p = c;
      if (c.depth > 0) {
        const Vec3 X = c.depth * PixelRay(K_coarse, static_cast<float>(cx), static_cast<float>(cy));
        const float offset = -Dot(c.n, X);
        const float denom = Dot(c.n, PixelRay(K_fine, static_cast<float>(x), static_cast<float>(y)));
        const float d = std::fabs(denom) > 1e-6f ? -offset / denom : -1.0f;
        // Keep the coarse depth where the plane is grazing or flips sign.
        if (d > 0 && d < 2.0f * c.depth && d > 0.5f * c.depth) p.depth = d;
      }
      fine[RowMajorOffset(x, y, fine_width)] = p;
    }
  }
  return fine;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
