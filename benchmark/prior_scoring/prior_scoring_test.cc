// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/prior_scoring/prior_scoring.h"

#include "colmap/mvs/dvp/priors/test_scenes.h"

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

Grid<int32_t> Halves(int width, int height, int split) {
  Grid<int32_t> ids(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) ids(x, y) = x < split ? 0 : 1;
  }
  return ids;
}

TEST(PriorScoring, PerfectLabelsScorePerfectly) {
  const Grid<int32_t> gt = Halves(40, 30, 20);
  Grid<int32_t> labels = gt;
  for (int32_t& v : labels.data) v += 5;  // ids need not match
  const PriorScore s = ScoreLabels(labels, gt);
  EXPECT_DOUBLE_EQ(s.coverage, 1.0);
  EXPECT_DOUBLE_EQ(s.purity, 1.0);
  EXPECT_DOUBLE_EQ(s.completeness, 1.0);
  EXPECT_DOUBLE_EQ(s.boundary_precision, 1.0);
  EXPECT_DOUBLE_EQ(s.boundary_recall, 1.0);
  EXPECT_DOUBLE_EQ(s.pair_leak, 0.0);
  EXPECT_DOUBLE_EQ(s.pair_connect, 1.0);
  EXPECT_EQ(s.num_areas, 2);
  EXPECT_EQ(s.num_segments, 2);
}

TEST(PriorScoring, MergedOrFragmentedLabelsAreCaught) {
  const Grid<int32_t> gt = Halves(40, 30, 20);
  // One label across both segments: impure, leaks, finds no boundary.
  const PriorScore merged = ScoreLabels(Grid<int32_t>(40, 30, 0), gt);
  EXPECT_DOUBLE_EQ(merged.purity, 0.5);
  EXPECT_DOUBLE_EQ(merged.completeness, 1.0);
  EXPECT_GT(merged.pair_leak, 0.05);
  EXPECT_DOUBLE_EQ(merged.boundary_recall, 0.0);
  // Four labels: pure but each segment cut in two.
  const PriorScore split = ScoreLabels(Halves(40, 30, 20 + 0), gt);
  EXPECT_DOUBLE_EQ(split.purity, 1.0);
  Grid<int32_t> quarters = Halves(40, 30, 20);
  for (int y = 15; y < 30; ++y) {
    for (int x = 0; x < 40; ++x) quarters(x, y) += 2;
  }
  const PriorScore fragmented = ScoreLabels(quarters, gt);
  EXPECT_DOUBLE_EQ(fragmented.purity, 1.0);
  EXPECT_DOUBLE_EQ(fragmented.completeness, 0.5);
  EXPECT_LT(fragmented.pair_connect, 1.0);
  EXPECT_LT(fragmented.boundary_precision, 1.0);
  // Unlabelled pixels lower coverage and completeness, not purity.
  Grid<int32_t> sparse = gt;
  for (int x = 0; x < 40; ++x) sparse(x, 0) = -1;
  const PriorScore holes = ScoreLabels(sparse, gt);
  EXPECT_NEAR(holes.coverage, 29.0 / 30.0, 1e-9);
  EXPECT_DOUBLE_EQ(holes.purity, 1.0);
  EXPECT_LT(holes.completeness, 1.0);
  EXPECT_EQ(holes.textureless_coverage, -1.0);
  // Only textureless pixels count for textureless coverage: mark the
  // unlabelled row and one labelled row.
  Grid<uint8_t> mask(40, 30, 0);
  for (int x = 0; x < 40; ++x) mask(x, 0) = mask(x, 1) = 255;
  EXPECT_DOUBLE_EQ(ScoreLabels(sparse, gt, 2, &mask).textureless_coverage, 0.5);
}

TEST(PriorScoring, ReadsSegmentMapsAndRejectsFractions) {
  const std::string dir = testing::NewTestDir("segments");
  Grid<float> mat(2, 1);
  Grid<float> three(3, 1);
  three.data = {3.0f, -1.0f, 0.0f};
  WriteFloatMat(dir + "/a.png.bin", three);
  // 0 is the generator's "no surface"; another id can be named instead.
  EXPECT_EQ(ReadSegmentMap(dir + "/a.png.bin").data,
            (std::vector<int32_t>{3, -1, -1}));
  EXPECT_EQ(ReadSegmentMap(dir + "/a.png.bin", 3).data,
            (std::vector<int32_t>{-1, -1, 0}));
  mat.data = {0.5f, 1.0f};
  WriteFloatMat(dir + "/b.png.bin", mat);
  EXPECT_THROW(ReadSegmentMap(dir + "/b.png.bin"), std::invalid_argument);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
