// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/region_planes.h"

#include "colmap/mvs/dvp/priors/test_scenes.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

testing::Plane3D Tilted(double degrees, double distance) {
  const double a = degrees * M_PI / 180.0;
  return {Eigen::Vector3d(std::sin(a), 0, std::cos(a)), distance};
}

RegionPlane FitScenePlane(const testing::Plane3D& plane,
                          const PinholeIntrinsics& intrinsics,
                          double scale = 1.0) {
  Grid<float> w = testing::RenderInverseDepth(
      testing::kWidth, testing::kHeight, intrinsics, {plane}, [](int, int) { return 0; });
  for (float& v : w.data) v *= static_cast<float>(scale);
  return FitRegionPlane(w, testing::AllPixels(), PlaneFitOptions());
}

TEST(RegionPlanes, RansacFindsThePlaneDespiteOutliers) {
  const PinholeIntrinsics intrinsics = testing::PriorTestIntrinsics();
  Grid<float> w = testing::RenderInverseDepth(
      testing::kWidth, testing::kHeight, intrinsics, {Tilted(30, 2.0)}, [](int, int) { return 0; });
  testing::AddRelativeNoise(&w, 0.001, 1);
  // A third of the pixels belong to something much closer.
  for (int y = 0; y < testing::kHeight; ++y) {
    for (int x = 0; x < testing::kWidth / 3; ++x) w(x, y) *= 1.5f;
  }
  const RegionPlane plane =
      FitRegionPlane(w, testing::AllPixels(), PlaneFitOptions());
  ASSERT_TRUE(plane.valid);
  EXPECT_NEAR(plane.inlier_ratio, 2.0 / 3.0, 0.02);
  const Eigen::Vector3d n = plane.Normal(intrinsics);
  EXPECT_GT(n.dot(Tilted(30, 2.0).n), std::cos(2.0 * M_PI / 180.0));
}

TEST(RegionPlanes, RegionsWithoutEnoughDepthGetNoPlane) {
  Grid<float> w(10, 10, std::numeric_limits<float>::quiet_NaN());
  for (int i = 0; i < 20; ++i) w.data[i] = 1.0f;  // 20 % with depth
  EXPECT_FALSE(FitRegionPlane(w, testing::AllPixels(10, 10), PlaneFitOptions()).valid);
  for (int i = 0; i < 30; ++i) w.data[i] = 1.0f + 0.01f * (i % 10);
  EXPECT_TRUE(FitRegionPlane(w, testing::AllPixels(10, 10), PlaneFitOptions()).valid);
}

TEST(RegionPlanes, DeltaIsPercentOfTheRegionsInverseDepth) {
  // A fronto-parallel plane: distances are the relative residual in percent,
  // whatever the scale of the inverse depth.
  for (const float w0 : {0.5f, 50.0f}) {
    Grid<float> w(40, 40, w0);
    const RegionPlane plane =
        FitRegionPlane(w, testing::AllPixels(40, 40), PlaneFitOptions());
    ASSERT_TRUE(plane.valid);
    EXPECT_NEAR(plane.Distance(10, 10, w0 * 1.007), 0.7, 1e-3);
    EXPECT_NEAR(plane.Distance(10, 10, w0 * 0.991), 0.9, 1e-3);
    EXPECT_LE(plane.Distance(10, 10, w0 * 1.007), 0.8);  // inside delta
    EXPECT_GT(plane.Distance(10, 10, w0 * 0.991), 0.8);  // outside
  }
  // On a slanted plane it is the Euclidean distance in (x, y, 100 w / s):
  // the vertical residual shrinks by 1 / sqrt(1 + |slope|^2).
  Grid<float> slanted(40, 40);
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) slanted(x, y) = 1.0f + 0.01f * x;
  }
  const RegionPlane plane =
      FitRegionPlane(slanted, testing::AllPixels(40, 40), PlaneFitOptions());
  ASSERT_TRUE(plane.valid);
  const double s = plane.scale;
  const double slope = 100.0 * 0.01 / s;
  EXPECT_NEAR(plane.Distance(20, 5, 1.2 + 0.01 * s),
              1.0 / std::sqrt(1 + slope * slope), 1e-3);
}

TEST(RegionPlanes, NormalsAreTheCameraFrameNormals) {
  const PinholeIntrinsics intrinsics = testing::PriorTestIntrinsics();
  for (const double angle : {0.0, 25.0, -50.0}) {
    const testing::Plane3D truth = Tilted(angle, 3.0);
    const RegionPlane plane = FitScenePlane(truth, intrinsics);
    EXPECT_NEAR(plane.Normal(intrinsics).dot(truth.n), 1.0, 1e-5) << angle;
    // 1 / |m| is the plane's distance from the camera.
  }
}

