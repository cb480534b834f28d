// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Normal maps fitted to the depth maps they are written with (ours, not the
// paper's): each pixel's normal is that of the least-squares plane through
// its neighbours' 3D points on the same surface.
//
// Why: stock stereo_fusion keeps a point only where min_num_pixels views
// agree on depth *and* on normal (max_normal_error, 10 degrees). A PatchMatch
// normal comes from the matching cost, which is flat in the normal on
// textured walls at low resolution: on the 256x160 suite's `textured` room
// half of DVP's pixels with a depth within 2 cm had a normal more than 10
// degrees off, and fusion dropped them (benchmark/RESULTS.md). A normal
// fitted to the depth agrees across views wherever the depths agree.
#pragma once

#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/kernel/pixel_math.h"

namespace colmap {
namespace mvs {
namespace dvp {

// The fit's window: (2 kFittedNormalRadius + 1)^2 samples, `step` pixels
// apart. 5 is the matching patch's radius (11 x 11 samples).
constexpr int kFittedNormalRadius = 5;
// A neighbour is on the pixel's surface when its depth is within this
// share of the depth that the pixel's own PatchMatch plane predicts there.
// That plane's normal may be tens of degrees off (the reason for the fit),
// but over a window of a few per cent of the image it predicts depth far
// more closely than this, on a slanted floor as on a facing wall; a depth
// edge is not.
constexpr float kFittedNormalMaxRelativeDepth = 0.03f;
// Fewer samples than this on the pixel's surface: its normal is kept.
constexpr int kFittedNormalMinSamples = 8;

// The sample spacing for an image of this size: one pixel below 576 px on
// the long side, then one more per 384 px (2 at 768 px, 4 at 1536 px), so
// that the window covers about the same share of the image at every size.
// At 768x480 samples one pixel apart fitted worse normals than the
// PatchMatch ones on furnished_a and two pixels apart better (RESULTS.md).
DVP_HD int FittedNormalStep(int width, int height) {
  const int long_side = width > height ? width : height;
  const int step = (long_side + 192) / 384;
  return step < 1 ? 1 : step;
}

// The normal of pixel (x, y) fitted to `depth` (0: no depth), or `plane`'s
// own normal when the pixel has no depth or too few neighbours on its
// surface, or the fit is degenerate or grazing. `plane` is the pixel's
// PatchMatch plane. Faces the camera, as Plane::n does.
DVP_HD Vec3 DepthFittedNormal(const ImageView& depth, const Intrinsics& K, int x, int y,
                              int step, const Plane& plane) {
  if (!(At(depth, x, y) > 0)) return plane.n;
  const float u = static_cast<float>(x), v = static_cast<float>(y);
  // DepthOnPlane's terms: the plane's offset is the pixel's, the rays the samples'.
  const float offset = PlaneOffset(K, plane, u, v);
  InverseDepthNormalEquations equations;
  for (int dy = -kFittedNormalRadius; dy <= kFittedNormalRadius; ++dy) {
    const int ny = y + dy * step;
    if (ny < 0 || ny >= depth.height) continue;
    for (int dx = -kFittedNormalRadius; dx <= kFittedNormalRadius; ++dx) {
      const int nx = x + dx * step;
      if (nx < 0 || nx >= depth.width) continue;
      const float d = At(depth, nx, ny);
      if (!(d > 0)) continue;
      const float denom =
          Dot(plane.n, PixelRay(K, static_cast<float>(nx), static_cast<float>(ny)));
      const float predicted = fabsf(denom) < 1e-6f ? -1.0f : -offset / denom;
      if (!(predicted > 0) ||
          fabsf(d - predicted) > kFittedNormalMaxRelativeDepth * predicted) {
        continue;
      }
      equations.Add(dx * step, dy * step, 1.0 / d);
    }
  }
  Plane fitted;
  if (equations.count < kFittedNormalMinSamples || !equations.Solve(K, u, v, 1e-9, &fitted)) {
    return plane.n;
  }
  return fitted.n;
}

// Every pixel's fitted normal (fallback: its plane's normal), on the host
// for either backend, with `num_threads` threads (<= 0: all cores).
std::vector<Vec3> FitNormalsToDepth(const std::vector<float>& depth, int width, int height,
                                    const Intrinsics& K, const std::vector<Plane>& planes,
                                    int num_threads);

// The normals a pass writes with its filtered depth: fitted to it when
// params.depth_fitted_normals, else the planes' normals.
std::vector<Vec3> NormalsToWrite(const PassResult& result, int width, int height,
                                 const Intrinsics& K, const KernelParams& params,
                                 int num_threads);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
