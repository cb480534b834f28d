// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/workspace_io.h"

#include "colmap/mvs/dvp/util/test_support.h"
#include "colmap/sensor/bitmap.h"

#include <string>

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_bench {
namespace {

TEST(WorkspaceIo, PngRoundTripsThroughBitmap) {
  const std::string dir = mvs::dvp::testing::NewTestDir("generator_io_png").string();
  const std::string path = dir + "/i.png";
  std::vector<uint8_t> rgb(5 * 4 * 3);
  for (size_t i = 0; i < rgb.size(); ++i) {
    rgb[i] = static_cast<uint8_t>(17 * i);
  }
  WritePngAtomic(path, 5, 4, 3, rgb);
  Bitmap bitmap;
  ASSERT_TRUE(bitmap.Read(path, /*as_rgb=*/true));
  ASSERT_EQ(bitmap.Width(), 5);
  ASSERT_EQ(bitmap.Height(), 4);
  BitmapColor<uint8_t> color;
  ASSERT_TRUE(bitmap.GetPixel(4, 2, &color));
  const size_t idx = (2 * 5 + 4) * 3;
  EXPECT_EQ(color.r, rgb[idx]);
  EXPECT_EQ(color.g, rgb[idx + 1]);
  EXPECT_EQ(color.b, rgb[idx + 2]);
}

}  // namespace
}  // namespace dvp_bench
}  // namespace colmap
