// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/gray_image.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/util/test_support.h"
#include "colmap/sensor/bitmap.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

// A 4x3 gray ramp: the value at (x, y) is 20 * (y * 4 + x).
std::string WriteRamp(const fs::path& dir) {
  Bitmap bitmap;
  bitmap.Allocate(4, 3, /*as_rgb=*/false);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) bitmap.SetPixel(x, y, BitmapColor<uint8_t>(20 * (y * 4 + x)));
  const std::string path = (dir / "ramp.png").string();
  EXPECT_TRUE(bitmap.Write(path));
  return path;
}

TEST(GrayImage, ReadsRowMajorTopRowFirst) {
  const Grid<uint8_t> image = ReadGrayImage(WriteRamp(testing::NewTestDir("gray_image_ramp")));
  ASSERT_EQ(image.width, 4);
  ASSERT_EQ(image.height, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(image(x, y), 20 * (y * 4 + x)) << x << "," << y;
}

TEST(GrayImage, ResizesOnlyWhenTheSizeDiffers) {
  const std::string path = WriteRamp(testing::NewTestDir("gray_image_resize"));
  EXPECT_EQ(ReadGrayImage(path, 4, 3, 4, 3).data, ReadGrayImage(path).data);
  const Grid<uint8_t> half = ReadGrayImage(path, 4, 3, 2, 2);
  EXPECT_EQ(half.width, 2);
  EXPECT_EQ(half.height, 2);
}

TEST(GrayImage, AFileOfAnotherSizeThanItsCameraIsNamedNotRescaled) {
  const std::string path = WriteRamp(testing::NewTestDir("gray_image_mismatch"));
  const std::string error =
      testing::InvalidArgumentOf([&] { ReadGrayImage(path, 8, 6, 8, 6, "Re-run it."); });
  EXPECT_NE(error.find(path + " is 4x3 but its camera in sparse/ is 8x6"), std::string::npos)
      << error;
  EXPECT_NE(error.find("Re-run it."), std::string::npos) << error;
}

TEST(GrayImage, MissingAndCorruptFilesAreNamedWithTheHint) {
  const fs::path dir = testing::NewTestDir("gray_image_bad");
  const std::string missing = (dir / "none.png").string();
  const std::string error =
      testing::InvalidArgumentOf([&] { ReadGrayImage(missing, "Run the undistorter."); });
  EXPECT_NE(error.find(missing + " is missing"), std::string::npos) << error;
  EXPECT_NE(error.find("Run the undistorter."), std::string::npos) << error;
  const std::string corrupt = (dir / "junk.png").string();
  std::ofstream(corrupt) << "not a png";
  EXPECT_NE(testing::InvalidArgumentOf([&] { ReadGrayImage(corrupt); }).find(corrupt),
            std::string::npos);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
