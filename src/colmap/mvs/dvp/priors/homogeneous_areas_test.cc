// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/homogeneous_areas.h"

#include "colmap/mvs/dvp/priors/edges.h"
#include "colmap/mvs/dvp/priors/test_scenes.h"

#include <cmath>
#include <limits>
#include <map>
#include <random>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// The most common label among pixels with x in [x0, x1), and its share.
std::pair<int32_t, double> Majority(const Grid<int32_t>& labels, int x0, int x1) {
  std::map<int32_t, int> counts;
  int total = 0;
  for (int y = 0; y < labels.height; ++y) {
    for (int x = x0; x < x1; ++x) {
      ++counts[labels(x, y)];
      ++total;
    }
  }
  std::pair<int32_t, int> best(-1, 0);
  for (const auto& [label, count] : counts) {
    if (count > best.second) best = {label, count};
  }
  return {best.first, static_cast<double>(best.second) / total};
}

Grid<float> TwoToneImage(int split_x, float left, float right, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0, 0.5f);
  Grid<float> gray(testing::kWidth, testing::kHeight);
  for (int y = 0; y < testing::kHeight; ++y) {
    for (int x = 0; x < testing::kWidth; ++x) {
      gray(x, y) = (x < split_x ? left : right) + noise(rng);
    }
  }
  return gray;
}

HomogeneousAreas Extract(const Grid<float>& gray,
                     const Grid<float>& w,
                     const PinholeIntrinsics& intrinsics,
                     const DvpPriorOptions& options) {
  const Grid<uint8_t> edges = DetectEdges(gray, EdgeOptions());
  return ComputeHomogeneousAreas(edges, w, intrinsics, options);
}

TEST(HomogeneousAreas, ErosionSplitsTwoPlanesMeetingAtACreaseWithoutAnEdge) {
  testing::CornerScene scene = testing::MakeCornerScene();
  testing::AddRelativeNoise(&scene.inverse_depth, 0.001, 3);
  DvpPriorOptions options;
  const HomogeneousAreas areas =
      Extract(scene.gray, scene.inverse_depth, scene.intrinsics, options);
  EXPECT_EQ(areas.num_dispersed, 1);  // no image edge at all
  EXPECT_GE(areas.num_splits, 1);
  const auto left = Majority(areas.labels, 0, scene.crease_x - 2);
  const auto right = Majority(areas.labels, scene.crease_x + 2, testing::kWidth);
  EXPECT_GE(left.first, 0);
  EXPECT_GE(right.first, 0);
  EXPECT_NE(left.first, right.first);
  EXPECT_GT(left.second, 0.95);
  EXPECT_GT(right.second, 0.95);
  // Dilation must not undo the split.
  EXPECT_NE(Majority(areas.dilated, 0, 50).first,
            Majority(areas.dilated, 70, testing::kWidth).first);

  options.erosion = false;  // the paper's "w/o Ero." row
  const HomogeneousAreas without =
      Extract(scene.gray, scene.inverse_depth, scene.intrinsics, options);
  EXPECT_EQ(without.num_splits, 0);
  EXPECT_EQ(Majority(without.labels, 0, 50).first,
            Majority(without.labels, 70, testing::kWidth).first);
}

TEST(HomogeneousAreas, ErosionLeavesAWellFitPlaneWhole) {
  const PinholeIntrinsics intrinsics = testing::PriorTestIntrinsics();
  const double a = 30 * M_PI / 180;
  Grid<float> w = testing::RenderInverseDepth(
      testing::kWidth, testing::kHeight, intrinsics,
      {testing::Plane3D{Eigen::Vector3d(0, std::sin(a), std::cos(a)), 2.0}},
      [](int, int) { return 0; });
  testing::AddRelativeNoise(&w, 0.003, 4);
  const HomogeneousAreas areas =
      Extract(Grid<float>(testing::kWidth, testing::kHeight, 100.f), w, intrinsics,
              DvpPriorOptions());
  EXPECT_EQ(areas.num_splits, 0);
  EXPECT_EQ(areas.num_areas, 1);
}

TEST(HomogeneousAreas, DilationMergesOnePlaneCrossedByAShadowEdge) {
  const PinholeIntrinsics intrinsics = testing::PriorTestIntrinsics();
  const double a = 30 * M_PI / 180;
  Grid<float> w = testing::RenderInverseDepth(
      testing::kWidth, testing::kHeight, intrinsics,
      {testing::Plane3D{Eigen::Vector3d(std::sin(a), 0, std::cos(a)), 2.0}},
      [](int, int) { return 0; });
  testing::AddRelativeNoise(&w, 0.001, 5);
  const Grid<float> gray = TwoToneImage(60, 90.f, 170.f, 6);
  DvpPriorOptions options;
  const HomogeneousAreas areas = Extract(gray, w, intrinsics, options);
  EXPECT_EQ(areas.num_dispersed, 2);  // the shadow edge cuts the plane
  EXPECT_EQ(areas.num_merges, 1);
  EXPECT_EQ(areas.num_areas, 1);
  EXPECT_EQ(areas.labels(10, 40), areas.labels(110, 40));

  options.dilation = false;  // "w/o Dil."
  const HomogeneousAreas without = Extract(gray, w, intrinsics, options);
  EXPECT_EQ(without.num_merges, 0);
  EXPECT_EQ(without.num_areas, 2);
  EXPECT_NE(without.labels(10, 40), without.labels(110, 40));
}

