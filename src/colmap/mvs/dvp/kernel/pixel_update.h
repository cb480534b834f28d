// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// One PatchMatch step of one reference pixel: gather hypotheses (the current
// one, the adaptive-checkerboard candidates, the anchor plane), score them in
// every source view with the (deformable) matching cost, select views,
// keep the best, refine it with random and perturbed hypotheses.
#pragma once

#include "colmap/mvs/dvp/kernel/anchors.h"
#include "colmap/mvs/dvp/kernel/epipolar.h"
#include "colmap/mvs/dvp/kernel/geometry_priors.h"
#include "colmap/mvs/dvp/kernel/matching_cost.h"
#include "colmap/mvs/dvp/kernel/pass_context.h"
#include "colmap/mvs/dvp/kernel/view_selection.h"

namespace colmap {
namespace mvs {
namespace dvp {

// The reference patches of one pixel: the regular patch, or for a deformable
// (unreliable) pixel the centre patch B_p and the anchor sub-patches B_s.
struct PatchSet {
  PatchSampling sampling;
  RefPatch centre;
  RefPatch anchors[kNumAnchors];
  uint32_t anchor_masks[kNumAnchors];  // views each anchor is visible in
  int num_anchors = 0;
  bool deformable = false;
};

// With kAnchorOutsideSkipByCurrent, an anchor that `current` warps out of
// source j leaves view j's mask, so that every hypothesis of this update is
// scored on the same anchors.
DVP_HD void DropAnchorsOutsideSources(const PassContext& ctx, int x, int y, const Plane& current,
                                      PatchSet* ps) {
  const float c = PlaneOffset(ctx.K, current, static_cast<float>(x), static_cast<float>(y));
  if (!(c > 0)) return;
  for (int j = 0; j < ctx.num_views; ++j) {
    const SourceView& view = ctx.views[j];
    const Homography H = PlaneHomography(ctx.K, view.K, view.src_from_ref, current.n, c);
    for (int a = 0; a < ps->num_anchors; ++a) {
      if (!PatchInsideSource(ps->anchors[a], view.image, H)) ps->anchor_masks[a] &= ~(1u << j);
    }
  }
}

DVP_HD void GatherPatchSet(const PassContext& ctx, int x, int y, const Plane& current,
                           PatchSet* ps) {
  const KernelParams& p = ctx.params;
  const PixelOffset idx = PixelIndex(ctx, x, y);
  const int num_anchors = p.use_anchors ? ctx.state.num_anchors[idx] : 0;
  ps->sampling = ReferenceSampling(ctx, x, y);
  ps->deformable = IsDeformable(p, ctx.state.reliable[idx], num_anchors);
  if (!ps->deformable) {
    ps->num_anchors = 0;
    GatherRefPatch(ps->sampling, x, y, p.window_radius, p.window_step, &ps->centre,
                   LabelAt(ctx, x, y));
    return;
  }
  GatherRefPatch(ps->sampling, x, y, p.window_radius, p.centre_patch_step, &ps->centre,
                 LabelAt(ctx, x, y));
  const int16_t* anchors = ctx.state.anchors + AnchorCoordinatesOffset(idx);
  ps->num_anchors = 0;
  const int stride = (num_anchors + p.cost_anchors - 1) / p.cost_anchors;
  for (int a = 0; a < num_anchors; a += stride) {
    RefPatch& patch = ps->anchors[ps->num_anchors];
    GatherRefPatch(ps->sampling, anchors[2 * a], anchors[2 * a + 1], p.window_radius,
                   p.anchor_patch_step, &patch);
    if (patch.valid) {
      ps->anchor_masks[ps->num_anchors] =
          p.visibility_aware_anchors ? ctx.state.anchor_masks[AnchorMasksOffset(idx) + a] : ~0u;
      ++ps->num_anchors;
    }
  }
  if (ps->num_anchors == 0) {
    ps->deformable = false;
    GatherRefPatch(ps->sampling, x, y, p.window_radius, p.window_step, &ps->centre,
                   LabelAt(ctx, x, y));
    return;
  }
  if (p.anchor_outside_source == kAnchorOutsideSkipByCurrent) {
    DropAnchorsOutsideSources(ctx, x, y, current, ps);
  }
}

// m_ij for one hypothesis in source view j: the regular cost, or the
// deformable m = lambda m(p, B_p) + (1 - lambda) mean_s m(s, B_s), every
// patch warped by p's plane, over the anchors visible in view j (S''_ij;
// with none visible, the centre patch alone); plus the geometric term.
// An anchor whose patch the plane warps out of the source image costs the
// maximum (as any patch that leaves the image, APD's choice), or, by
// anchor_outside_source, is left out of the mean for that plane or for
// every plane of the update (DropAnchorsOutsideSources).
DVP_HD float ViewCost(const PassContext& ctx, const PatchSet& ps, int j, const Plane& plane,
                      float u, float v) {
  const KernelParams& p = ctx.params;
  const SourceView& view = ctx.views[j];
  const float c = PlaneOffset(ctx.K, plane, u, v);
  float cost = kMaxCost;
  if (c > 0) {
    const Homography H = PlaneHomography(ctx.K, view.K, view.src_from_ref, plane.n, c);
    cost = SourcePatchCost(ps.sampling, ps.centre, view, H);
    if (ps.deformable) {
      float sum = 0;
      int num = 0;
      for (int a = 0; a < ps.num_anchors; ++a) {
        if (!((ps.anchor_masks[a] >> j) & 1u)) continue;
        if (p.anchor_outside_source == kAnchorOutsideSkipPerPlane &&
            !PatchInsideSource(ps.anchors[a], view.image, H)) {
          continue;
        }
        sum += SourcePatchCost(ps.sampling, ps.anchors[a], view, H);
        ++num;
      }
      if (num > 0) cost = p.lambda * cost + (1.0f - p.lambda) * sum / num;
    }
  }
  if (p.geometric && view.depth.data != nullptr) {
    float src_depth, projected_depth;
    const float err = ReprojectionError(ctx.K, view.K, view.src_from_ref, view.ref_from_src,
                                        view.depth, u, v, plane.depth, &src_depth,
                                        &projected_depth);
    const float cap = p.geom_consistency_max_cost;
    cost += p.geom_consistency_regularizer * ((err < 0 || err > cap) ? cap : err);
  }
  return cost;
}

DVP_HD void ViewCosts(const PassContext& ctx, const PatchSet& ps, const Plane& plane, float u,
                      float v, float* costs) {
  for (int j = 0; j < ctx.num_views; ++j) costs[j] = ViewCost(ctx, ps, j, plane, u, v);
}

// The weighted mean cost of a plane over the views (AggregateCost without
// the per-view array; views of weight 0 are not evaluated at all).
DVP_HD float WeightedCost(const PassContext& ctx, const PatchSet& ps, const Plane& plane, float u,
                          float v, const float* weights) {
  float sum = 0, sum_w = 0;
  for (int j = 0; j < ctx.num_views; ++j) {
    if (!(weights[j] > 0)) continue;
    sum += weights[j] * ViewCost(ctx, ps, j, plane, u, v);
    sum_w += weights[j];
  }
  return sum_w > 0 ? sum / sum_w : kMaxCost;
}

// Whether every view cost is at least 0 (the deformable cost's weights
// lie in [0, 1], the geometric term adds), as a partial WeightedCost's
// bound needs (ScoreBelow).
DVP_HD bool ViewCostsNonNegative(const KernelParams& p) {
  return p.lambda >= 0 && p.lambda <= 1 && p.geom_consistency_regularizer >= 0 &&
         p.geom_consistency_max_cost >= 0;
}

// Whether a plane scores below `bound`: its WeightedCost plus `penalty`,
// summed in WeightedCost's order. With non-negative view costs the sum
// only grows and rounding is monotonic, so once the partial sum scores
// `bound` or more the rest of the views cannot bring it below: they are
// not evaluated. Sets *cost when it does score below.
DVP_HD bool ScoreBelow(const PassContext& ctx, const PatchSet& ps, const Plane& plane, float u,
                       float v, const float* weights, float penalty, float bound, float* cost) {
  float sum_w = 0;
  for (int j = 0; j < ctx.num_views; ++j) {
    if (weights[j] > 0) sum_w += weights[j];
  }
  if (!(sum_w > 0) || !ViewCostsNonNegative(ctx.params)) {
    *cost = WeightedCost(ctx, ps, plane, u, v, weights);
    return *cost + penalty < bound;
  }
  float sum = 0;
  for (int j = 0; j < ctx.num_views; ++j) {
    if (!(weights[j] > 0)) continue;
    sum += weights[j] * ViewCost(ctx, ps, j, plane, u, v);
    if (!(sum / sum_w + penalty < bound)) return false;
  }
  *cost = sum / sum_w;
  return true;
}

DVP_HD float RandomDepth(const KernelParams& p, Rng* rng) {
  // Uniform in inverse depth: uniform steps along the epipolar line.
  const float inv_min = 1.0f / p.depth_max, inv_max = 1.0f / p.depth_min;
  return 1.0f / (inv_min + (inv_max - inv_min) * rng->Uniform());
}

DVP_HD bool InDepthRange(const KernelParams& p, float d) {
  return d >= p.depth_min && d <= p.depth_max;
}

// Offset of sample k of adaptive-checkerboard region r (0..7), in the frame
// of the region's direction: regions 0-3 are V-shapes close to p (5
// samples), regions 4-7 long strips 5..23 px away (10 samples). Every offset
// has odd |dx| + |dy|, i.e. lies on the other checkerboard colour.
DVP_HD int RegionSamples(int r) { return r < 4 ? 5 : 10; }
DVP_HD void RegionOffset(int r, int k, int* dx, int* dy) {
  int along, side;
  if (r < 4) {
    along = 1 + (k + 1) / 2;
    side = k == 0 ? 0 : ((k % 2 == 1) ? -((k + 1) / 2) : k / 2);
  } else {
    along = 5 + 2 * k;
    side = 0;
  }
  switch (r % 4) {
    case 0: *dx = side; *dy = -along; break;   // up
    case 1: *dx = -side; *dy = along; break;   // down
    case 2: *dx = -along; *dy = side; break;   // left
    default: *dx = along; *dy = -side; break;  // right
  }
}

// The neighbour plane of lowest cost in each region, moved to p along its
// own plane. With normal aggregation, only planes whose normal faces every
// view that sees p (the pixel's visibility mask) compete.
DVP_HD int PropagationCandidates(const PassContext& ctx, int x, int y, Plane* out) {
  const float u = static_cast<float>(x), v = static_cast<float>(y);
  const Vec3 ray = PixelRay(ctx.K, u, v);
  const uint32_t mask = ctx.params.normal_aggregation_propagation
                            ? ctx.state.view_masks[PixelIndex(ctx, x, y)]
                            : 0u;
  int num = 0;
  for (int r = 0; r < kNumPropagationCandidates; ++r) {
    Plane best_plane;
    float best_cost = 1e30f;
    bool found = false;
    for (int k = 0; k < RegionSamples(r); ++k) {
      int dx, dy;
      RegionOffset(r, k, &dx, &dy);
      const int nx = x + dx, ny = y + dy;
      if (!InImage(ctx, nx, ny)) continue;
      const PixelOffset n = PixelIndex(ctx, nx, ny);
      if (!(ctx.state.costs[n] < best_cost)) continue;
      Plane plane = ctx.state.planes[n];
      const float d = DepthOnPlane(ctx.K, plane, static_cast<float>(nx), static_cast<float>(ny), u, v);
      if (InDepthRange(ctx.params, d)) plane.depth = d;
      if (Dot(plane.n, ray) >= 0) continue;
      if (mask != 0 && !NormalFacesViews(ctx, plane.n, plane.depth * ray, mask)) continue;
      best_cost = ctx.state.costs[n];
      best_plane = plane;
      found = true;
    }
    if (found) out[num++] = best_plane;
  }
  return num;
}

// Visibility map restoration: a view that view selection judged invisible
// (w_ij = 0) is visible after all when p, projected into source j with its
// depth and back with the source's depth there, returns within epsilon
// pixels. It then gets ThresholdMatchWeight (view_selection.h).
DVP_HD bool RestoresView(const PassContext& ctx, int x, int y, float depth, int j) {
  const SourceView& view = ctx.views[j];
  if (view.depth.data == nullptr) return false;
  float src_depth, projected_depth;
  const float err = ReprojectionError(ctx.K, view.K, view.src_from_ref, view.ref_from_src,
                                      view.depth, static_cast<float>(x), static_cast<float>(y),
                                      depth, &src_depth, &projected_depth);
  return err >= 0 && err <= ctx.params.restoration_max_error;
}

// Initial cost of the current (random or given) plane: mean over the best
// half of the views, since no view selection exists yet.
DVP_HD void InitPixel(const PassContext& ctx, int x, int y, bool random_init) {
  const PixelOffset idx = PixelIndex(ctx, x, y);
  const KernelParams& p = ctx.params;
  const float u = static_cast<float>(x), v = static_cast<float>(y);
  const Vec3 ray = PixelRay(ctx.K, u, v);
  Plane plane = ctx.state.planes[idx];
  Rng rng = PixelRng(ctx, x, y, RngStream::kInit);
  if (random_init || !InDepthRange(p, plane.depth) || Dot(plane.n, ray) >= 0) {
    if (!random_init && plane.depth > 0 && Dot(plane.n, ray) >= 0) {
      plane.n = RandomFacingNormal(&rng, ray);  // keep a given depth
      if (!InDepthRange(p, plane.depth)) plane.depth = RandomDepth(p, &rng);
    } else {
      plane.depth = RandomDepth(p, &rng);
      plane.n = RandomFacingNormal(&rng, ray);
    }
  }
  PatchSet ps;
  GatherPatchSet(ctx, x, y, plane, &ps);
  float costs[kMaxSourceViews];
  ViewCosts(ctx, ps, plane, u, v, costs);
  // Mean of the k lowest costs, k = ceil(N / 2), by repeated selection.
  const int k = (ctx.num_views + 1) / 2;
  uint32_t used = 0;
  float sum = 0;
  for (int i = 0; i < k; ++i) {
    int best = -1;
    for (int j = 0; j < ctx.num_views; ++j) {
      if (((used >> j) & 1u) == 0 && (best < 0 || costs[j] < costs[best])) best = j;
    }
    used |= 1u << best;
    sum += costs[best];
  }
  ctx.state.planes[idx] = plane;
  ctx.state.costs[idx] = k > 0 ? sum / k : kMaxCost;
  ctx.state.view_masks[idx] = used;
}

// The planar prior of pixel idx (depth <= 0: none): its anchor plane when
// as many anchors support it as make a pixel deformable, else its area's
// monocular plane, else an anchor plane of fewer anchors. Few anchors often
// lie along one border of the area, where the plane through them tilts.
DVP_HD Plane PriorPlane(const PassContext& ctx, PixelOffset idx) {
  Plane none;
  none.depth = -1.0f;
  const KernelParams& p = ctx.params;
  if (!(p.planar_prior_weight > 0) || ctx.state.reliable[idx]) return none;
  const bool anchored = p.use_anchors && ctx.state.anchor_planes[idx].depth > 0;
  if (anchored && ctx.state.num_anchors[idx] >= p.min_anchors) return ctx.state.anchor_planes[idx];
  if (ctx.state.area_planes != nullptr && ctx.state.area_planes[idx].depth > 0) {
    return ctx.state.area_planes[idx];
  }
  return anchored ? ctx.state.anchor_planes[idx] : none;
}

// What a hypothesis pays for leaving the prior plane (0 without a prior).
DVP_HD float PriorPenalty(const KernelParams& p, const Plane& prior, const Plane& h) {
  if (!(prior.depth > 0)) return 0.0f;
  const float ed = (h.depth - prior.depth) / (prior.depth * p.planar_prior_depth_sigma);
  const float cos_angle = Dot(h.n, prior.n);
  // 2 (1 - cos) is the squared angle for small angles.
  const float en2 = 2.0f * (1.0f - cos_angle) /
                    (p.planar_prior_normal_sigma * p.planar_prior_normal_sigma);
  return p.planar_prior_weight * (1.0f - expf(-0.5f * (ed * ed + en2)));
}

// The hypotheses of one update: the current plane, the propagation
// candidates [*first, *last), the anchor plane and the area's prior plane.
DVP_HD int GatherHypotheses(const PassContext& ctx, int x, int y, const Plane& prior, Plane* hyps,
                            int* first, int* last) {
  const PixelOffset idx = PixelIndex(ctx, x, y);
  const KernelParams& p = ctx.params;
  int num_hyps = 0;
  hyps[num_hyps++] = ctx.state.planes[idx];
  *first = num_hyps;
  num_hyps += PropagationCandidates(ctx, x, y, hyps + num_hyps);
  *last = num_hyps;
  if (p.use_anchors && ctx.state.anchor_planes[idx].depth > 0) {
    hyps[num_hyps++] = ctx.state.anchor_planes[idx];
  }
  if (prior.depth > 0 && ctx.state.area_planes != nullptr &&
      ctx.state.area_planes[idx].depth > 0 && InDepthRange(p, ctx.state.area_planes[idx].depth)) {
    hyps[num_hyps++] = ctx.state.area_planes[idx];
  }
  return num_hyps;
}

// The best plane of an update so far: its photometric cost, and its score
// (cost plus the prior's penalty), which hypotheses compete on.
struct BestPlane {
  Plane plane;
  float cost = 0;
  float score = 0;
};

// Refinement: random and perturbed depths and normals around the best.
// With the geometry prior, normals stay in the visible hemisphere and the
// perturbed depth comes from the epipolar depth intervals instead of a
// fixed ratio.
DVP_HD void RefineBest(const PassContext& ctx, const PatchSet& ps, int x, int y, uint32_t mask,
                       const float* weights, const Plane& prior, Rng* rng, BestPlane* best) {
  const KernelParams& p = ctx.params;
  const float u = static_cast<float>(x), v = static_cast<float>(y);
  const Vec3 ray = PixelRay(ctx.K, u, v);
  const Plane plane = best->plane;
  const float angle = p.normal_perturbation / static_cast<float>(1 << (p.iteration < 8 ? p.iteration : 8));
  const float rand_depth = RandomDepth(p, rng);
  const Vec3 X = plane.depth * ray;
  const bool constrain_normals = p.normal_aggregation_refinement;
  const Vec3 rand_normal =
      constrain_normals ? SampleVisibleNormal(ctx, rng, X, mask) : RandomFacingNormal(rng, ray);
  float pert_depth = plane.depth * (1.0f + p.depth_perturbation * (2.0f * rng->Uniform() - 1.0f));
  DepthIntervals intervals;
  if (p.epipolar_depth_intervals &&
      EpipolarDepthIntervals(ctx, u, v, plane.depth, mask, p.interval_alpha, p.interval_beta,
                             p.interval_mu, &intervals)) {
    const float t = rng->Uniform();
    pert_depth = rng->Uniform() < 0.5f
                     ? intervals.left_min + t * (intervals.left_max - intervals.left_min)
                     : intervals.right_min + t * (intervals.right_max - intervals.right_min);
  }
  if (!InDepthRange(p, pert_depth)) pert_depth = plane.depth;
  Vec3 pert_normal = PerturbNormal(rng, plane.n, angle, ray);
  if (constrain_normals && !NormalFacesViews(ctx, pert_normal, X, mask)) {
    pert_normal = NormalFacesViews(ctx, plane.n, X, mask) ? plane.n
                                                          : SampleVisibleNormal(ctx, rng, X, mask);
  }
  Plane refined[6];
  refined[0].depth = rand_depth;  refined[0].n = plane.n;
  refined[1].depth = plane.depth; refined[1].n = rand_normal;
  refined[2].depth = rand_depth;  refined[2].n = rand_normal;
  refined[3].depth = pert_depth;  refined[3].n = plane.n;
  refined[4].depth = plane.depth; refined[4].n = pert_normal;
  refined[5].depth = pert_depth;  refined[5].n = pert_normal;
  for (int h = 0; h < 6; ++h) {
    const float penalty = PriorPenalty(p, prior, refined[h]);
    float cost;
    if (ScoreBelow(ctx, ps, refined[h], u, v, weights, penalty, best->score, &cost)) {
      best->score = cost + penalty;
      best->cost = cost;
      best->plane = refined[h];
    }
  }
}

// Propagation, view selection and refinement of one pixel.
DVP_HD void UpdatePixel(const PassContext& ctx, int x, int y) {
  const PixelOffset idx = PixelIndex(ctx, x, y);
  const KernelParams& p = ctx.params;
  const float u = static_cast<float>(x), v = static_cast<float>(y);
  Rng rng = PixelRng(ctx, x, y, RngStream::kUpdate);

  PatchSet ps;
  GatherPatchSet(ctx, x, y, ctx.state.planes[idx], &ps);
  const Plane prior = PriorPlane(ctx, idx);
  Plane hyps[kMaxHypotheses];
  int first_candidate, last_candidate;
  const int num_hyps = GatherHypotheses(ctx, x, y, prior, hyps, &first_candidate, &last_candidate);

  // Views one at a time: every hypothesis's cost in view j, then view j's
  // weight (ViewAggregation says why no cost matrix is kept).
  ViewAggregation selection;
  selection.Begin(num_hyps, first_candidate, last_candidate);
  const uint32_t prev_mask = ctx.state.view_masks[idx];
  const float restored_weight = ThresholdMatchWeight(p);
  for (int j = 0; j < ctx.num_views; ++j) {
    float view_costs[kMaxHypotheses];
    for (int h = 0; h < num_hyps; ++h) {
      view_costs[h] = RoundCost(ViewCost(ctx, ps, j, hyps[h], u, v));
    }
    const float w = SelectionWeight(view_costs, selection.first, selection.last, j, prev_mask, p);
    const bool restored =
        !(w > 0) && p.visibility_restoration && RestoresView(ctx, x, y, hyps[0].depth, j);
    selection.AddView(j, view_costs, w, restored ? restored_weight : 0.0f);
  }
  selection.Finish();

  // Hypotheses compete on cost plus the prior's penalty; the pixel keeps
  // its photometric cost (the filter and the anchor search read it).
  BestPlane best;
  best.plane = hyps[0];
  best.cost = selection.Cost(0);
  best.score = best.cost + PriorPenalty(p, prior, hyps[0]);
  for (int h = 1; h < num_hyps; ++h) {
    const float cost = selection.Cost(h);
    const float score = cost + PriorPenalty(p, prior, hyps[h]);
    if (score < best.score) {
      best = BestPlane{hyps[h], cost, score};
    }
  }
  RefineBest(ctx, ps, x, y, selection.mask, selection.weights, prior, &rng, &best);

  ctx.state.planes[idx] = best.plane;
  ctx.state.costs[idx] = best.cost;
  ctx.state.view_masks[idx] = selection.mask;
}

// Final filter: the depth of pixel (x, y) to write, 0 where it is rejected
// (cost too high, or in geometric passes, too few consistent source views).
DVP_HD float FilteredDepth(const PassContext& ctx, int x, int y) {
  const PixelOffset idx = PixelIndex(ctx, x, y);
  const KernelParams& p = ctx.params;
  const Plane plane = ctx.state.planes[idx];
  if (!(plane.depth > 0) || ctx.state.costs[idx] > p.filter_max_cost) return 0.0f;
  if (!p.geometric || p.filter_min_num_consistent <= 0) return plane.depth;
  int consistent = 0, with_depth = 0;
  for (int j = 0; j < ctx.num_views; ++j) {
    const SourceView& view = ctx.views[j];
    if (view.depth.data == nullptr) continue;
    ++with_depth;
    float src_depth, projected_depth;
    const float err = ReprojectionError(ctx.K, view.K, view.src_from_ref, view.ref_from_src,
                                        view.depth, static_cast<float>(x), static_cast<float>(y),
                                        plane.depth, &src_depth, &projected_depth);
    if (err >= 0 && err <= p.filter_geom_consistency_max_error &&
        fabsf(projected_depth - src_depth) <= p.filter_max_rel_depth_diff * src_depth) {
      ++consistent;
    }
  }
  if (with_depth == 0) return plane.depth;
  return consistent >= p.filter_min_num_consistent ? plane.depth : 0.0f;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
