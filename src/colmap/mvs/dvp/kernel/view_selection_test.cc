// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/view_selection.h"

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Nine hypotheses: 0 the current plane, 1..8 the propagated candidates.
constexpr int kHyps = 9;

TEST(SelectionWeight, WeighsGoodViewsAndDropsOccludedOnes) {
  float good[kHyps], mediocre[kHyps], occluded[kHyps];
  for (int h = 0; h < kHyps; ++h) {
    good[h] = 0.1f + 0.01f * h;
    mediocre[h] = 0.9f;
    occluded[h] = 1.5f;
  }
  KernelParams p;
  const float w0 = SelectionWeight(good, 1, kHyps, 0, 0u, p);
  const float w1 = SelectionWeight(mediocre, 1, kHyps, 1, 0u, p);
  EXPECT_GT(w0, w1);
  EXPECT_GT(w1, 0.0f);
  EXPECT_EQ(SelectionWeight(occluded, 1, kHyps, 2, 0u, p), 0.0f);
  // A view selected at the last update keeps a 9:1 advantage.
  EXPECT_FLOAT_EQ(SelectionWeight(good, 1, kHyps, 0, 0b01u, p), 0.9f * w0);
  EXPECT_FLOAT_EQ(SelectionWeight(good, 1, kHyps, 0, 0b10u, p), 0.1f * w0);
}

TEST(ViewAggregation, TheMeanCostFollowsTheGoodView) {
  KernelParams p;
  float costs[3][kHyps];
  for (int h = 0; h < kHyps; ++h) {
    costs[0][h] = 0.1f + 0.01f * h;
    costs[1][h] = 0.9f;
    costs[2][h] = 1.5f;
  }
  ViewAggregation selection;
  selection.Begin(kHyps, 1, kHyps);
  for (int j = 0; j < 3; ++j) {
    selection.AddView(j, costs[j], SelectionWeight(costs[j], 1, kHyps, j, 0u, p), 0.0f);
  }
  selection.Finish();
  EXPECT_EQ(selection.mask, 0b011u);
  EXPECT_EQ(selection.weights[2], 0.0f);
  EXPECT_LT(selection.Cost(1), 0.5f);
}

TEST(ViewAggregation, FallsBackToTheBestViewWhenNoneQualifies) {
  KernelParams p;
  float costs[2][kHyps];
  for (int h = 0; h < kHyps; ++h) {
    costs[0][h] = 1.6f;
    costs[1][h] = 1.3f;
  }
  ViewAggregation selection;
  selection.Begin(kHyps, 1, kHyps);
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(SelectionWeight(costs[j], 1, kHyps, j, 0u, p), 0.0f);
    selection.AddView(j, costs[j], 0.0f, 0.0f);
  }
  selection.Finish();
  EXPECT_EQ(selection.mask, 0b10u);
  EXPECT_EQ(selection.weights[0], 0.0f);
  EXPECT_EQ(selection.weights[1], 1.0f);
  EXPECT_FLOAT_EQ(selection.Cost(4), 1.3f);
}

// The streamed aggregation against the plain definition over a full cost
// matrix: weights first (selection, else restoration; the fallback view
// gets 1), then each hypothesis's weighted mean.
TEST(ViewAggregation, EqualsTheWeightedMeanOverAFullCostMatrix) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<float> cost(0.0f, 2.0f);
  KernelParams p;
  const float restored_weight = ThresholdMatchWeight(p);
  int fallbacks = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int num_views = 1 + trial % kMaxSourceViews;
    const int num_hyps = 3 + trial % (kMaxHypotheses - 2);
    // Some trials are bad everywhere, so that the fallback runs.
    const float offset = trial % 3 == 0 ? 1.25f : 0.0f;
    std::vector<std::vector<float>> c(num_views, std::vector<float>(num_hyps));
    std::vector<float> w(num_views), r(num_views);
    bool any = false;
    for (int j = 0; j < num_views; ++j) {
      for (float& x : c[j]) x = RoundCost(std::min(2.0f, offset + cost(gen)));
      w[j] = SelectionWeight(c[j].data(), 1, num_hyps, j, 0u, p);
      r[j] = (j + trial) % 4 == 0 ? restored_weight : 0.0f;
      any = any || w[j] > 0;
    }
    ViewAggregation selection;
    selection.Begin(num_hyps, 1, num_hyps);
    for (int j = 0; j < num_views; ++j) selection.AddView(j, c[j].data(), w[j], r[j]);
    selection.Finish();

    std::vector<float> weight(num_views);
    for (int j = 0; j < num_views; ++j) weight[j] = w[j] > 0 ? w[j] : r[j];
    if (!any) {
      ++fallbacks;
      int best = 0;
      float best_cost = 1e30f;
      for (int j = 0; j < num_views; ++j) {
        const float lowest = *std::min_element(c[j].begin() + 1, c[j].end());
        if (lowest < best_cost) {
          best_cost = lowest;
          best = j;
        }
      }
      weight[best] = 1.0f;
    }
    for (int j = 0; j < num_views; ++j) {
      ASSERT_EQ(selection.weights[j], weight[j]) << trial << " view " << j;
      ASSERT_EQ((selection.mask >> j) & 1u, weight[j] > 0 ? 1u : 0u);
    }
    for (int h = 0; h < num_hyps; ++h) {
      double sum = 0, sum_w = 0;
      for (int j = 0; j < num_views; ++j) {
        sum += weight[j] * c[j][h];
        sum_w += weight[j];
      }
      ASSERT_NEAR(selection.Cost(h), sum / sum_w, 1e-5) << trial << " hypothesis " << h;
    }
  }
  EXPECT_GT(fallbacks, 20);
}

TEST(RoundCost, RoundsToWithinHalfAStepAndSaturates) {
  const float step = 1.0f / kCostScale;
  for (float c : {0.0f, 0.123456f, 0.8f, 1.999f, 2.6f}) {
    EXPECT_NEAR(RoundCost(c), c, 0.5f * step + 1e-7f) << c;
  }
  EXPECT_EQ(RoundCost(-1.0f), 0.0f);
  EXPECT_NEAR(RoundCost(1e6f), 65535.0f * step, 1e-6f);
  // Two costs one step apart stay ordered.
  EXPECT_LT(RoundCost(0.5f), RoundCost(0.5f + step));
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
