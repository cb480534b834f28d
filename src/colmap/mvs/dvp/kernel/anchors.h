// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Deformable PatchMatch: reliable/unreliable pixels, the anchor search, the
// depth-edge filter S' = {s in S | s in R_p}, and the plane through the
// anchors.
#pragma once

#include "colmap/mvs/dvp/kernel/epipolar.h"
#include "colmap/mvs/dvp/kernel/matching_cost.h"
#include "colmap/mvs/dvp/kernel/pass_context.h"

namespace colmap {
namespace mvs {
namespace dvp {

// How the patches of pixel (x, y) of this pass sample the reference image.
DVP_HD PatchSampling ReferenceSampling(const PassContext& ctx, int x, int y) {
  PatchSampling s = MakePatchSampling(ctx.ref, ctx.params.sigma_color, ctx.params.sigma_spatial,
                                      PatchLabels(ctx));
  const float* prior = PatchPriorDepth(ctx);
  if (prior != nullptr) {
    KeepPatchToPriorSurface(&s, prior, ctx.params.prior_patch_tolerance, ctx.K.fx, x, y);
  }
  return s;
}

// Cost of a plane in one view with a regular (non-deformable) patch.
DVP_HD float RegularViewCost(const PassContext& ctx, const PatchSampling& sampling,
                             const RefPatch& patch, int j, const Plane& plane, float u, float v) {
  const float c = PlaneOffset(ctx.K, plane, u, v);
  if (!(c > 0)) return kMaxCost;
  const SourceView& view = ctx.views[j];
  const Homography H = PlaneHomography(ctx.K, view.K, view.src_from_ref, plane.n, c);
  return SourcePatchCost(sampling, patch, view, H);
}

// The mean cost over the views of `mask` of the plane at depth `depth`
// with `plane`'s normal, the cost curve's value there.
DVP_HD float SweepCost(const PassContext& ctx, const PatchSampling& sampling,
                       const RefPatch& patch, uint32_t mask, const Plane& plane, float depth,
                       float u, float v) {
  Plane h = plane;
  h.depth = depth;
  float sum = 0;
  int num = 0;
  for (int j = 0; j < ctx.num_views; ++j) {
    if (!((mask >> j) & 1u)) continue;
    sum += RegularViewCost(ctx, sampling, patch, j, h, u, v);
    ++num;
  }
  return num > 0 ? sum / num : kMaxCost;
}

// Sample i of a sweep of n visited from the middle outwards, where the
// curve's first lower cost, which decides an unreliable pixel, is likeliest.
DVP_HD int SweepOrder(int i, int n) {
  const int mid = (n - 1) / 2;
  return (i & 1) ? mid + (i + 1) / 2 : mid - i / 2;
}

// The selected view (in mask) whose epipolar line at (u, v) moves fastest
// with depth, -1 when none projects the pixel: the view the reliability
// sweep runs in.
DVP_HD int SweepView(const PassContext& ctx, uint32_t mask, float depth, float u, float v) {
  int sweep_view = -1;
  float best_speed = 0;
  for (int j = 0; j < ctx.num_views; ++j) {
    if (!((mask >> j) & 1u)) continue;
    const EpipolarRay e = MakeEpipolarRay(ctx.K, ctx.views[j].K, ctx.views[j].src_from_ref, u, v);
    float u0, v0, u1, v1;
    if (!EpipolarPoint(e, depth, &u0, &v0) || !EpipolarPoint(e, depth * 1.01f, &u1, &v1)) {
      continue;
    }
    const float speed = (u1 - u0) * (u1 - u0) + (v1 - v0) * (v1 - v0);
    if (speed > best_speed) {
      best_speed = speed;
      sweep_view = j;
    }
  }
  return sweep_view;
}

// What the reliability sweep of one pixel works with: its plane and
// selected views, its reference patch, and the epipolar ray of the view the
// sweep runs in (SweepView).
struct ReliabilitySweep {
  Plane plane;
  uint32_t mask = 0;
  PatchSampling sampling;
  RefPatch patch;
  float u = 0, v = 0;
  EpipolarRay ray;
};

// Prepares the sweep of pixel (x, y); false when the pixel cannot be
// reliable: no depth, no selected view, no valid patch, or no view that
// projects it.
DVP_HD bool PrepareReliabilitySweep(const PassContext& ctx, int x, int y, ReliabilitySweep* r) {
  const PixelOffset idx = PixelIndex(ctx, x, y);
  const KernelParams& p = ctx.params;
  r->plane = ctx.state.planes[idx];
  r->mask = ctx.state.view_masks[idx];
  if (!(r->plane.depth > 0) || r->mask == 0) return false;
  r->sampling = ReferenceSampling(ctx, x, y);
  GatherRefPatch(r->sampling, x, y, p.window_radius, p.window_step, &r->patch, LabelAt(ctx, x, y));
  if (!r->patch.valid) return false;
  r->u = static_cast<float>(x);
  r->v = static_cast<float>(y);
  const int sweep_view = SweepView(ctx, r->mask, r->plane.depth, r->u, r->v);
  if (sweep_view < 0) return false;
  const SourceView& sv = ctx.views[sweep_view];
  r->ray = MakeEpipolarRay(ctx.K, sv.K, sv.src_from_ref, r->u, r->v);
  return true;
}

// The number of samples of the sweep, and the epipolar shift (px) of
// sample s of them: evenly from -reliability_range to +reliability_range.
DVP_HD int ReliabilitySamples(const KernelParams& p) {
  return p.reliability_samples < 3 ? 3 : p.reliability_samples;
}
DVP_HD float ReliabilityShift(const KernelParams& p, int s, int n) {
  return -p.reliability_range + 2.0f * p.reliability_range * s / (n - 1);
}

// The mean cost of the sweep's views at `depth` (SweepCost).
DVP_HD float SweepCostAt(const PassContext& ctx, const ReliabilitySweep& r, float depth) {
  return SweepCost(ctx, r.sampling, r.patch, r.mask, r.plane, depth, r.u, r.v);
}

// APD-style reliability: sweep the depth along the epipolar line of the
// selected view with the widest baseline (+-reliability_range px, same
// normal) and call the pixel reliable when its cost curve has one clear
// minimum at the current depth: a low cost there, and every hypothesis at
// least 6 px away costs clearly more. Textureless pixels have flat curves
// (or no valid patch at all) and come out unreliable.
// The verdict needs no sample between the centre and 6 px, and none after
// the first far sample within the margin of the centre's cost (the lowest
// far cost only falls): those are not evaluated.
DVP_HD bool ClassifyReliable(const PassContext& ctx, int x, int y) {
  const KernelParams& p = ctx.params;
  ReliabilitySweep r;
  if (!PrepareReliabilitySweep(ctx, x, y, &r)) return false;
  const int n = ReliabilitySamples(p);
  float centre_cost = kMaxCost;
  for (int s = 0; s < n; ++s) {
    if (fabsf(ReliabilityShift(p, s, n)) < 1e-3f) {
      centre_cost = SweepCostAt(ctx, r, r.plane.depth);
      break;
    }
  }
  if (!(centre_cost <= p.reliable_max_cost)) return false;
  float far_min = kMaxCost;
  if (!(far_min - centre_cost >= p.reliable_margin)) return false;
  for (int i = 0; i < n; ++i) {
    const float shift = ReliabilityShift(p, SweepOrder(i, n), n);
    if (!(fabsf(shift) >= 6.0f)) continue;
    const float depth = EpipolarShiftDepth(r.ray, r.plane.depth, shift);
    if (!(depth > 0)) continue;
    const float cost = SweepCostAt(ctx, r, depth);
    if (cost < far_min) {
      far_min = cost;
      if (!(far_min - centre_cost >= p.reliable_margin)) return false;
    }
  }
  return true;
}

// Least-squares plane through the anchors' current 3D points. Returns false
// for degenerate anchor layouts.
DVP_HD bool FitInverseDepthPlane(const Intrinsics& K, const float* us, const float* vs,
                                 const float* depths, int n, float u, float v, Plane* plane) {
  if (n < 3) return false;
  InverseDepthNormalEquations equations;
  for (int i = 0; i < n; ++i) {
    if (!(depths[i] > 0)) return false;
    equations.Add(us[i] - u, vs[i] - v, 1.0 / depths[i]);
  }
  return equations.Solve(K, u, v, 1e-9, plane);
}

// What the robust plane's triples read of each anchor, computed once per
// pixel instead of once per triple: the inlier test's divisions were most
// of the fit's time. The same bits as computing them per triple. Rays are
// kept by component, padded to kNumAnchors lanes, so that one triple's
// test over every anchor is one vector loop (the padding's lanes are
// masked off).
struct AnchorFitTerms {
  int n = 0;
  float ray_x[kNumAnchors], ray_y[kNumAnchors], ray_z[kNumAnchors];
  float inverse_depth[kNumAnchors];  // 1 / depth
  float tolerance[kNumAnchors];      // max_rel_residual / depth
  double inverse_depth_d[kNumAnchors];
  uint32_t positive = 0;  // anchors of positive depth
};

DVP_HD void MakeAnchorFitTerms(const Intrinsics& K, const float* us, const float* vs,
                               const float* depths, int n, float max_rel_residual,
                               AnchorFitTerms* t) {
  t->n = n;
  for (int m = 0; m < kNumAnchors; ++m) {
    const bool used = m < n;
    const Vec3 ray = used ? PixelRay(K, us[m], vs[m]) : MakeVec3(0, 0, 1);
    t->ray_x[m] = ray.x;
    t->ray_y[m] = ray.y;
    t->ray_z[m] = ray.z;
    t->inverse_depth[m] = used ? 1.0f / depths[m] : 0.0f;
    t->tolerance[m] = used ? max_rel_residual / depths[m] : 0.0f;
    t->inverse_depth_d[m] = used ? 1.0 / depths[m] : 0.0;
    if (used && depths[m] > 0) t->positive |= 1u << m;
  }
}

// The anchors within the tolerance of `candidate` (c: its PlaneOffset at
// the pixel): where DepthOnPlane gives d > 0 with |1/d - 1/depth| within
// the anchor's tolerance.
DVP_HD uint32_t AnchorInliers(const AnchorFitTerms& t, const Plane& candidate, float c) {
  uint32_t mask = 0;
  for (int m = 0; m < kNumAnchors; ++m) {
    const float denom =
        candidate.n.x * t.ray_x[m] + candidate.n.y * t.ray_y[m] + candidate.n.z * t.ray_z[m];
    const float d = -c / denom;
    const bool inlier = (fabsf(denom) >= 1e-6f) & (d > 0) &
                        (fabsf(1.0f / d - t.inverse_depth[m]) <= t.tolerance[m]);
    mask |= static_cast<uint32_t>(inlier) << m;
  }
  return mask & ((1u << t.n) - 1u);
}

DVP_HD int CountBits(uint32_t mask) {
  int n = 0;
  for (; mask != 0; mask &= mask - 1) ++n;
  return n;
}

// The anchors (a mask) within max_rel_residual of the plane through the
// triple of anchors with most of them, 0 when no triple gives a plane. Every
// triple is tried in order, the first with most inliers wins, and the
// search stops at a triple that every anchor fits (no later one can have
// more): on a plane, the first. At most 56 triples.
DVP_HD uint32_t BestTripleInliers(const Intrinsics& K, const float* us, const float* vs, int n,
                                  float u, float v, const AnchorFitTerms& t) {
  const PixelRays rays = MakePixelRays(K, u, v);
  int best_inliers = 0;
  uint32_t best_mask = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) {
        const uint32_t triple = (1u << i) | (1u << j) | (1u << k);
        if ((t.positive & triple) != triple) continue;
        InverseDepthNormalEquations equations;  // FitInverseDepthPlane's
        equations.Add(us[i] - u, vs[i] - v, t.inverse_depth_d[i]);
        equations.Add(us[j] - u, vs[j] - v, t.inverse_depth_d[j]);
        equations.Add(us[k] - u, vs[k] - v, t.inverse_depth_d[k]);
        Plane candidate;
        if (!equations.Solve(K, u, v, rays, 1e-9, &candidate)) continue;
        const float c = PlaneOffsetAlong(candidate, rays.ray);
        const uint32_t mask = AnchorInliers(t, candidate, c);
        const int inliers = CountBits(mask);
        if (inliers > best_inliers) {
          best_inliers = inliers;
          best_mask = mask;
          if (inliers == n) return best_mask;
        }
      }
    }
  }
  return best_mask;
}