TEST(HomogeneousAreas, DilationNeedsReliablePlanesOnBothSides) {
  const PinholeIntrinsics intrinsics = testing::PriorTestIntrinsics();
  Grid<float> w(testing::kWidth, testing::kHeight, 0.5f);
  // The right half is the same plane but far too noisy to be reliable.
  std::mt19937 rng(8);
  std::normal_distribution<float> noise(0, 0.05f);
  for (int y = 0; y < testing::kHeight; ++y) {
    for (int x = 60; x < testing::kWidth; ++x) w(x, y) *= 1.0f + noise(rng);
  }
  const HomogeneousAreas areas = Extract(TwoToneImage(60, 90.f, 170.f, 9), w,
                                     intrinsics, DvpPriorOptions());
  EXPECT_EQ(areas.num_merges, 0);
  EXPECT_NE(areas.labels(10, 40), areas.labels(110, 40));
}

TEST(HomogeneousAreas, FilteringReassignsBoundaryPixelsOnThePlane) {
  const PinholeIntrinsics intrinsics = testing::PriorTestIntrinsics();
  Grid<float> w(testing::kWidth, testing::kHeight, 0.5f);
  testing::AddRelativeNoise(&w, 0.001, 10);
  const Grid<float> gray = TwoToneImage(60, 90.f, 170.f, 11);
  DvpPriorOptions options;
  const HomogeneousAreas areas = Extract(gray, w, intrinsics, options);
  // Before filtering, the edge pixels between the two halves are boundary;
  // they lie on the merged plane, so filtering takes them all.
  int boundary_before = 0, boundary_after = 0;
  for (size_t i = 0; i < areas.dilated.data.size(); ++i) {
    boundary_before += areas.dilated.data[i] < 0;
    boundary_after += areas.labels.data[i] < 0;
  }
  EXPECT_GE(boundary_before, testing::kHeight);  // at least one column of edge
  EXPECT_EQ(boundary_after, 0);
  EXPECT_EQ(areas.num_filtered, boundary_before);

  options.filtering = false;  // "w/o Fil."
  const HomogeneousAreas without = Extract(gray, w, intrinsics, options);
  EXPECT_EQ(without.num_filtered, 0);
  EXPECT_EQ(without.labels(60, 40), -1);
}

TEST(HomogeneousAreas, FilteringLeavesDepthEdgePixelsAsBoundary) {
  // Two fronto-parallel planes 25 % apart, the step under the image edge.
  const PinholeIntrinsics intrinsics = testing::PriorTestIntrinsics();
  Grid<float> w(testing::kWidth, testing::kHeight);
  for (int y = 0; y < testing::kHeight; ++y) {
    for (int x = 0; x < testing::kWidth; ++x) w(x, y) = x < 60 ? 0.5f : 0.4f;
  }
  const HomogeneousAreas areas = Extract(TwoToneImage(60, 90.f, 170.f, 12), w,
                                     intrinsics, DvpPriorOptions());
  EXPECT_EQ(areas.num_merges, 0);  // offset gap: not similar
  EXPECT_NE(areas.labels(10, 40), areas.labels(110, 40));
  for (int y = 1; y + 1 < testing::kHeight; ++y) {
    // Pixels next to the step are heterogeneous (|grad w| / w >> epsilon).
    EXPECT_EQ(areas.labels(59, y), -1) << y;
    EXPECT_EQ(areas.labels(60, y), -1) << y;
    // One further out they are homogeneous and on their plane.
    EXPECT_EQ(areas.labels(57, y), areas.labels(10, 40)) << y;
    EXPECT_EQ(areas.labels(62, y), areas.labels(110, 40)) << y;
  }
}

TEST(HomogeneousAreas, EpsilonIsTheRelativeInverseDepthGradientPerPixel) {
  // w = w0 exp(g x): |grad w| / w = g (up to the central difference).
  for (const double w0 : {0.01, 10.0}) {
    for (const auto& [g, heterogeneous] :
         std::vector<std::pair<double, int>>{{0.004, 0}, {0.006, 1}}) {
      Grid<float> w(50, 5);
      for (int y = 0; y < 5; ++y) {
        for (int x = 0; x < 50; ++x) {
          w(x, y) = static_cast<float>(w0 * std::exp(g * x));
        }
      }
      const Grid<uint8_t> h = HeterogeneousPixels(w, 0.005);
      EXPECT_EQ(h(25, 2), heterogeneous) << w0 << " " << g;
    }
  }
  Grid<float> missing(3, 3, std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(HeterogeneousPixels(missing, 0.005)(1, 1), 1);
}

TEST(HomogeneousAreas, OnlyRegionsLargerThanEtaArePlanarized) {
  Grid<int32_t> dispersed(31, 20, -1);
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 15; ++x) dispersed(x, y) = 0;   // 300 px
    for (int x = 15; x < 31; ++x) dispersed(x, y) = 1;  // 320 px
  }
  const RegionSet set = PlanarizeRegions(
      dispersed, Grid<float>(31, 20, 1.0f), DvpPriorOptions());
  EXPECT_EQ(set.NumAlive(), 1);
  EXPECT_EQ(set.labels(0, 0), -1);
  EXPECT_GE(set.labels(20, 0), 0);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
