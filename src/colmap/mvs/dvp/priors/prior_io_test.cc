// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/prior_io.h"

#include "colmap/mvs/dvp/priors/test_scenes.h"
#include "colmap/mvs/dvp/util/test_support.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

void WriteRaw(const std::string& path, const std::string& bytes) {
  std::ofstream file(path, std::ios::binary);
  file << bytes;
}

std::string Le(float value) {
  return std::string(reinterpret_cast<const char*>(&value), 4);
}

TEST(PriorIo, LabelMapRoundTripsInTheColmapMatFormat) {
  const std::string dir = testing::NewTestDir("labels_roundtrip");
  LabelMap labels(3, 2);
  labels.data = {0, 1, -1, 7, 123456, 0};
  const std::string path = dir + "/a.png.labels.bin";
  WriteLabelMap(path, labels);
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  // The exact bytes the kernel relies on: ASCII header, float32 LE rows.
  const std::string bytes = testing::FileBytes(path);
  std::string expected = "3&2&1&";
  for (const float v : {0.f, 1.f, -1.f, 7.f, 123456.f, 0.f}) expected += Le(v);
  EXPECT_EQ(bytes, expected);

  testing::ExpectSameGrid(ReadLabelMap(path), labels);
  EXPECT_EQ(ReadLabelMap(path)(0, 1), 7);
}

TEST(PriorIo, ReadLabelMapRejectsBadFilesNamingThem) {
  const std::string dir = testing::NewTestDir("labels_bad");
  const std::string missing = dir + "/missing.labels.bin";
  testing::ExpectThrowNaming([&] { ReadLabelMap(missing); }, missing);

  const std::string truncated = dir + "/truncated.labels.bin";
  WriteRaw(truncated, "2&2&1&" + Le(0) + Le(1) + Le(2));
  testing::ExpectThrowNaming([&] { ReadLabelMap(truncated); }, truncated);

  const std::string padded = dir + "/padded.labels.bin";
  WriteRaw(padded, "1&1&1&" + Le(0) + Le(0));
  testing::ExpectThrowNaming([&] { ReadLabelMap(padded); }, padded);

  const std::string three = dir + "/three.labels.bin";
  WriteRaw(three, "1&1&3&" + Le(0) + Le(0) + Le(0));
  testing::ExpectThrowNaming([&] { ReadLabelMap(three); }, three);

  const std::string garbage = dir + "/garbage.labels.bin";
  WriteRaw(garbage, "PNG not a mat");
  testing::ExpectThrowNaming([&] { ReadLabelMap(garbage); }, garbage);

  const std::string fractional = dir + "/fractional.labels.bin";
  WriteRaw(fractional, "2&1&1&" + Le(0) + Le(1.5f));
  testing::ExpectThrowNaming([&] { ReadLabelMap(fractional); }, fractional);

  const std::string negative = dir + "/negative.labels.bin";
  WriteRaw(negative, "1&1&1&" + Le(-2));
  testing::ExpectThrowNaming([&] { ReadLabelMap(negative); }, negative);
}

TEST(PriorIo, FloatMatIsReadableByColmapLayout) {
  const std::string dir = testing::NewTestDir("float_mat");
  Grid<float> depth(4, 3);
  for (size_t i = 0; i < depth.data.size(); ++i) depth.data[i] = 0.25f * i;
  WriteFloatMat(dir + "/d.bin", depth);
  testing::ExpectSameGrid(ReadFloatMat(dir + "/d.bin"), depth);
}

TEST(PriorIo, PngsRoundTrip) {
  const std::string dir = testing::NewTestDir("png");
  Grid<uint8_t> edges(5, 4, 0);
  edges(1, 2) = 255;
  edges(4, 0) = 255;
  const std::string path = EdgeMapPath(dir, "sub/view.png");
  WriteGrayPng(path, edges);
  EXPECT_EQ(path, dir + "/sub/view.png.edges.png");
  const Grid<uint8_t> read = ReadGrayPng(path);
  EXPECT_EQ(read.data, edges.data);
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  Grid<int32_t> labels(5, 4, -1);
  labels(0, 0) = 3;
  const Grid<Rgb> preview = RenderLabels(labels);
  EXPECT_EQ(preview(1, 1).r + preview(1, 1).g + preview(1, 1).b, 0);
  EXPECT_GT(preview(0, 0).r + preview(0, 0).g + preview(0, 0).b, 0);
  WriteRgbPng(PreviewPath(dir, "view.png", "labels"), preview);
  EXPECT_TRUE(fs::exists(dir + "/view.png.labels.png"));
}

TEST(PriorIo, FailedWritesLeaveNothingBehind) {
  const std::string dir = testing::NewTestDir("atomic");
  // A file where a folder should be: the write must fail, naming the path.
  WriteRaw(dir + "/blocker", "x");
  const std::string path = dir + "/blocker/view.png.labels.bin";
  testing::ExpectThrowNaming([&] { WriteLabelMap(path, LabelMap(2, 2, 0)); }, "blocker");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(PriorIo, OutputsExistOnlyWhenAllThreeDo) {
  const std::string dir = testing::NewTestDir("exist");
  EXPECT_FALSE(PriorOutputsExist(dir, "a.png"));
  WriteLabelMap(LabelMapPath(dir, "a.png"), LabelMap(1, 1, 0));
  WriteGrayPng(EdgeMapPath(dir, "a.png"), Grid<uint8_t>(1, 1, 0));
  EXPECT_FALSE(PriorOutputsExist(dir, "a.png"));
  WriteFloatMat(PriorDepthPath(dir, "a.png"), Grid<float>(1, 1, 0.f));
  EXPECT_TRUE(PriorOutputsExist(dir, "a.png"));
  EXPECT_EQ(PriorsDirectory("/ws"), "/ws/stereo/dvp_priors");
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