// Robust plane through the anchors: the plane of the best triple
// (BestTripleInliers) refitted to its inliers by least squares. A
// false-reliable anchor with a wrong depth then cannot tilt the plane. At
// most kNumAnchors anchors (a pixel has no more).
DVP_HD bool FitAnchorPlaneRobust(const Intrinsics& K, const float* us, const float* vs,
                                 const float* depths, int n, float u, float v,
                                 float max_rel_residual, Plane* plane) {
  if (n > kNumAnchors) n = kNumAnchors;
  if (n < 3) return false;
  AnchorFitTerms t;
  MakeAnchorFitTerms(K, us, vs, depths, n, max_rel_residual, &t);
  const uint32_t best_mask = BestTripleInliers(K, us, vs, n, u, v, t);
  if (CountBits(best_mask) < 3) return false;
  float iu[kNumAnchors], iv[kNumAnchors], id[kNumAnchors];
  int m = 0;
  for (int a = 0; a < n && m < kNumAnchors; ++a) {
    if ((best_mask >> a) & 1u) {
      iu[m] = us[a];
      iv[m] = vs[a];
      id[m] = depths[a];
      ++m;
    }
  }
  return FitInverseDepthPlane(K, iu, iv, id, m, u, v, plane);
}

// Whether the window [x0, x1] x [y0, y1] may hold a reliable pixel: false
// only when the reliable counts say it holds none inside the image.
DVP_HD bool MayHoldReliable(const PassContext& ctx, int x0, int y0, int x1, int y1) {
  const int32_t* counts = ctx.state.reliable_counts;
  if (counts == nullptr) return true;
  x0 = x0 < 0 ? 0 : x0;
  y0 = y0 < 0 ? 0 : y0;
  x1 = x1 >= ctx.ref.width ? ctx.ref.width - 1 : x1;
  y1 = y1 >= ctx.ref.height ? ctx.ref.height - 1 : y1;
  if (x0 > x1 || y0 > y1) return false;
  const int stride = ctx.ref.width + 1;
  return counts[(y1 + 1) * stride + x1 + 1] - counts[y0 * stride + x1 + 1] -
             counts[(y1 + 1) * stride + x0] + counts[y0 * stride + x0] > 0;
}

