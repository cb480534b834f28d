// Test-only: analytic scenes rendered by ray casting, for the kernel tests.
#pragma once

#include <cmath>
#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace testing {

// A textured plane n . X + c = 0 in the reference frame; the texture is a
// sum of sines over the plane's 3D points (textureless when amplitude 0).
struct TexturedPlane {
  Vec3 n = MakeVec3(0, 0, -1);
  float c = 2.0f;  // z = 2 for the default plane
  float amplitude = 0.35f;
  float Texture(Vec3 X) const {
    return 0.5f + amplitude * (0.5f * std::sin(23.0f * X.x + 3.0f * X.y) +
                               0.3f * std::sin(31.0f * X.y - 7.0f * X.x + 1.0f) +
                               0.2f * std::sin(57.0f * (X.x + X.y)));
  }
};

inline Intrinsics TestIntrinsics(int width, int height) {
  return Intrinsics{0.9f * width, 0.9f * width, 0.5f * width, 0.5f * height};
}

// Camera at reference-frame position `centre`, axes parallel to the
// reference camera's.
inline Rigid TranslatedCamera(Vec3 centre) {
  Rigid r;
  r.t = -centre;
  return r;
}

// Renders the plane as seen by a camera with cam_from_ref `T`; pixels whose
// ray misses the plane get 0.
inline HostImage RenderPlane(const TexturedPlane& plane, const Intrinsics& K, const Rigid& T,
                             int width, int height, HostImage* depth = nullptr) {
  HostImage img;
  img.width = width;
  img.height = height;
  img.data.assign(static_cast<size_t>(width) * height, 0.0f);
  if (depth) *depth = img;
  // Inverse transform: X_ref = R^T (X_cam - t).
  Mat3 Rt;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) Rt.m[3 * i + k] = T.R.m[3 * k + i];
  const Vec3 centre = -(Rt * T.t);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Vec3 dir = Rt * PixelRay(K, static_cast<float>(x), static_cast<float>(y));
      const float denom = Dot(plane.n, dir);
      if (std::fabs(denom) < 1e-9f) continue;
      const float s = -(plane.c + Dot(plane.n, centre)) / denom;
      if (s <= 0) continue;
      const Vec3 X = centre + s * dir;
      img.data[y * width + x] = plane.Texture(X);
      if (depth) depth->data[y * width + x] = s;  // ray has z = 1 in camera frame
    }
  }
  return img;
}

}  // namespace testing
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
