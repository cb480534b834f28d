// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/view_selection.h"

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

TEST(SelectViews, WeighsGoodViewsAndDropsOccludedOnes) {
  CostMatrix costs;
  // View 0 matches well, view 1 is mediocre, view 2 is occluded (bad costs).
  for (int h = 0; h < 9; ++h) {
    costs.Set(h, 0, 0.1f + 0.01f * h);
    costs.Set(h, 1, 0.9f);
    costs.Set(h, 2, 1.5f);
  }
  KernelParams p;
  float w[kMaxSourceViews];
  uint32_t mask;
  SelectViews(costs, 1, 9, 3, 0u, p, w, &mask);
  EXPECT_GT(w[0], w[1]);
  EXPECT_GT(w[1], 0.0f);
  EXPECT_EQ(w[2], 0.0f);
  EXPECT_EQ(mask, 0b011u);
  // The aggregated cost follows the good view.
  EXPECT_LT(AggregateCost(costs, 1, w, 3), 0.5f);
}

TEST(SelectViews, FallsBackToTheBestViewWhenNoneQualifies) {
  CostMatrix costs;
  for (int h = 0; h < 9; ++h) {
    costs.Set(h, 0, 1.6f);
    costs.Set(h, 1, 1.3f);
  }
  KernelParams p;
  float w[kMaxSourceViews];
  uint32_t mask;
  SelectViews(costs, 1, 9, 2, 0u, p, w, &mask);
  EXPECT_EQ(mask, 0b10u);
  EXPECT_EQ(w[0], 0.0f);
  EXPECT_GT(w[1], 0.0f);
}

TEST(CostMatrix, StoresCostsToWithinHalfAStepAndSaturates) {
  CostMatrix costs;
  const float step = 1.0f / CostMatrix::kScale;
  for (float c : {0.0f, 0.123456f, 0.8f, 1.999f, 2.6f}) {
    costs.Set(0, 0, c);
    EXPECT_NEAR(costs.Get(0, 0), c, 0.5f * step + 1e-7f) << c;
  }
  costs.Set(0, 1, -1.0f);
  EXPECT_EQ(costs.Get(0, 1), 0.0f);
  costs.Set(0, 2, 1e6f);
  EXPECT_NEAR(costs.Get(0, 2), 65535.0f * step, 1e-6f);
  // Two costs one step apart stay ordered.
  costs.Set(1, 0, 0.5f);
  costs.Set(1, 1, 0.5f + step);
  EXPECT_LT(costs.Get(1, 0), costs.Get(1, 1));
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
