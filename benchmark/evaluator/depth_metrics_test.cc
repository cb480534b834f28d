// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "depth_metrics.h"

#include <cmath>

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_eval {
namespace {

FloatMap Constant(const int width, const int height, const float value) {
  FloatMap map(width, height, 1);
  map.Fill(value);
  return map;
}

// GT 2 m everywhere on 10 x 10. Rows 0-2 exact, 3-4 off by 5 cm, row 5 no
// estimate, rows 6-9 off by 50 cm. Rows 3-5 are textureless.
struct KnownPair {
  FloatMap gt = Constant(10, 10, 2.0f);
  FloatMap estimate = Constant(10, 10, 2.0f);
  ByteMap textureless = ByteMap(10, 10, 1);

  KnownPair() {
    for (int row = 0; row < 10; ++row) {
      for (int col = 0; col < 10; ++col) {
        float depth = 2.0f;
        if (row == 3 || row == 4) depth = 2.05f;
        if (row == 5) depth = 0.0f;
        if (row >= 6) depth = 2.5f;
        estimate.Set(row, col, depth);
        textureless.Set(row, col, row >= 3 && row <= 5 ? 255 : 0);
      }
    }
  }
};

TEST(DepthMetrics, KnownFractions) {
  const KnownPair pair;
  const ViewDepthMetrics metrics = ComputeViewDepthMetrics(
      "v", pair.gt, &pair.estimate, &pair.textureless, nullptr, nullptr,
      DepthMetricsOptions());
  EXPECT_TRUE(metrics.has_estimate);
  EXPECT_EQ(metrics.num_gt_pixels, 100u);
  EXPECT_EQ(metrics.num_textureless_pixels, 30u);
  EXPECT_DOUBLE_EQ(metrics.coverage, 90.0);
  ASSERT_EQ(metrics.completeness.size(), 2u);
  EXPECT_DOUBLE_EQ(metrics.completeness[0], 30.0);   // 2 cm
  EXPECT_DOUBLE_EQ(metrics.completeness[1], 50.0);   // 10 cm
  EXPECT_NEAR(metrics.accuracy[0], 100.0 * 30 / 90, 1e-9);
  EXPECT_NEAR(metrics.accuracy[1], 100.0 * 50 / 90, 1e-9);
  ASSERT_EQ(metrics.textureless_completeness.size(), 2u);
  EXPECT_DOUBLE_EQ(metrics.textureless_completeness[0], 0.0);
  EXPECT_NEAR(metrics.textureless_completeness[1], 100.0 * 20 / 30, 1e-9);
  EXPECT_NEAR(metrics.mean_absolute_error, (20 * 0.05 + 40 * 0.5) / 90.0,
              1e-6);
  EXPECT_TRUE(std::isnan(metrics.mean_normal_error_deg));
}

TEST(DepthMetrics, InvalidGroundTruthIsNotCounted) {
  KnownPair pair;
  for (int col = 0; col < 10; ++col) pair.gt.Set(9, col, 0.0f);
  const ViewDepthMetrics metrics = ComputeViewDepthMetrics(
      "v", pair.gt, &pair.estimate, nullptr, nullptr, nullptr,
      DepthMetricsOptions());
  EXPECT_EQ(metrics.num_gt_pixels, 90u);
  EXPECT_NEAR(metrics.completeness[0], 100.0 * 30 / 90, 1e-9);
  EXPECT_TRUE(metrics.textureless_completeness.empty());
}

TEST(DepthMetrics, SmallerEstimateIsSampled) {
  // A max_image_size run: 5 x 5 estimate for the 10 x 10 GT; its left two
  // columns are right, the rest are missing.
  const FloatMap gt = Constant(10, 10, 3.0f);
  FloatMap estimate = Constant(5, 5, 0.0f);
  for (int row = 0; row < 5; ++row) {
    estimate.Set(row, 0, 3.0f);
    estimate.Set(row, 1, 3.0f);
  }
  const ViewDepthMetrics metrics = ComputeViewDepthMetrics(
      "v", gt, &estimate, nullptr, nullptr, nullptr, DepthMetricsOptions());
  // GT columns 0..2 sample estimate columns 0..1 (col * 5 / 10, rounded).
  EXPECT_DOUBLE_EQ(metrics.completeness[0], 30.0);
  EXPECT_DOUBLE_EQ(metrics.accuracy[0], 100.0);
}

TEST(DepthMetrics, MissingEstimateIsAllMisses) {
  const KnownPair pair;
  const ViewDepthMetrics missing = ComputeViewDepthMetrics(
      "m", pair.gt, nullptr, &pair.textureless, nullptr, nullptr,
      DepthMetricsOptions());
  EXPECT_FALSE(missing.has_estimate);
  EXPECT_DOUBLE_EQ(missing.coverage, 0.0);
  EXPECT_DOUBLE_EQ(missing.completeness[1], 0.0);
  EXPECT_DOUBLE_EQ(missing.textureless_completeness[1], 0.0);

  const ViewDepthMetrics present = ComputeViewDepthMetrics(
      "p", pair.gt, &pair.estimate, &pair.textureless, nullptr, nullptr,
      DepthMetricsOptions());
  const ViewDepthMetrics mean = AverageDepthMetrics({present, missing}, 2);
  EXPECT_DOUBLE_EQ(mean.completeness[1], 25.0);
  EXPECT_DOUBLE_EQ(mean.coverage, 45.0);
  // Accuracy is over views that have estimates.
  EXPECT_NEAR(mean.accuracy[1], 100.0 * 50 / 90, 1e-9);
  EXPECT_NEAR(mean.textureless_completeness[1], 100.0 * 10 / 30, 1e-9);
  EXPECT_FALSE(mean.has_estimate);
}

TEST(DepthMetrics, NormalAngle) {
  const FloatMap gt = Constant(4, 4, 1.0f);
  FloatMap gt_normals(4, 4, 3);
  FloatMap normals(4, 4, 3);
  const double angle = 10.0 * M_PI / 180.0;
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      gt_normals.Set(row, col, 2, -1.0f);
      normals.Set(row, col, 0, static_cast<float>(std::sin(angle)));
      normals.Set(row, col, 2, static_cast<float>(-std::cos(angle)));
    }
  }
  const ViewDepthMetrics metrics = ComputeViewDepthMetrics(
      "n", gt, &gt, nullptr, &gt_normals, &normals, DepthMetricsOptions());
  EXPECT_NEAR(metrics.mean_normal_error_deg, 10.0, 1e-3);
  EXPECT_DOUBLE_EQ(metrics.completeness[0], 100.0);
}

TEST(DepthMetrics, MaskOfWrongSizeIsAnError) {
  const FloatMap gt = Constant(4, 4, 1.0f);
  const ByteMap mask(3, 4, 1);
  EXPECT_THROW(ComputeViewDepthMetrics("v", gt, &gt, &mask, nullptr, nullptr,
                                       DepthMetricsOptions()),
               std::exception);
}

}  // namespace
}  // namespace dvp_eval
}  // namespace colmap
