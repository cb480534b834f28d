// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/option_spec.h"

#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

std::string RangeError(const OptionSpec<double>& spec, double value) {
  try {
    CheckOptionRange("Section.", spec, value);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(OptionSpec, InclusiveBoundsTakeTheirEnds) {
  const auto spec = MakeOptionSpec<double>("x", 1, 10, "px", "");
  EXPECT_EQ(RangeText(spec), "[1, 10]");
  EXPECT_EQ(RangeError(spec, 1), "");
  EXPECT_EQ(RangeError(spec, 10), "");
  EXPECT_EQ(RangeError(spec, 0.5), "--Section.x is 0.5; it must be in [1, 10].");
  EXPECT_EQ(RangeError(spec, 11), "--Section.x is 11; it must be in [1, 10].");
}

TEST(OptionSpec, ExclusiveAndOneSidedBounds) {
  const auto positive = MakeOptionSpec<double>("y", Above(0.0), kNoLimit, "", "");
  EXPECT_EQ(RangeText(positive), "> 0");
  EXPECT_EQ(RangeError(positive, 0), "--Section.y is 0; it must be > 0.");
  EXPECT_EQ(RangeError(positive, 1e-9), "");
  const auto at_least = MakeOptionSpec<double>("z", 3, kNoLimit, "", "");
  EXPECT_EQ(RangeText(at_least), ">= 3");
  EXPECT_EQ(RangeError(at_least, 3), "");
  EXPECT_NE(RangeError(at_least, 2.9), "");
  const auto left_open = MakeOptionSpec<double>("w", Above(0.0), 1.0, "", "");
  EXPECT_EQ(RangeText(left_open), "(0, 1]");
}

TEST(OptionSpec, NoLimitTakesEverythingButARangeRefusesNaN) {
  const auto any = MakeOptionSpec<double>("a", kNoLimit, kNoLimit, "", "");
  EXPECT_EQ(RangeText(any), "");
  EXPECT_EQ(RangeError(any, -1e300), "");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(RangeError(any, nan), "");
  EXPECT_NE(RangeError(MakeOptionSpec<double>("b", 0, 1, "", ""), nan), "");
  EXPECT_NE(RangeError(MakeOptionSpec<double>("c", Above(0.0), kNoLimit, "", ""), nan), "");
}

// A bound is converted to the option's type before comparing, as the
// option holds it: 0.1f is in [0, 0.1] although it exceeds the double 0.1.
TEST(OptionSpec, BoundsTakeTheOptionsType) {
  const auto spec = MakeOptionSpec<float>("f", 0.0, 0.1, "", "");
  ASSERT_GT(static_cast<double>(0.1f), 0.1);
  EXPECT_TRUE(InRange(spec, 0.1f));
  EXPECT_FALSE(InRange(spec, 0.2f));
  const auto count = MakeOptionSpec<int>("n", 1, 8, "", "");
  EXPECT_TRUE(InRange(count, 8));
  EXPECT_FALSE(InRange(count, 9));
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
