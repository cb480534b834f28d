// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Two-view geometry of a reference pixel: where its depth hypothesis lands
// in a source view, which depth moves that point a given number of pixels
// along the epipolar line, and the forward-backward reprojection error.
#pragma once

#include "colmap/mvs/dvp/kernel/pixel_math.h"

namespace colmap {
namespace mvs {
namespace dvp {

// The source projection of the ray through reference pixel (u, v) is
// x(d) = (d * a + b) / (d * a.z + b.z) with a = K_s R ray, b = K_s t.
struct EpipolarRay {
  Vec3 a;
  Vec3 b;
};

DVP_HD EpipolarRay MakeEpipolarRay(const Intrinsics& Kr, const Intrinsics& Ks,
                                   const Rigid& src_from_ref, float u, float v) {
  const Vec3 ray = PixelRay(Kr, u, v);
  const Vec3 Rr = src_from_ref.R * ray;
  EpipolarRay e;
  e.a = MakeVec3(Ks.fx * Rr.x + Ks.cx * Rr.z, Ks.fy * Rr.y + Ks.cy * Rr.z, Rr.z);
  const Vec3 t = src_from_ref.t;
  e.b = MakeVec3(Ks.fx * t.x + Ks.cx * t.z, Ks.fy * t.y + Ks.cy * t.z, t.z);
  return e;
}

DVP_HD bool EpipolarPoint(const EpipolarRay& e, float depth, float* su, float* sv) {
  const float z = depth * e.a.z + e.b.z;
  if (z <= 1e-8f) return false;
  *su = (depth * e.a.x + e.b.x) / z;
  *sv = (depth * e.a.y + e.b.y) / z;
  return true;
}

// Depth whose source projection lies `shift` pixels from the projection of
// `depth` along the epipolar line; positive shifts move towards the
// projections of larger depths. Returns -1 when no such positive depth
// exists (the shift runs past the epipole or the vanishing point).
DVP_HD float EpipolarShiftDepth(const EpipolarRay& e, float depth, float shift) {
  float u0, v0;
  if (!EpipolarPoint(e, depth, &u0, &v0)) return -1.0f;
  // Direction of increasing depth, from the derivative of x(d).
  const float z = depth * e.a.z + e.b.z;
  const float du = (e.a.x * z - (depth * e.a.x + e.b.x) * e.a.z) / (z * z);
  const float dv = (e.a.y * z - (depth * e.a.y + e.b.y) * e.a.z) / (z * z);
  const float len = sqrtf(du * du + dv * dv);
  if (len < 1e-12f) return -1.0f;
  const float qu = u0 + shift * du / len;
  const float qv = v0 + shift * dv / len;
  // Solve q = (d a + b) / (d a.z + b.z) for d along the better-conditioned axis.
  float d;
  if (fabsf(du) >= fabsf(dv)) {
    const float denom = qu * e.a.z - e.a.x;
    if (fabsf(denom) < 1e-12f) return -1.0f;
    d = (e.b.x - qu * e.b.z) / denom;
  } else {
    const float denom = qv * e.a.z - e.a.y;
    if (fabsf(denom) < 1e-12f) return -1.0f;
    d = (e.b.y - qv * e.b.z) / denom;
  }
  if (!(d > 0) || d * e.a.z + e.b.z <= 1e-8f) return -1.0f;
  return d;
}

// Forward-backward reprojection error (pixels) of reference pixel (u, v) at
// `depth` through a source depth map; `src_depth_out` receives the source
// depth read there (0 when there is none). Returns a negative value when the
// point leaves the source image or the source has no depth there.
DVP_HD float ReprojectionError(const Intrinsics& Kr, const Intrinsics& Ks,
                               const Rigid& src_from_ref, const Rigid& ref_from_src,
                               const ImageView& src_depth, float u, float v, float depth,
                               float* src_depth_out, float* projected_depth_out) {
  *src_depth_out = 0;
  const Vec3 X = depth * PixelRay(Kr, u, v);
  const Vec3 Xs = Apply(src_from_ref, X);
  *projected_depth_out = Xs.z;
  float su, sv;
  if (!ProjectPoint(Ks, Xs, &su, &sv)) return -1.0f;
  const int ix = static_cast<int>(su + 0.5f);
  const int iy = static_cast<int>(sv + 0.5f);
  if (su < -0.5f || sv < -0.5f || ix < 0 || iy < 0 || ix >= src_depth.width ||
      iy >= src_depth.height) {
    return -1.0f;
  }
  const float ds = At(src_depth, ix, iy);
  *src_depth_out = ds;
  if (!(ds > 0)) return -1.0f;
  const Vec3 Xs2 = ds * PixelRay(Ks, su, sv);
  const Vec3 Xr2 = Apply(ref_from_src, Xs2);
  float ru, rv;
  if (!ProjectPoint(Kr, Xr2, &ru, &rv)) return -1.0f;
  return sqrtf((ru - u) * (ru - u) + (rv - v) * (rv - v));
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
