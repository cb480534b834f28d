// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/region_partition.h"

#include "colmap/mvs/dvp/priors/test_scenes.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Share of pixels whose class agrees with the side of column `split`, up to
// swapping the two classes.
double Agreement(const std::vector<uint8_t>& classes, int split) {
  int same = 0;
  for (size_t i = 0; i < classes.size(); ++i) {
    same += classes[i] == ((static_cast<int>(i) % testing::kWidth) >= split ? 1 : 0);
  }
  const double share = static_cast<double>(same) / classes.size();
  return std::max(share, 1.0 - share);
}

TEST(RegionPartition, ResidualsSeparateADepthStep) {
  Grid<float> w(testing::kWidth, testing::kHeight);
  for (int y = 0; y < testing::kHeight; ++y) {
    for (int x = 0; x < testing::kWidth; ++x) w(x, y) = x < 70 ? 0.5f : 0.6f;
  }
  testing::AddRelativeNoise(&w, 0.001, 1);
  const std::vector<int> pixels = testing::AllPixels();
  const RegionPlane plane = FitRegionPlane(w, pixels, PlaneFitOptions());
  std::vector<uint8_t> classes;
  ASSERT_TRUE(ResidualPartition(pixels, plane, w, PlaneFitOptions(), &classes));
  EXPECT_GT(Agreement(classes, 70), 0.99);
}

TEST(RegionPartition, ResidualsFindNothingOnOnePlane) {
  Grid<float> w(testing::kWidth, testing::kHeight, 0.5f);
  const std::vector<int> pixels = testing::AllPixels();
  const RegionPlane plane = FitRegionPlane(w, pixels, PlaneFitOptions());
  std::vector<uint8_t> classes;
  EXPECT_FALSE(ResidualPartition(pixels, plane, w, PlaneFitOptions(), &classes));
}

TEST(RegionPartition, OrientationSeparatesACreaseOnABentMap) {
  // The corner scene's two walls, bent as a monocular map bends them: a
  // smooth gain of up to 6 % across the image, plus noise.
  testing::CornerScene scene = testing::MakeCornerScene();
  for (int y = 0; y < testing::kHeight; ++y) {
    for (int x = 0; x < testing::kWidth; ++x) {
      const double u = (x + 0.5) / testing::kWidth;
      const double v = (y + 0.5) / testing::kHeight;
      scene.inverse_depth(x, y) *= static_cast<float>(
          1.0 + 0.06 * std::cos(2 * M_PI * (0.8 * u + 0.3 * v) + 0.7));
    }
  }
  testing::AddRelativeNoise(&scene.inverse_depth, 0.002, 2);
  std::vector<uint8_t> classes;
  ASSERT_TRUE(OrientationPartition(testing::AllPixels(), scene.inverse_depth,
                                   scene.intrinsics, &classes));
  EXPECT_GT(Agreement(classes, scene.crease_x), 0.95);
}

TEST(RegionPartition, OrientationFindsNothingOnOnePlane) {
  // All block normals agree: the second cluster stays empty.
  const PinholeIntrinsics intrinsics =
      testing::PriorTestIntrinsics();
  const double a = 25 * M_PI / 180;
  const Grid<float> w = testing::RenderInverseDepth(
      testing::kWidth, testing::kHeight, intrinsics,
      {testing::Plane3D{Eigen::Vector3d(std::sin(a), 0, std::cos(a)), 2.0}},
      [](int, int) { return 0; });
  std::vector<uint8_t> classes;
  EXPECT_FALSE(OrientationPartition(testing::AllPixels(), w, intrinsics, &classes));
}

TEST(RegionPartition, MajorityVoteRemovesScatteredPixels) {
  std::mt19937 rng(3);
  std::bernoulli_distribution flip(0.05);
  std::vector<uint8_t> classes(testing::kWidth * testing::kHeight);
  for (size_t i = 0; i < classes.size(); ++i) {
    const uint8_t side = (static_cast<int>(i) % testing::kWidth) >= 60 ? 1 : 0;
    classes[i] = flip(rng) ? 1 - side : side;
    if (i % 97 == 0) classes[i] = 2;  // unknown
  }
  SmoothPartition(testing::AllPixels(), testing::kWidth, &classes);
  EXPECT_DOUBLE_EQ(Agreement(classes, 60), 1.0);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
