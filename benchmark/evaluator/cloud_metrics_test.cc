// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "cloud_metrics.h"

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_eval {
namespace {

// Samples of the plane z = z0 over [x0, x1) x [0, 1), `spacing` apart.
std::vector<Eigen::Vector3f> Plane(const float x0,
                                   const float x1,
                                   const float spacing,
                                   const float z0 = 0.0f) {
  std::vector<Eigen::Vector3f> points;
  const int nx = static_cast<int>(std::lround((x1 - x0) / spacing));
  const int ny = static_cast<int>(std::lround(1.0f / spacing));
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      // Off the cell walls by a quarter spacing, so cell membership does not
      // depend on rounding.
      points.emplace_back(x0 + (i + 0.25f) * spacing, (j + 0.25f) * spacing,
                          z0);
    }
  }
  return points;
}

CloudMetrics Evaluate(const std::vector<Eigen::Vector3f>& reconstruction,
                      const std::vector<Eigen::Vector3f>& gt,
                      const std::vector<uint8_t>& textureless = {}) {
  return ComputeCloudMetrics(reconstruction, gt, textureless,
                             CloudMetricsOptions());
}

TEST(CloudMetrics, IdenticalCloudsScoreFull) {
  const auto gt = Plane(0.0f, 1.0f, 0.005f);
  const CloudMetrics metrics = Evaluate(gt, gt);
  ASSERT_EQ(metrics.tolerances.size(), 6u);
  for (size_t t = 0; t < metrics.tolerances.size(); ++t) {
    EXPECT_DOUBLE_EQ(metrics.accuracy[t], 100.0);
    EXPECT_DOUBLE_EQ(metrics.completeness[t], 100.0);
    EXPECT_DOUBLE_EQ(metrics.f1[t], 100.0);
  }
  EXPECT_EQ(metrics.num_gt_points, gt.size());
  EXPECT_TRUE(metrics.textureless_completeness.empty());
}

TEST(CloudMetrics, ShiftOfThreeCentimetres) {
  const auto gt = Plane(0.0f, 1.0f, 0.005f);
  const auto shifted = Plane(0.0f, 1.0f, 0.005f, 0.03f);
  const CloudMetrics metrics = Evaluate(shifted, gt);
  const int at_2cm = metrics.ToleranceIndex(0.02);
  const int at_5cm = metrics.ToleranceIndex(0.05);
  ASSERT_GE(at_2cm, 0);
  ASSERT_GE(at_5cm, 0);
  EXPECT_DOUBLE_EQ(metrics.accuracy[at_2cm], 0.0);
  EXPECT_DOUBLE_EQ(metrics.completeness[at_2cm], 0.0);
  EXPECT_DOUBLE_EQ(metrics.f1[at_2cm], 0.0);
  EXPECT_DOUBLE_EQ(metrics.accuracy[at_5cm], 100.0);
  EXPECT_DOUBLE_EQ(metrics.completeness[at_5cm], 100.0);
}

TEST(CloudMetrics, HalfMissingGivesHalfCompleteness) {
  const auto gt = Plane(0.0f, 1.0f, 0.005f);
  const auto half = Plane(0.0f, 0.5f, 0.005f);
  const CloudMetrics metrics = Evaluate(half, gt);
  const int at_2cm = metrics.ToleranceIndex(0.02);
  EXPECT_DOUBLE_EQ(metrics.accuracy[at_2cm], 100.0);
  // Points within 2 cm of the cut are still covered: 0.52 of the width.
  EXPECT_NEAR(metrics.completeness[at_2cm], 52.0, 1.0);
  EXPECT_NEAR(metrics.completeness[0], 51.0, 1.0);  // 1 cm
  EXPECT_NEAR(metrics.f1[at_2cm],
              F1Score(100.0, metrics.completeness[at_2cm]), 1e-9);
}

// Cells, not points, are averaged: a dense half weighs as much as a sparse
// half of the same area.
TEST(CloudMetrics, AveragesOverCellsNotPoints) {
  auto gt = Plane(0.0f, 1.0f, 0.0025f);  // 160000 points
  const auto sparse = Plane(2.0f, 3.0f, 0.01f);  // 10000 points
  const auto dense_only = gt;
  gt.insert(gt.end(), sparse.begin(), sparse.end());
  const CloudMetrics metrics = Evaluate(dense_only, gt);
  // By points this would be 94 %.
  EXPECT_NEAR(metrics.completeness[metrics.ToleranceIndex(0.02)], 50.0, 0.5);
}