// MayHoldReliable for the anchor search of a pixel that only area `area`
// may anchor (-1: any area): also false when the window holds only other
// areas' reliable pixels.
DVP_HD bool SearchMayHoldReliable(const PassContext& ctx, float area, int x0, int y0, int x1,
                                  int y1) {
  if (!MayHoldReliable(ctx, x0, y0, x1, y1)) return false;
  return !(area >= 0) || AreaMayHoldReliable(ctx.state.area_reliable_counts, area, x0, y0, x1, y1);
}

// The range of cos and sin over the angles within half_width of theta.
struct SectorBounds {
  float cos_lo, cos_hi, sin_lo, sin_hi;
};

DVP_HD SectorBounds MakeSectorBounds(float theta, float half_width) {
  const float a = theta - half_width, b = theta + half_width;
  SectorBounds s;
  s.cos_lo = fminf(cosf(a), cosf(b));
  s.cos_hi = fmaxf(cosf(a), cosf(b));
  s.sin_lo = fminf(sinf(a), sinf(b));
  s.sin_hi = fmaxf(sinf(a), sinf(b));
  // An axis inside the sector: cos or sin takes its extreme there.
  for (int m = -1; m <= 5; ++m) {
    const float axis = m * (0.5f * kPi);
    if (axis < a || axis > b) continue;
    switch ((m + 4) % 4) {
      case 0: s.cos_hi = 1.0f; break;
      case 1: s.sin_hi = 1.0f; break;
      case 2: s.cos_lo = -1.0f; break;
      default: s.sin_lo = -1.0f; break;
    }
  }
  return s;
}

