// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "previews.h"

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_eval {
namespace {

BitmapColor<uint8_t> Pixel(const Bitmap& bitmap, const int x, const int y) {
  BitmapColor<uint8_t> color;
  EXPECT_TRUE(bitmap.GetPixel(x, y, &color));
  return color;
}

TEST(Previews, RampEndsAndClamps) {
  EXPECT_EQ(RampColor(0.0), BitmapColor<uint8_t>(48, 18, 59));
  EXPECT_EQ(RampColor(1.0), BitmapColor<uint8_t>(170, 20, 10));
  EXPECT_EQ(RampColor(-3.0), RampColor(0.0));
  EXPECT_EQ(RampColor(7.0), RampColor(1.0));
  EXPECT_NE(RampColor(0.3), RampColor(0.7));
}

TEST(Previews, DepthRangeUsesValidPixels) {
  FloatMap depth(10, 10, 1);
  for (int i = 0; i < 100; ++i) depth.Set(i / 10, i % 10, i < 50 ? 0.0f : i);
  const auto range = DepthRange(depth);
  EXPECT_GE(range.first, 50.0);
  EXPECT_LE(range.second, 99.0);
  EXPECT_LT(range.first, range.second);
  const auto empty = DepthRange(FloatMap(3, 3, 1));
  EXPECT_DOUBLE_EQ(empty.first, 0.0);
  EXPECT_DOUBLE_EQ(empty.second, 1.0);
}

TEST(Previews, ErrorColoursAndInvalidPixels) {
  FloatMap gt(4, 1, 1);
  FloatMap estimate(4, 1, 1);
  gt.Set(0, 0, 0.0f);  // no GT
  gt.Set(0, 1, 2.0f);  // no estimate
  gt.Set(0, 2, 2.0f);  // exact
  gt.Set(0, 3, 2.0f);  // error at error_max
  estimate.Set(0, 0, 2.0f);
  estimate.Set(0, 2, 2.0f);
  estimate.Set(0, 3, 2.1f);
  const Bitmap error = RenderError(&estimate, gt, 0.1, 4, 1);
  EXPECT_EQ(Pixel(error, 0, 0), BitmapColor<uint8_t>(48, 48, 48));
  EXPECT_EQ(Pixel(error, 1, 0), BitmapColor<uint8_t>(0, 0, 0));
  EXPECT_EQ(Pixel(error, 2, 0), RampColor(0.0));
  EXPECT_EQ(Pixel(error, 3, 0), RampColor(1.0));

  const Bitmap depth = RenderDepth(estimate, 2.0, 2.1, 8, 2);
  EXPECT_EQ(depth.Width(), 8);
  EXPECT_EQ(Pixel(depth, 2, 1), BitmapColor<uint8_t>(0, 0, 0));
  EXPECT_EQ(Pixel(depth, 7, 0), RampColor(1.0));
}

TEST(Previews, GridLayout) {
  const std::vector<std::vector<Bitmap>> rows = {
      {RenderBlank(10, 5), RenderBlank(10, 5), RenderBlank(10, 5)},
      {RenderBlank(10, 5)}};
  const Bitmap sheet = ComposeGrid(rows, 2);
  EXPECT_EQ(sheet.Width(), 2 + 3 * 12);
  EXPECT_EQ(sheet.Height(), 2 + 2 * 7);
  EXPECT_EQ(Pixel(sheet, 2, 2), BitmapColor<uint8_t>(48, 48, 48));
  EXPECT_EQ(Pixel(sheet, 0, 0), BitmapColor<uint8_t>(0, 0, 0));
  // The second row has one tile; the rest stays black.
  EXPECT_EQ(Pixel(sheet, 20, 10), BitmapColor<uint8_t>(0, 0, 0));
}

}  // namespace
}  // namespace dvp_eval
}  // namespace colmap
