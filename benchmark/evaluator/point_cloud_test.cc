// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "point_cloud.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/util/test_support.h"

namespace colmap {
namespace dvp_eval {
namespace {

// A path in a fresh folder of its own.
std::string TestPath(const std::string& name) {
  return (mvs::dvp::testing::NewTestDir("point_cloud_" + name) / name).string();
}

PointCloud MakeCloud(const bool with_normals) {
  PointCloud cloud;
  for (int i = 0; i < 50; ++i) {
    cloud.points.emplace_back(0.1f * i, -0.37f * i + 1.0f, 1e-3f * i * i);
    if (with_normals) {
      cloud.normals.push_back(
          Eigen::Vector3f(i, 1.0f, -2.0f).normalized());
    }
  }
  return cloud;
}

void ExpectSameCloud(const PointCloud& expected, const PointCloud& actual) {
  ASSERT_EQ(expected.points.size(), actual.points.size());
  ASSERT_EQ(expected.normals.size(), actual.normals.size());
  for (size_t i = 0; i < expected.points.size(); ++i) {
    EXPECT_TRUE(expected.points[i].isApprox(actual.points[i], 1e-6f))
        << "point " << i;
  }
  for (size_t i = 0; i < expected.normals.size(); ++i) {
    EXPECT_TRUE(expected.normals[i].isApprox(actual.normals[i], 1e-6f))
        << "normal " << i;
  }
}

TEST(PointCloud, BinaryRoundTripWithNormals) {
  const PointCloud cloud = MakeCloud(/*with_normals=*/true);
  const std::string path = TestPath("binary.ply");
  WritePly(path, cloud);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  ExpectSameCloud(cloud, ReadPly(path));
}

TEST(PointCloud, AsciiRoundTrip) {
  const PointCloud cloud = MakeCloud(/*with_normals=*/false);
  const std::string path = TestPath("ascii.ply");
  WritePly(path, cloud, PlyFormat::kAscii);
  ExpectSameCloud(cloud, ReadPly(path));
}

TEST(PointCloud, BigEndianRoundTrip) {
  const PointCloud cloud = MakeCloud(/*with_normals=*/true);
  const std::string path = TestPath("big_endian.ply");
  WritePly(path, cloud, PlyFormat::kBinaryBigEndian);
  ExpectSameCloud(cloud, ReadPly(path));
}

TEST(PointCloud, EmptyCloudRoundTrip) {
  const std::string path = TestPath("empty.ply");
  WritePly(path, PointCloud());
  EXPECT_EQ(ReadPly(path).Size(), 0u);
}

// The layout of `colmap stereo_fusion` output, with the extras a general
// reader must step over: comments, CRLF, doubles, colours, a face list.
TEST(PointCloud, ReadsFusionLayoutAndSkipsOtherElements) {
  const std::string path = TestPath("fusion_like.ply");
  {
    std::ofstream file(path, std::ios::binary);
    file << "ply\r\nformat binary_little_endian 1.0\r\ncomment made by hand\r\n"
         << "element camera 1\r\nproperty uchar id\r\n"
         << "element vertex 2\r\nproperty double x\r\nproperty double y\r\n"
         << "property double z\r\nproperty float nx\r\nproperty float ny\r\n"
         << "property float nz\r\nproperty uchar red\r\nproperty uchar green\r\n"
         << "property uchar blue\r\n"
         << "element face 1\r\nproperty list uchar int vertex_indices\r\n"
         << "end_header\r\n";
    const uint8_t camera_id = 7;
    file.write(reinterpret_cast<const char*>(&camera_id), 1);
    for (int i = 0; i < 2; ++i) {
      const double xyz[3] = {1.5 + i, -2.25, 3.0 * i};
      const float normal[3] = {0.0f, 0.0f, i == 0 ? 1.0f : -1.0f};
      const uint8_t rgb[3] = {10, 20, 30};
      file.write(reinterpret_cast<const char*>(xyz), sizeof(xyz));
      file.write(reinterpret_cast<const char*>(normal), sizeof(normal));
      file.write(reinterpret_cast<const char*>(rgb), sizeof(rgb));
    }
    const uint8_t count = 3;
    const int32_t indices[3] = {0, 1, 0};
    file.write(reinterpret_cast<const char*>(&count), 1);
    file.write(reinterpret_cast<const char*>(indices), sizeof(indices));
  }
  const PointCloud cloud = ReadPly(path);
  ASSERT_EQ(cloud.Size(), 2u);
  ASSERT_TRUE(cloud.HasNormals());
  EXPECT_TRUE(cloud.points[0].isApprox(Eigen::Vector3f(1.5f, -2.25f, 0.0f)));
  EXPECT_TRUE(cloud.points[1].isApprox(Eigen::Vector3f(2.5f, -2.25f, 3.0f)));
  EXPECT_FLOAT_EQ(cloud.normals[1].z(), -1.0f);
}

TEST(PointCloud, AsciiWithListsAndPropertyOrder) {
  const std::string path = TestPath("ascii_lists.ply");
  {
    std::ofstream file(path);
    file << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float z\n"
         << "property list uchar int tags\nproperty float x\nproperty float y\n"
         << "end_header\n3 2 5 6 1 2\n-1 0 4 5\n";
  }
  const PointCloud cloud = ReadPly(path);
  ASSERT_EQ(cloud.Size(), 2u);
  EXPECT_FALSE(cloud.HasNormals());
  EXPECT_TRUE(cloud.points[0].isApprox(Eigen::Vector3f(1, 2, 3)));
  EXPECT_TRUE(cloud.points[1].isApprox(Eigen::Vector3f(4, 5, -1)));
}

TEST(PointCloud, BadFilesThrow) {
  EXPECT_THROW(ReadPly(TestPath("does_not_exist.ply")), std::exception);

  const std::string truncated = TestPath("truncated.ply");
  WritePly(truncated, MakeCloud(false));
  std::filesystem::resize_file(truncated,
                               std::filesystem::file_size(truncated) - 5);
  EXPECT_THROW(ReadPly(truncated), std::exception);

  const std::string no_z = TestPath("no_z.ply");
  {
    std::ofstream file(no_z);
    file << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
         << "property float y\nend_header\n1 2\n";
  }
  EXPECT_THROW(ReadPly(no_z), std::exception);

  const std::string not_ply = TestPath("not_ply.ply");
  {
    std::ofstream file(not_ply);
    file << "hello\n";
  }
  EXPECT_THROW(ReadPly(not_ply), std::exception);
}

}  // namespace
}  // namespace dvp_eval
}  // namespace colmap
