// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Multi-view selection weights w_ij(p) in the style of ACMMP: a source view
// counts for pixel p when enough of the propagated hypotheses match well in
// it and few match badly. The weights double as per-view visibility maps
// (bit j of a pixel's view mask is w_ij(p) > 0).
#pragma once

#include <cstdint>

#include "colmap/mvs/dvp/kernel/matching_cost.h"
#include "colmap/mvs/dvp/kernel/pass_context.h"

namespace colmap {
namespace mvs {
namespace dvp {

// Costs of up to this many hypotheses are kept for one pixel update.
// The current plane, the propagation candidates, the anchor plane and the
// area's prior plane.
constexpr int kMaxHypotheses = 1 + kNumPropagationCandidates + 2;

// Costs are compared at a step of 1/8192, far below any cost difference
// that view selection or the hypothesis choice acts on. The step was
// introduced with a 16-bit cost matrix; the matrix is gone (ViewAggregation),
// the rounding stays so that the maps measured in benchmark/RESULTS.md are
// the ones this kernel computes.
constexpr float kCostScale = 8192.0f;
DVP_HD float RoundCost(float cost) {
  const float s = cost * kCostScale + 0.5f;
  const float q = s <= 0.0f ? 0.0f : (s >= 65535.0f ? 65535.0f : floorf(s));
  return q / kCostScale;
}

DVP_HD float GoodCostThreshold(const KernelParams& p) {
  const float t = static_cast<float>(p.iteration);
  return p.good_cost_base * expf(-t * t / 90.0f);
}

// The weight of a view that matches exactly at the good-cost threshold: a
// view with too few good candidates but few bad ones gets it, and so does a
// view that visibility restoration gives back.
DVP_HD float ThresholdMatchWeight(const KernelParams& p) {
  const float good = GoodCostThreshold(p);
  return expf(-good * good / 0.32f);
}

// Selection weight of source view j from its costs of the hypotheses
// [first, last) (the propagated candidates). `prev_mask` is the pixel's view
// mask of the last update: views selected before keep a 9:1 advantage,
// which damps flickering selections.
DVP_HD float SelectionWeight(const float* view_costs, int first, int last, int j,
                             uint32_t prev_mask, const KernelParams& p) {
  const float good = GoodCostThreshold(p);
  int num_good = 0, num_bad = 0;
  float sum_good = 0;
  for (int h = first; h < last; ++h) {
    const float c = view_costs[h];
    if (c < good) {
      ++num_good;
      sum_good += expf(-c * c / 0.18f);
    } else if (c > p.bad_cost) {
      ++num_bad;
    }
  }
  float w = 0;
  if (num_good > 2 && num_bad < 3) {
    w = sum_good / num_good;
  } else if (num_bad < 3) {
    w = ThresholdMatchWeight(p);
  }
  if (prev_mask != 0) w *= ((prev_mask >> j) & 1u) ? 0.9f : 0.1f;
  return w;
}

// Multi-view selection and the weighted mean cost of every hypothesis, fed
// one source view at a time. No hypotheses x views cost matrix is kept: it
// was the largest array of the update kernel's stack frame, which the GPU
// reserves for every thread it could hold resident (matching_cost.h).
//
// A view's weight is its selection weight, or, where that is 0, the weight
// visibility restoration gives it. When no view has a positive selection
// weight (a pixel seen badly everywhere), the view in which a candidate
// matches best gets weight 1, so the pixel still moves.
struct ViewAggregation {
  int num_hyps = 0;
  int first = 0, last = 1;  // the candidates view selection reads
  float sum[kMaxHypotheses];
  float sum_w = 0;
  bool any_selected = false;
  float weights[kMaxSourceViews];
  uint32_t mask = 0;
  // The fallback view so far: the view whose candidate cost is lowest, and
  // its costs of every hypothesis.
  int best_view = -1;
  float best_view_cost = 1e30f;
  float best_view_costs[kMaxHypotheses];

  DVP_HD void Begin(int num_hypotheses, int first_candidate, int last_candidate) {
    num_hyps = num_hypotheses;
    first = first_candidate < last_candidate ? first_candidate : 0;
    last = first_candidate < last_candidate ? last_candidate : 1;
    for (int h = 0; h < num_hyps; ++h) sum[h] = 0;
  }

  // View j's costs of every hypothesis, its selection weight, and the
  // weight restoration would give it (0: not restored).
  DVP_HD void AddView(int j, const float* view_costs, float selection_weight,
                      float restored_weight) {
    any_selected = any_selected || selection_weight > 0;
    const float w = selection_weight > 0 ? selection_weight : restored_weight;
    weights[j] = w;
    if (w > 0) {
      mask |= 1u << j;
      for (int h = 0; h < num_hyps; ++h) sum[h] += w * view_costs[h];
      sum_w += w;
    }
    for (int h = first; h < last; ++h) {
      if (view_costs[h] < best_view_cost) {
        best_view_cost = view_costs[h];
        best_view = j;
        for (int k = 0; k < num_hyps; ++k) best_view_costs[k] = view_costs[k];
      }
    }
  }

  // Applies the fallback once every view was added.
  DVP_HD void Finish() {
    if (any_selected || best_view < 0) return;
    const float extra = 1.0f - weights[best_view];
    for (int h = 0; h < num_hyps; ++h) sum[h] += extra * best_view_costs[h];
    sum_w += extra;
    weights[best_view] = 1.0f;
    mask |= 1u << best_view;
  }

  // Weighted mean of hypothesis h's per-view costs.
  DVP_HD float Cost(int h) const { return sum_w > 0 ? sum[h] / sum_w : kMaxCost; }
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
