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

// Per-view costs of every hypothesis, in fixed point: 16 bits per entry
// halve the largest array of the update kernel's stack frame (see
// matching_cost.h for why the frame size is GPU memory). Costs lie in
// [0, kMaxCost] plus the geometric term; the step of 1/8192 is far below
// any cost difference view selection or the hypothesis choice acts on.
struct CostMatrix {
  static constexpr float kScale = 8192.0f;
  uint16_t q[kMaxHypotheses][kMaxSourceViews];

  DVP_HD void Set(int h, int j, float cost) {
    const float s = cost * kScale + 0.5f;
    q[h][j] = s <= 0.0f ? 0 : (s >= 65535.0f ? 65535 : static_cast<uint16_t>(s));
  }
  DVP_HD float Get(int h, int j) const { return static_cast<float>(q[h][j]) / kScale; }
};

DVP_HD float GoodCostThreshold(const KernelParams& p) {
  const float t = static_cast<float>(p.iteration);
  return p.good_cost_base * expf(-t * t / 90.0f);
}

// Weights from the costs of hypotheses [first, last) (the propagated
// candidates). `prev_mask` is the pixel's view mask of the last update: views
// selected before keep a 9:1 advantage, which damps flickering selections.
DVP_HD void SelectViews(const CostMatrix& costs, int first, int last, int num_views,
                        uint32_t prev_mask, const KernelParams& p, float* weights,
                        uint32_t* mask) {
  const float good = GoodCostThreshold(p);
  const float bad = p.bad_cost;
  float total = 0;
  *mask = 0;
  for (int j = 0; j < num_views; ++j) {
    int num_good = 0, num_bad = 0;
    float sum_good = 0;
    for (int h = first; h < last; ++h) {
      const float c = costs.Get(h, j);
      if (c < good) {
        ++num_good;
        sum_good += expf(-c * c / 0.18f);
      } else if (c > bad) {
        ++num_bad;
      }
    }
    float w = 0;
    if (num_good > 2 && num_bad < 3) {
      w = sum_good / num_good;
    } else if (num_bad < 3) {
      w = expf(-good * good / 0.32f);
    }
    if (prev_mask != 0) w *= ((prev_mask >> j) & 1u) ? 0.9f : 0.1f;
    weights[j] = w;
    total += w;
    if (w > 0) *mask |= 1u << j;
  }
  if (total > 0) return;
  // No view qualifies (a pixel seen badly everywhere): fall back to the view
  // in which the best hypothesis matches best, so the pixel still moves.
  int best_view = 0;
  float best_cost = 1e30f;
  for (int j = 0; j < num_views; ++j) {
    for (int h = first < last ? first : 0; h < (first < last ? last : 1); ++h) {
      if (costs.Get(h, j) < best_cost) {
        best_cost = costs.Get(h, j);
        best_view = j;
      }
    }
  }
  weights[best_view] = 1.0f;
  *mask = 1u << best_view;
}

// Weighted mean of hypothesis h's per-view costs.
DVP_HD float AggregateCost(const CostMatrix& costs, int h, const float* weights, int num_views) {
  float sum = 0, sum_w = 0;
  for (int j = 0; j < num_views; ++j) {
    sum += weights[j] * costs.Get(h, j);
    sum_w += weights[j];
  }
  return sum_w > 0 ? sum / sum_w : kMaxCost;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
