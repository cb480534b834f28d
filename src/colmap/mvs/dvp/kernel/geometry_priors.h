// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Geometry-driven propagation and refinement (the paper's last section):
// normals restricted to the hemisphere that every camera seeing the point
// allows, and depth intervals from fixed pixel steps along every visible
// view's epipolar line.
#pragma once

#include "colmap/mvs/dvp/kernel/epipolar.h"
#include "colmap/mvs/dvp/kernel/pass_context.h"

namespace colmap {
namespace mvs {
namespace dvp {

// Centre of source camera j in the reference frame.
DVP_HD Vec3 SourceCentre(const SourceView& view) { return view.ref_from_src.t; }

// n . v_j <= 0 for the viewing ray v_j of the reference camera and of every
// source view in `mask`: a surface with normal n at X is seen from its front
// by all of them.
DVP_HD bool NormalFacesViews(const PassContext& ctx, Vec3 n, Vec3 X, uint32_t mask) {
  if (Dot(n, X) >= 0) return false;
  for (int j = 0; j < ctx.num_views; ++j) {
    if (((mask >> j) & 1u) && Dot(n, X - SourceCentre(ctx.views[j])) > 0) return false;
  }
  return true;
}

// A random normal inside the aggregated visible hemisphere, constructed
// directly: take the axis c opposite the mean viewing direction, a random
// direction u orthogonal to it, and tilt c towards u by a random angle below
// the largest one every constraint n . v_j <= 0 allows along u. Falls back
// to the reference hemisphere when the cameras leave no common hemisphere.
DVP_HD Vec3 SampleVisibleNormal(const PassContext& ctx, Rng* rng, Vec3 X, uint32_t mask) {
  Vec3 sum = Normalized(X);
  for (int j = 0; j < ctx.num_views; ++j) {
    if ((mask >> j) & 1u) sum = sum + Normalized(X - SourceCentre(ctx.views[j]));
  }
  const Vec3 c = -Normalized(sum);
  // c must face every camera strictly, or the cone is (nearly) empty.
  bool inside = Dot(c, Normalized(X)) < -1e-3f;
  for (int j = 0; j < ctx.num_views && inside; ++j) {
    if ((mask >> j) & 1u) inside = Dot(c, Normalized(X - SourceCentre(ctx.views[j]))) < -1e-3f;
  }
  if (!inside) return RandomFacingNormal(rng, X);
  const Vec3 a = RandomUnitVector(rng);
  Vec3 u = a - Dot(a, c) * c;
  if (Norm(u) < 1e-6f) return c;
  u = Normalized(u);
  float theta_max = 1.5707963f;
  auto limit = [&](Vec3 v) {
    const float along = Dot(u, v);
    if (along > 0) {
      const float t = atan2f(-Dot(c, v), along);
      if (t < theta_max) theta_max = t;
    }
  };
  limit(Normalized(X));
  for (int j = 0; j < ctx.num_views; ++j) {
    if ((mask >> j) & 1u) limit(Normalized(X - SourceCentre(ctx.views[j])));
  }
  const float theta = 0.999f * theta_max * sqrtf(rng->Uniform());
  return Normalized(cosf(theta) * c + sinf(theta) * u);
}

// Order statistic of a small array: the k-th smallest (k from 1).
DVP_HD float KthSmallest(float* values, int n, int k) {
  for (int i = 1; i < n; ++i) {  // insertion sort: n <= 32
    const float v = values[i];
    int j = i - 1;
    while (j >= 0 && values[j] > v) {
      values[j + 1] = values[j];
      --j;
    }
    values[j + 1] = v;
  }
  return values[k - 1];
}

struct DepthIntervals {
  float left_min, left_max;    // below the current depth
  float right_min, right_max;  // above it
};

// For each visible view j, the depths whose projections lie alpha and
// alpha + beta pixels from the current one on either side of the epipolar
// line: D^l_j = (d^ll_j, d^lr_j) below and D^r_j = (d^rl_j, d^rr_j) above.
// They are aggregated with order statistics so that a depth inside the
// aggregated interval moves the match at least alpha pixels in at least mu
// views (the mu-th largest d^lr, the mu-th smallest d^rl) and at most
// alpha + beta pixels in at least mu views (the mu-th smallest d^ll, the
// mu-th largest d^rr); mu is capped by the number of visible views. This
// reading serves the paper's stated intent (its Q2 answer); its equation's
// min/max over "1 <= j <= mu" leaves the view order undefined.
// End point `which` (0: d^ll, 1: d^lr, 2: d^rl, 3: d^rr) of every visible
// view into values[]; a view counts only when all four of its depths exist.
DVP_HD int IntervalEnds(const PassContext& ctx, float u, float v, float depth, uint32_t mask,
                        float alpha, float beta, int which, float* values) {
  int n = 0;
  for (int j = 0; j < ctx.num_views; ++j) {
    if (!((mask >> j) & 1u)) continue;
    const SourceView& view = ctx.views[j];
    const EpipolarRay e = MakeEpipolarRay(ctx.K, view.K, view.src_from_ref, u, v);
    const float d[4] = {EpipolarShiftDepth(e, depth, -(alpha + beta)),
                        EpipolarShiftDepth(e, depth, -alpha), EpipolarShiftDepth(e, depth, alpha),
                        EpipolarShiftDepth(e, depth, alpha + beta)};
    if (d[0] <= 0 || d[1] <= 0 || d[2] <= 0 || d[3] <= 0) continue;
    values[n++] = d[which];
  }
  return n;
}

// One array is reused for the four end points (four passes over the views,
// not four arrays): this runs inside the update kernel, whose stack frame
// the GPU reserves for every resident thread.
DVP_HD bool EpipolarDepthIntervals(const PassContext& ctx, float u, float v, float depth,
                                   uint32_t mask, float alpha, float beta, int mu,
                                   DepthIntervals* out) {
  float values[kMaxSourceViews];
  const int n = IntervalEnds(ctx, u, v, depth, mask, alpha, beta, 0, values);
  if (n == 0) return false;
  const int m = mu < n ? mu : n;
  out->left_min = KthSmallest(values, n, m);
  IntervalEnds(ctx, u, v, depth, mask, alpha, beta, 1, values);
  out->left_max = KthSmallest(values, n, n - m + 1);   // m-th largest
  IntervalEnds(ctx, u, v, depth, mask, alpha, beta, 2, values);
  out->right_min = KthSmallest(values, n, m);
  IntervalEnds(ctx, u, v, depth, mask, alpha, beta, 3, values);
  out->right_max = KthSmallest(values, n, n - m + 1);  // m-th largest
  return out->left_min < out->left_max && out->left_max < depth && depth < out->right_min &&
         out->right_min < out->right_max;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