// Whether any try of the anchor search around (x, y) at `radius` in a
// sector with these bounds may find a reliable pixel: a try lands within
// 0.75 to 1.25 times the radius, inside the sector, and scans k pixels
// around (SearchAnchors). A pixel of margin covers the rounding of the
// tries' angles and cosines.
DVP_HD bool SectorMayHoldReliable(const PassContext& ctx, float area, int x, int y,
                                  const SectorBounds& s, float radius, int k) {
  const float r0 = 0.75f * radius, r1 = 1.25f * radius;
  const float x_lo = x + fminf(r0 * s.cos_lo, r1 * s.cos_lo);
  const float x_hi = x + fmaxf(r0 * s.cos_hi, r1 * s.cos_hi);
  const float y_lo = y + fminf(r0 * s.sin_lo, r1 * s.sin_lo);
  const float y_hi = y + fmaxf(r0 * s.sin_hi, r1 * s.sin_hi);
  const int margin = k + 1;
  return SearchMayHoldReliable(ctx, area, static_cast<int>(floorf(x_lo)) - margin,
                               static_cast<int>(floorf(y_lo)) - margin,
                               static_cast<int>(ceilf(x_hi)) + margin,
                               static_cast<int>(ceilf(y_hi)) + margin);
}

// The angle of one of the anchor search's 8 sectors: 45 degrees.
constexpr float kAnchorSector = 0.785398163f;

