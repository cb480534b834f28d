// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/depth_range.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

TEST(DepthRange, IsColmapsPercentilesStretchedByAQuarter) {
  std::vector<float> depths;
  for (int i = 1; i <= 100; ++i) depths.push_back(static_cast<float>(101 - i));  // 100 .. 1
  const DepthRange range = StretchedDepthRange(&depths);
  // Sorted, index 1 holds 2 and index 99 holds 100.
  EXPECT_FLOAT_EQ(range.first, 2.0f * 0.75f);
  EXPECT_FLOAT_EQ(range.second, 100.0f * 1.25f);
  std::vector<float> none;
  EXPECT_LE(StretchedDepthRange(&none).first, 0.0f);
}

TEST(DepthRange, OfADepthMapSkipsInvalidPixelsAndSamplesLargeMaps) {
  HostImage depth;
  depth.width = 400;
  depth.height = 300;
  depth.data.assign(depth.width * depth.height, 3.0f);
  for (size_t i = 0; i < depth.data.size(); i += 2) depth.data[i] = 1.0f;
  // Rows 0 and 5 lie on the sampling grid (every 5th row and column here).
  for (int x = 0; x < depth.width; ++x) {
    depth.data[x] = 0.0f;
    depth.data[5 * depth.width + x] = std::numeric_limits<float>::quiet_NaN();
  }
  const DepthRange range = DepthMapRange(depth, /*max_samples=*/5000);
  EXPECT_FLOAT_EQ(range.first, 0.75f);
  EXPECT_FLOAT_EQ(range.second, 3.75f);
  HostImage empty;
  EXPECT_LE(DepthMapRange(empty).first, 0.0f);
}

TEST(DepthRange, UnionHoldsBothAndIgnoresAMissingRange) {
  const DepthRange a(1.5f, 2.5f), b(0.5f, 2.0f), none(-1.0f, -1.0f);
  EXPECT_EQ(UnionOfRanges(a, b), DepthRange(0.5f, 2.5f));
  EXPECT_EQ(UnionOfRanges(a, none), a);
  EXPECT_EQ(UnionOfRanges(none, b), b);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
