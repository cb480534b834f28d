// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/depth_values.h"

#include <limits>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

TEST(DepthValues, ZeroAndPositiveDepthsAreADepthMap) {
  EXPECT_EQ(DescribeInvalidDepths({0.0f, 1.5f, 0.0f, 2.0f}, 2, "d.bin"), "");
}

TEST(DepthValues, ANegatedMapIsNamedWithItsFirstNegativePixel) {
  const std::string why = DescribeInvalidDepths({0.0f, 1.0f, 0.0f, -2.5f, -3.0f, 0.0f}, 3,
                                                "maps/v.geometric.bin");
  EXPECT_NE(why.find("maps/v.geometric.bin holds 2 negative depths of 6"), std::string::npos)
      << why;
  EXPECT_NE(why.find("the first -2.5 at pixel (0, 1)"), std::string::npos) << why;
}

TEST(DepthValues, NonFiniteValuesAreNamed) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(DescribeInvalidDepths({1.0f, nan}, 2, "d.bin"), "d.bin holds NaN or infinite values");
  EXPECT_EQ(DescribeInvalidDepths({std::numeric_limits<float>::infinity()}, 1, "d.bin"),
            "d.bin holds NaN or infinite values");
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