TEST(CloudMetrics, CellAveragedPercentageKnownAnswers) {
  // One cell of four points, one hit, and a lone hit: (1/4 + 1) / 2 in both
  // grids (all points sit inside the same cells of the shifted grid).
  const std::vector<Eigen::Vector3f> points = {
      {0.6f, 0.6f, 0.6f}, {0.7f, 0.6f, 0.6f}, {0.8f, 0.6f, 0.6f},
      {0.9f, 0.6f, 0.6f}, {5.6f, 0.6f, 0.6f}};
  EXPECT_DOUBLE_EQ(
      CellAveragedPercentage(points, {0.0f, 1.0f, 1.0f, 1.0f, 0.0f}, 0.5, 1.0),
      62.5);
  // The grids disagree here: one cell {hit, miss, miss} = 1/3 in the first,
  // cells {hit} and {miss, miss} = 1/2 in the shifted one.
  const std::vector<Eigen::Vector3f> straddling = {
      {0.4f, 0.6f, 0.6f}, {0.6f, 0.6f, 0.6f}, {0.7f, 0.6f, 0.6f}};
  EXPECT_NEAR(
      CellAveragedPercentage(straddling, {0.0f, 1.0f, 1.0f}, 0.5, 1.0),
      50.0 * (1.0 / 3.0 + 0.5), 1e-9);
  EXPECT_DOUBLE_EQ(CellAveragedPercentage({}, {}, 0.5, 1.0), 0.0);
}

TEST(CloudMetrics, F1IsTheHarmonicMean) {
  EXPECT_NEAR(F1Score(100.0, 50.0), 200.0 / 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(F1Score(0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(F1Score(0.0, 80.0), 0.0);
}

TEST(CloudMetrics, EmptyReconstructionScoresZero) {
  const auto gt = Plane(0.0f, 1.0f, 0.01f);
  std::vector<uint8_t> textureless(gt.size(), 1);
  const CloudMetrics metrics = Evaluate({}, gt, textureless);
  for (size_t t = 0; t < metrics.tolerances.size(); ++t) {
    EXPECT_DOUBLE_EQ(metrics.accuracy[t], 0.0);
    EXPECT_DOUBLE_EQ(metrics.completeness[t], 0.0);
    EXPECT_DOUBLE_EQ(metrics.f1[t], 0.0);
    EXPECT_DOUBLE_EQ(metrics.textureless_completeness[t], 0.0);
  }
  EXPECT_EQ(metrics.num_reconstruction_points, 0u);
}

TEST(CloudMetrics, EmptyGroundTruthIsAnError) {
  EXPECT_THROW(Evaluate(Plane(0.0f, 1.0f, 0.01f), {}), std::exception);
}

TEST(CloudMetrics, TexturelessCompletenessCountsFlaggedPointsOnly) {
  const auto gt = Plane(0.0f, 1.0f, 0.005f);
  std::vector<uint8_t> textureless(gt.size());
  for (size_t i = 0; i < gt.size(); ++i) textureless[i] = gt[i].x() >= 0.5f;
  // The method reconstructs only the textured half.
  const CloudMetrics metrics = Evaluate(Plane(0.0f, 0.5f, 0.005f), gt,
                                        textureless);
  EXPECT_EQ(metrics.num_textureless_gt_points, gt.size() / 2);
  ASSERT_EQ(metrics.textureless_completeness.size(), 6u);
  const int at_2cm = metrics.ToleranceIndex(0.02);
  // Only the 2 cm next to the cut are reached: 2 of 50 cm.
  EXPECT_NEAR(metrics.textureless_completeness[at_2cm], 4.0, 1.5);
  EXPECT_NEAR(metrics.textureless_completeness.back(), 100.0, 1e-9);  // 50 cm
  EXPECT_NEAR(metrics.completeness[at_2cm], 52.0, 1.0);
}

}  // namespace
}  // namespace dvp_eval
}  // namespace colmap
