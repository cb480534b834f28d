// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "view_consistency.h"

#include "test_scene.h"

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_eval {
namespace {

using namespace testing_scene;

TEST(ViewConsistency, ExactMapsAgreeWhereTheViewsOverlap) {
  const std::vector<View> views = {MakeView("a", 0.0), MakeView("b", 0.2)};
  std::vector<std::optional<FloatMap>> maps = {PlaneDepth(), PlaneDepth()};
  const auto results =
      ComputeViewConsistency(views, maps, {{1}, {0}}, ConsistencyOptions());
  ASSERT_EQ(results.size(), 2u);
  for (const ViewConsistency& result : results) {
    EXPECT_TRUE(result.has_map);
    EXPECT_DOUBLE_EQ(result.coverage, 100.0);
    // 59 of 64 columns land inside the other view.
    EXPECT_NEAR(result.agreement, 100.0 * 59 / 64, 1e-9) << result.name;
  }
  EXPECT_EQ(results[0].neighbors, std::vector<std::string>{"b"});
  const ViewConsistency mean = AverageConsistency(results);
  EXPECT_NEAR(mean.agreement, 100.0 * 59 / 64, 1e-9);
}

TEST(ViewConsistency, WrongDepthDisagrees) {
  const std::vector<View> views = {MakeView("a", 0.0), MakeView("b", 0.2)};
  std::vector<std::optional<FloatMap>> maps = {PlaneDepth(),
                                               PlaneDepth(2.1f)};
  const auto results =
      ComputeViewConsistency(views, maps, {{1}, {0}}, ConsistencyOptions());
  EXPECT_DOUBLE_EQ(results[0].agreement, 0.0);
  EXPECT_DOUBLE_EQ(results[1].agreement, 0.0);
}

TEST(ViewConsistency, SmallerMapsAndHoles) {
  // Half-size maps (max_image_size) of the same plane agree the same way.
  const std::vector<View> views = {MakeView("a", 0.0), MakeView("b", 0.4)};
  FloatMap half(kWidth / 2, kHeight / 2, 1);
  half.Fill(kPlaneZ);
  FloatMap holes = half;
  for (int row = 0; row < kHeight / 2; ++row) {
    for (int col = 0; col < kWidth / 8; ++col) holes.Set(row, col, 0.0f);
  }
  std::vector<std::optional<FloatMap>> maps = {half, holes};
  const auto results =
      ComputeViewConsistency(views, maps, {{1}, {0}}, ConsistencyOptions());
  EXPECT_DOUBLE_EQ(results[0].coverage, 100.0);
  EXPECT_DOUBLE_EQ(results[1].coverage, 75.0);
  // Half size: 0.4 m is 5 columns of 32. View a's columns 5..31 land on b's
  // columns 0..26, of which 8..26 have depth: 19 of 32.
  EXPECT_NEAR(results[0].agreement, 100.0 * 19 / 32, 1e-9);
  // All of b's valid columns 8..31 land on a's 13..36; 13..31 exist.
  EXPECT_NEAR(results[1].agreement, 100.0 * 19 / 24, 1e-9);
}

TEST(ViewConsistency, MissingMapsAreSkipped) {
  const std::vector<View> views = {MakeView("a", 0.0), MakeView("b", 0.2)};
  std::vector<std::optional<FloatMap>> maps = {PlaneDepth(), std::nullopt};
  const auto results =
      ComputeViewConsistency(views, maps, {{1}, {0}}, ConsistencyOptions());
  EXPECT_TRUE(results[0].has_map);
  EXPECT_DOUBLE_EQ(results[0].agreement, 0.0);
  EXPECT_FALSE(results[1].has_map);
  const ViewConsistency mean = AverageConsistency(results);
  EXPECT_DOUBLE_EQ(mean.coverage, 100.0);
}

}  // namespace
}  // namespace dvp_eval
}  // namespace colmap