// Which reliable pixels may anchor a pixel (see SearchAnchors): with the
// depth-edge aligned prior, those of its homogeneous area (by_label), or
// for a pixel of no area those on its surface in the prior.
struct AnchorRule {
  bool by_label = false;
  float own_label = -1.0f;
  PriorSurface surface;  // surface.w == nullptr: any surface
  // The only area whose reliable pixels the search can use (-1: any): p's
  // own, unless anchor_area_fallback also takes other areas' pixels.
  float search_area = -1.0f;
};

DVP_HD AnchorRule MakeAnchorRule(const PassContext& ctx, int x, int y) {
  const KernelParams& p = ctx.params;
  AnchorRule rule;
  rule.own_label = LabelAt(ctx, x, y);
  rule.by_label = p.edge_aligned_anchors && ctx.state.labels != nullptr && rule.own_label >= 0;
  if (p.edge_aligned_anchors && !rule.by_label) rule.surface = ReferenceSampling(ctx, x, y).prior;
  if (rule.by_label && !p.anchor_area_fallback) rule.search_area = rule.own_label;
  return rule;
}

// The anchor candidates of one sector: the reliable pixel of lowest cost
// that the rule admits (best), and of any area (any, for
// anchor_area_fallback: the nearest radius that had one).
struct SectorAnchor {
  int best_x = -1, best_y = -1;
  float best_cost = 1e30f;
  int any_x = -1, any_y = -1;
  float any_cost = 1e30f;
  bool any_done = false;
};

// Takes the reliable pixels within `reach` of a try (tx, ty) into the
// sector's candidates. A try that lands on an unreliable pixel looks for
// reliable ones around it (as APD replaces it by the nearest reliable
// pixel): thin reliable structures such as creases and seams are hit that
// way.
DVP_HD void ScanAroundTry(const PassContext& ctx, int x, int y, int tx, int ty, int reach,
                          const AnchorRule& rule, SectorAnchor* c) {
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const int ax = tx + dx, ay = ty + dy;
      if (!InImage(ctx, ax, ay) || (ax == x && ay == y)) continue;
      const PixelOffset a = PixelIndex(ctx, ax, ay);
      if (!ctx.state.reliable[a]) continue;
      const float cost = ctx.state.costs[a];
      if (!c->any_done && cost < c->any_cost) {
        c->any_cost = cost;
        c->any_x = ax;
        c->any_y = ay;
      }
      if (rule.by_label && LabelAt(ctx, ax, ay) != rule.own_label) continue;  // s in R_p
      if (OffPriorSurface(rule.surface, ax, ay)) continue;
      if (cost < c->best_cost) {
        c->best_cost = cost;
        c->best_x = ax;
        c->best_y = ay;
      }
    }
  }
}

