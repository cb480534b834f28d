// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Point clouds as PLY files: the GT cloud of a generated scene and the fused
// cloud of `colmap stereo_fusion`.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace colmap {
namespace dvp_eval {

struct PointCloud {
  std::vector<Eigen::Vector3f> points;
  // Empty, or one unit normal per point.
  std::vector<Eigen::Vector3f> normals;

  size_t Size() const { return points.size(); }
  bool HasNormals() const {
    return !normals.empty() && normals.size() == points.size();
  }
};

enum class PlyFormat { kBinaryLittleEndian, kBinaryBigEndian, kAscii };

// Reads the "vertex" element of any PLY file: ascii or binary of either byte
// order, any scalar property types, any property order, other elements and
// list properties skipped. Needs x, y, z; takes nx, ny, nz when present.
// Throws std::invalid_argument naming the file on malformed input.
PointCloud ReadPly(const std::string& path);

// Writes x y z [nx ny nz] as float32, atomically (path.tmp, then rename).
void WritePly(const std::string& path,
              const PointCloud& cloud,
              PlyFormat format = PlyFormat::kBinaryLittleEndian);

}  // namespace dvp_eval
}  // namespace colmap
