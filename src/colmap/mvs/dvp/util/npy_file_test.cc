// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/npy_file.h"

#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/util/test_support.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

TEST(NpyFile, HeaderIsNumpyV1) {
  const std::string header = NpyFloat32Header(324, 518);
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

TEST(NpyFile, DataFollowsTheHeaderRowByRow) {
  const std::filesystem::path path = testing::NewTestDir("npy_file") / "a.npy";
  Grid<float> map(3, 2);
  map.data = {0.f, 1.f, 2.f, 3.f, 4.f, -5.5f};
  WriteNpy(path.string(), map);
  const std::string bytes = testing::FileBytes(path);
  const std::string header = NpyFloat32Header(2, 3);
  ASSERT_EQ(bytes.size(), header.size() + 6 * sizeof(float));
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  float last;
  std::memcpy(&last, &bytes[header.size() + 5 * sizeof(float)], sizeof(float));
  EXPECT_EQ(last, -5.5f);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(path.parent_path()), {}), 1);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