// The sector of angles theta0 +- half a sector around (x, y), walked
// outwards until a radius has a candidate the rule admits.
DVP_HD SectorAnchor SearchSector(const PassContext& ctx, int x, int y, float theta0,
                                 const AnchorRule& rule, Rng* rng) {
  const KernelParams& p = ctx.params;
  // With reliable counts, steps whose sector holds no reliable pixel are
  // passed over whole (their draws skipped): far from any reliable pixel,
  // the trigonometry of every try was most of the search.
  const bool bounded = ctx.state.reliable_counts != nullptr;
  const SectorBounds bounds =
      bounded ? MakeSectorBounds(theta0, 0.5f * kAnchorSector) : SectorBounds();
  SectorAnchor c;
  for (int step = 0;; ++step) {
    const float radius = step < 5 ? static_cast<float>(2 << step) : 32.0f + 25.0f * (step - 4);
    if (radius > p.anchor_max_radius) break;
    const int reach = radius < 8 ? 1 : (radius < 32 ? 2 : 3);
    if (bounded && !SectorMayHoldReliable(ctx, rule.search_area, x, y, bounds, radius, reach)) {
      rng->Skip(2 * p.anchor_tries);
      continue;  // nothing found: any_done and the search go on unchanged
    }
    for (int t = 0; t < p.anchor_tries; ++t) {
      const float theta = theta0 + kAnchorSector * (rng->Uniform() - 0.5f);
      const float r = radius * (0.75f + 0.5f * rng->Uniform());
      const int tx = static_cast<int>(floorf(x + r * cosf(theta) + 0.5f));
      const int ty = static_cast<int>(floorf(y + r * sinf(theta) + 0.5f));
      if (!SearchMayHoldReliable(ctx, rule.search_area, tx - reach, ty - reach, tx + reach,
                                 ty + reach)) {
        continue;
      }
      ScanAroundTry(ctx, x, y, tx, ty, reach, rule, &c);
    }
    c.any_done = c.any_x >= 0;
    if (c.best_x >= 0) break;
  }
  return c;
}

// Records (ax, ay) as anchor `num` of pixel idx, with the views it selects.
DVP_HD void StoreAnchor(const PassContext& ctx, PixelOffset idx, int num, int ax, int ay) {
  int16_t* anchors = ctx.state.anchors + AnchorCoordinatesOffset(idx);
  anchors[2 * num] = static_cast<int16_t>(ax);
  anchors[2 * num + 1] = static_cast<int16_t>(ay);
  ctx.state.anchor_masks[AnchorMasksOffset(idx) + num] =
      ctx.state.view_masks[PixelIndex(ctx, ax, ay)];
}

// Anchor search for an unreliable pixel: in each of 8 sectors around p,
// walk outwards (radii 2, 4, 8, 16, 32, then +25 px) and take, at the first
// radius that has any, the reliable pixel of lowest cost among a few jittered
// tries. With the depth-edge aligned prior only pixels of p's homogeneous
// area qualify, so S' = {s in S | s in R_p} is searched for directly rather
// than filtered out of S afterwards: a sector whose nearest reliable pixel
// lies across a depth edge still gets an anchor from p's own area farther
// out. (Filtering afterwards, as the paper's wording allows, left most
// pixels with too few anchors.) A pixel on a prior boundary (label -1)
// belongs to no area; with prior-depth patches its anchors must lie on its
// surface in the coarse depth instead (the patches' rule), else none.
// Those pixels line every depth edge, and anchors on the foreground beside
// them were what fattened the background there.
DVP_HD void SearchAnchors(const PassContext& ctx, int x, int y) {
  const PixelOffset idx = PixelIndex(ctx, x, y);
  const KernelParams& p = ctx.params;
  ctx.state.num_anchors[idx] = 0;
  ctx.state.anchor_planes[idx].depth = -1.0f;
  if (!p.use_anchors || ctx.state.reliable[idx]) return;

  Rng rng = PixelRng(ctx, x, y, RngStream::kAnchors);
  const float rotation = kAnchorSector * rng.Uniform();
  const AnchorRule rule = MakeAnchorRule(ctx, x, y);
  float us[kNumAnchors], vs[kNumAnchors], ds[kNumAnchors];
  int num = 0;
  for (int k = 0; k < kNumAnchors; ++k) {
    const SectorAnchor anchor = SearchSector(ctx, x, y, rotation + k * kAnchorSector, rule, &rng);
    int ax = anchor.best_x, ay = anchor.best_y;
    if (ax < 0 && rule.by_label && p.anchor_area_fallback) {
      ax = anchor.any_x;
      ay = anchor.any_y;
    }
    if (ax < 0) continue;
    StoreAnchor(ctx, idx, num, ax, ay);
    us[num] = static_cast<float>(ax);
    vs[num] = static_cast<float>(ay);
    ds[num] = ctx.state.planes[PixelIndex(ctx, ax, ay)].depth;
    ++num;
  }
  ctx.state.num_anchors[idx] = static_cast<uint8_t>(num);
  Plane plane;
  if (FitAnchorPlaneRobust(ctx.K, us, vs, ds, num, static_cast<float>(x), static_cast<float>(y),
                           0.01f, &plane) &&
      plane.depth >= p.depth_min && plane.depth <= p.depth_max) {
    ctx.state.anchor_planes[idx] = plane;
  }
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
