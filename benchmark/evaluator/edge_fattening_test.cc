// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "edge_fattening.h"

#include <cmath>

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_eval {
namespace {

// 20 x 10: a board at 1 m on columns 0-9, a wall at 2 m on columns 10-19.
FloatMap BoardBeforeWall() {
  FloatMap gt(20, 10, 1);
  for (int row = 0; row < 10; ++row) {
    for (int col = 0; col < 20; ++col) gt.Set(row, col, col < 10 ? 1.0f : 2.0f);
  }
  return gt;
}

TEST(EdgeFattening, CountsTheWallPixelsThatTookTheBoardsDepth) {
  const FloatMap gt = BoardBeforeWall();
  FloatMap estimate = gt;
  // The first two wall columns took the board's depth, the third is empty,
  // the fourth is right.
  for (int row = 0; row < 10; ++row) {
    estimate.Set(row, 10, 1.0f);
    estimate.Set(row, 11, 1.1f);
    estimate.Set(row, 12, 0.0f);
  }
  EdgeFatteningOptions options;
  options.radius = 4;
  const EdgeFattening result = ComputeEdgeFattening(gt, &estimate, options);
  EXPECT_EQ(result.num_band_pixels, 40u);  // wall columns 10-13; the board is in front
  EXPECT_EQ(result.num_estimated, 30u);
  EXPECT_EQ(result.num_fattened, 20u);
  EXPECT_NEAR(result.FattenedPercent(), 100.0 * 20 / 30, 1e-9);
}

TEST(EdgeFattening, NoJumpNoBandAndNoEstimateNoPercent) {
  FloatMap flat(8, 8, 1);
  flat.Fill(2.0f);
  EXPECT_EQ(ComputeEdgeFattening(flat, &flat, EdgeFatteningOptions()).num_band_pixels, 0u);
  const EdgeFattening none = ComputeEdgeFattening(BoardBeforeWall(), nullptr,
                                                  EdgeFatteningOptions());
  EXPECT_GT(none.num_band_pixels, 0u);
  EXPECT_TRUE(std::isnan(none.FattenedPercent()));
  EdgeFatteningOptions bad;
  bad.min_jump = 1.5;
  EXPECT_ANY_THROW(ComputeEdgeFattening(flat, &flat, bad));
}

}  // namespace
}  // namespace dvp_eval
}  // namespace colmap