TEST(RegionPlanes, SimilarityServesMergeAndSplit) {
  PinholeIntrinsics intrinsics = testing::PriorTestIntrinsics();
  // Put the optical axis, where the crease below lies, through the centres
  // of the meeting pixels (column 60).
  intrinsics.cx = testing::kWidth / 2 + 0.5;
  const double offset_scale = 0.1;
  std::vector<int> meeting;  // the middle column, where regions would meet
  for (int y = 0; y < testing::kHeight; ++y) {
    meeting.push_back(y * testing::kWidth + testing::kWidth / 2);
  }
  const auto sim = [&](const testing::Plane3D& a, const testing::Plane3D& b, double scale_b) {
    return PlaneSimilarity(FitScenePlane(a, intrinsics),
                           FitScenePlane(b, intrinsics, scale_b), meeting,
                           testing::kWidth, intrinsics, offset_scale);
  };
  // The same plane: 1, the most similar.
  EXPECT_NEAR(sim(Tilted(20, 2), Tilted(20, 2), 1.0), 1.0, 1e-6);
  // A crease: planes through the same line at right angles. No gap, so
  // only orientation counts: cos 90 = 0 <= sigma, erosion may split.
  const testing::Plane3D left = {Eigen::Vector3d(-std::sin(M_PI / 4), 0, std::cos(M_PI / 4)),
                        2 * std::cos(M_PI / 4)};
  const testing::Plane3D right = {Eigen::Vector3d(std::sin(M_PI / 4), 0, std::cos(M_PI / 4)),
                         2 * std::cos(M_PI / 4)};
  EXPECT_NEAR(sim(left, right, 1.0), 0.0, 1e-5);
  // Parallel planes 20 % apart: the offset term saturates at 1.
  EXPECT_NEAR(sim(Tilted(0, 2.0), Tilted(0, 2.4), 1.0), 0.0, 1e-5);
  // Parallel planes 2 % apart in inverse depth: 1 - 0.02 / 0.1 = 0.8,
  // similar enough to merge at sigma = 0.5.
  EXPECT_NEAR(sim(Tilted(0, 2.0), Tilted(0, 2.0 / 1.02), 1.0),
              1.0 - (0.02 / 1.01) / offset_scale, 1e-3);
  // The paper's formula would call the 20 % step more similar than the
  // 2 % one (its offset term is added); ours orders them as intended.
  EXPECT_LT(sim(Tilted(0, 2.0), Tilted(0, 2.4), 1.0),
            sim(Tilted(0, 2.0), Tilted(0, 2.0 / 1.02), 1.0));
  // Invariant to the scale of inverse depth (monocular maps have none):
  // scaling one plane's map by 3 is a 3x gap, but scaling both is not.
  const RegionPlane a3 = FitScenePlane(Tilted(10, 2), intrinsics, 3.0);
  const RegionPlane b3 = FitScenePlane(Tilted(-30, 2), intrinsics, 3.0);
  EXPECT_NEAR(PlaneSimilarity(a3, b3, meeting, testing::kWidth, intrinsics, offset_scale),
              sim(Tilted(10, 2), Tilted(-30, 2), 1.0), 1e-4);
  // Invalid planes are never similar.
  EXPECT_EQ(PlaneSimilarity(RegionPlane(), a3, meeting, testing::kWidth, intrinsics,
                            offset_scale),
            -2.0);
}

TEST(RegionPlanes, LocalGapTellsABentSurfaceFromADepthStep) {
  const PinholeIntrinsics intrinsics =
      testing::PriorTestIntrinsics();
  // Inner and outer columns of one surface, and where they meet.
  Grid<int32_t> membership(testing::kWidth, testing::kHeight);
  std::vector<int> inner, outer, meeting;
  for (int y = 0; y < testing::kHeight; ++y) {
    for (int x = 0; x < testing::kWidth; ++x) {
      const bool in = x >= 30 && x < 90;
      membership(x, y) = in ? 0 : 1;
      (in ? inner : outer).push_back(y * testing::kWidth + x);
      if (x == 29 || x == 30 || x == 89 || x == 90) {
        meeting.push_back(y * testing::kWidth + x);
      }
    }
  }
  const auto similarity = [&](const Grid<float>& w, bool with_data) {
    SimilarityData data;
    data.inverse_depth = &w;
    data.membership = &membership;
    return PlaneSimilarity(FitPlaneLeastSquares(w, inner),
                           FitPlaneLeastSquares(w, outer), meeting, testing::kWidth,
                           intrinsics, 0.1, with_data ? &data : nullptr);
  };
  // A bowl: inverse depth bent by 15 % towards the sides, as monocular maps
  // bend walls. The two parts' planes lie ~7 % apart where they meet, but
  // the surface is continuous there.
  Grid<float> bowl(testing::kWidth, testing::kHeight);
  for (int y = 0; y < testing::kHeight; ++y) {
    for (int x = 0; x < testing::kWidth; ++x) {
      const double t = (x - 59.5) / 60.0;
      bowl(x, y) = static_cast<float>(0.5 * (1.0 + 0.15 * t * t));
    }
  }
  EXPECT_LT(similarity(bowl, false), 0.5);  // plane gap alone: would split
  EXPECT_GT(similarity(bowl, true), 0.8);   // data: one surface
  // A real step between parallel planes stays a step.
  Grid<float> step(testing::kWidth, testing::kHeight);
  for (int i = 0; i < testing::kWidth * testing::kHeight; ++i) {
    step.data[i] = membership.data[i] == 0 ? 0.6f : 0.5f;
  }
  EXPECT_LT(similarity(step, true), 0.1);
  EXPECT_LT(similarity(step, false), 0.1);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
