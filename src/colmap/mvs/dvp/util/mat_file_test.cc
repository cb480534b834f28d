// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/mat_file.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/util/test_support.h"
#include "colmap/mvs/mat.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {


// A path in a fresh folder of its own.
std::string NewFile(const std::string& name) {
  return (testing::NewTestDir("mat_file_" + name) / name).string();
}

TEST(MatFile, WritesTheBytesOfColmapsMatAndReadsThemBack) {
  FloatMat mat{3, 2, 3, {}};
  for (int i = 0; i < 18; ++i) mat.data.push_back(0.5f * i - 2);
  const std::string ours = NewFile("ours.bin"), colmaps = NewFile("colmaps.bin");
  WriteMatFile(ours, mat);
  Mat<float> reference(3, 2, 3);
  for (int c = 0; c < 3; ++c)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) reference.Set(y, x, c, mat.data[(c * 2 + y) * 3 + x]);
  reference.Write(colmaps);
  EXPECT_EQ(testing::FileBytes(ours), testing::FileBytes(colmaps));
  const FloatMat back = ReadMatFile(ours, "test map");
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.depth, 3);
  EXPECT_EQ(back.data, mat.data);
}

// What dvp_make_scene's ground truth relies on (the test came with its
// writer from benchmark/generator): COLMAP reads the maps channel-planar.
TEST(MatFile, ColmapReadsTheMapChannelPlanar) {
  FloatMat mat{4, 3, 3, {}};
  for (int i = 0; i < 36; ++i) mat.data.push_back(0.25f * i);
  const std::string path = NewFile("n.bin");
  WriteMatFile(path, mat);
  EXPECT_EQ(testing::FileBytes(path).substr(0, 6), "4&3&3&");
  Mat<float> colmaps;
  colmaps.Read(path);
  ASSERT_EQ(colmaps.GetWidth(), 4u);
  ASSERT_EQ(colmaps.GetHeight(), 3u);
  ASSERT_EQ(colmaps.GetDepth(), 3u);
  EXPECT_EQ(colmaps.Get(1, 3, 2), mat.data[2 * 12 + 1 * 4 + 3]);  // slice 2, row 1, col 3
}

TEST(MatFile, TruncatedPaddedAndHeaderlessFilesAreNamed) {
  const std::string path = NewFile("bad.bin");
  for (const std::string& contents :
       {std::string("2&2&1&") + std::string(15, 'x'), std::string("2&2&1&") + std::string(17, 'x'),
        std::string("garbage"), std::string("")}) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << contents;
    try {
      ReadMatFile(path, "depth map");
      ADD_FAILURE() << "accepted " << contents.size() << " bytes";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("depth map " + path), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
