// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/workspace_io.h"

#include "colmap/mvs/mat.h"
#include "colmap/sensor/bitmap.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace colmap {
namespace dvp_bench {
namespace {

std::string TestDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("dvp_generator_io_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string ReadAll(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), {});
}

TEST(WorkspaceIo, NpyHeaderIsNumpyV1) {
  const std::string header = NpyHeaderFloat32(324, 518);
  EXPECT_EQ(header.size() % 64, 0u);
  EXPECT_EQ(header.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const size_t length = static_cast<unsigned char>(header[8]) |
                        (static_cast<unsigned char>(header[9]) << 8);
  EXPECT_EQ(length + 10, header.size());
  EXPECT_EQ(header.back(), '\n');
  EXPECT_NE(header.find("'descr': '<f4'"), std::string::npos);
  EXPECT_NE(header.find("'fortran_order': False"), std::string::npos);
  EXPECT_NE(header.find("'shape': (324, 518)"), std::string::npos);
}

TEST(WorkspaceIo, NpyDataFollowsHeader) {
  const std::string dir = TestDir("npy");
  const std::string path = dir + "/a.npy";
  WriteNpyAtomic(path, 2, 3, {0.f, 1.f, 2.f, 3.f, 4.f, -5.5f});
  const std::string bytes = ReadAll(path);
  const size_t offset = NpyHeaderFloat32(2, 3).size();
  ASSERT_EQ(bytes.size(), offset + 6 * sizeof(float));
  float last;
  std::memcpy(&last, &bytes[offset + 5 * sizeof(float)], sizeof(float));
  EXPECT_EQ(last, -5.5f);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(WorkspaceIo, MatRoundTripsThroughColmap) {
  const std::string dir = TestDir("mat");
  const std::string path = dir + "/n.bin";
  std::vector<float> data(4 * 3 * 3);
  for (size_t i = 0; i < data.size(); ++i) {
    data[i] = 0.25f * i;
  }
  WriteMatAtomic(path, 4, 3, 3, data);
  EXPECT_EQ(ReadAll(path).substr(0, 6), "4&3&3&");
  mvs::Mat<float> mat;
  mat.Read(path);
  ASSERT_EQ(mat.GetWidth(), 4u);
  ASSERT_EQ(mat.GetHeight(), 3u);
  ASSERT_EQ(mat.GetDepth(), 3u);
  // Channel-planar: slice 2, row 1, col 3.
  EXPECT_EQ(mat.Get(1, 3, 2), data[2 * 12 + 1 * 4 + 3]);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(WorkspaceIo, PngRoundTripsThroughBitmap) {
  const std::string dir = TestDir("png");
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
