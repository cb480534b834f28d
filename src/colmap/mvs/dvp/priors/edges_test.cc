// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/edges.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

TEST(Edges, RobertsRespondsToAStepAndNotToAFlatImage) {
  Grid<float> gray(10, 6, 50.0f);
  EXPECT_EQ(RobertsMagnitude(gray)(5, 3), 0.0f);
  for (int y = 0; y < 6; ++y) {
    for (int x = 5; x < 10; ++x) gray(x, y) = 150.0f;
  }
  const Grid<float> magnitude = RobertsMagnitude(gray);
  // Pixel 4 sees both diagonals cross the step: sqrt(100^2 + 100^2).
  EXPECT_NEAR(magnitude(4, 2), 100.0f * std::sqrt(2.0f), 1e-3);
  EXPECT_EQ(magnitude(2, 2), 0.0f);
  EXPECT_EQ(magnitude(7, 2), 0.0f);
}

TEST(Edges, ThresholdFollowsTheNoise) {
  EdgeOptions options;
  options.min_threshold = 1.0;
  options.noise_factor = 4.0;
  std::mt19937 rng(1);
  for (const float sigma : {2.0f, 8.0f}) {
    std::normal_distribution<float> noise(0, sigma);
    Grid<float> gray(200, 200, 100.0f);
    for (float& v : gray.data) v += noise(rng);
    // Each Roberts component is a difference of two pixels: std sigma*sqrt2.
    const double threshold = EdgeThreshold(RobertsMagnitude(gray), options);
    EXPECT_NEAR(threshold, 4.0 * sigma * std::sqrt(2.0), 0.1 * threshold);
  }
  options.min_threshold = 1000.0;
  EXPECT_EQ(EdgeThreshold(Grid<float>(3, 3, 0.0f), options), 1000.0);
}

TEST(Edges, NoiseIsNotAnEdgeButAContrastStepIs) {
  std::mt19937 rng(2);
  std::normal_distribution<float> noise(0, 2.0f);
  Grid<float> gray(80, 60);
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 80; ++x) gray(x, y) = (x < 40 ? 80.0f : 140.0f) + noise(rng);
  }
  const Grid<uint8_t> edges = DetectEdges(gray, EdgeOptions());
  int on_step = 0, elsewhere = 0;
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 80; ++x) {
      if (!edges(x, y)) continue;
      (std::abs(x - 39.5) <= 3 ? on_step : elsewhere)++;
    }
  }
  EXPECT_GE(on_step, 60 * 2);  // the step is found along its whole length
  EXPECT_LE(elsewhere, 5);     // noise is not
}

TEST(Edges, DispersedRegionsAreFourConnectedComponents) {
  // A cross of edge lines makes four regions; a diagonal line, only
  // 8-connected, still separates.
  Grid<uint8_t> edges(9, 9, 0);
  for (int i = 0; i < 9; ++i) {
    edges(4, i) = 1;
    edges(i, 4) = 1;
  }
  int num = 0;
  const Grid<int32_t> regions = DispersedRegions(edges, &num);
  EXPECT_EQ(num, 4);
  EXPECT_EQ(regions(4, 4), -1);
  EXPECT_NE(regions(0, 0), regions(8, 0));
  EXPECT_NE(regions(0, 0), regions(0, 8));
  EXPECT_EQ(regions(0, 0), regions(3, 3));

  Grid<uint8_t> diagonal(6, 6, 0);
  for (int i = 0; i < 6; ++i) diagonal(i, i) = 1;
  DispersedRegions(diagonal, &num);
  EXPECT_EQ(num, 2);
}

TEST(Edges, ConnectedComponentsSplitEqualLabelsByConnectivity) {
  Grid<int32_t> labels(5, 1);
  labels.data = {0, 0, 1, 0, 0};
  const std::vector<std::vector<int>> parts =
      ConnectedComponents(labels, {0, 1, 2, 3, 4});
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0], (std::vector<int>{0, 1}));
  EXPECT_EQ(parts[1], (std::vector<int>{2}));
  EXPECT_EQ(parts[2], (std::vector<int>{3, 4}));
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
