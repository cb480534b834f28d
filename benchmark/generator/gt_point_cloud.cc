// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/gt_point_cloud.h"

#include "benchmark/generator/random.h"
#include "colmap/util/logging.h"

#include <cmath>

namespace colmap {
namespace dvp_bench {
namespace {

// 21 bits per axis: +-5 km at 5 mm voxels.
constexpr int64_t kAxisOffset = int64_t{1} << 20;

uint64_t VoxelKey(const Eigen::Vector3d& p, const double voxel_size) {
  uint64_t key = 0;
  for (int i = 0; i < 3; ++i) {
    const int64_t cell =
        static_cast<int64_t>(std::floor(p(i) / voxel_size)) + kAxisOffset;
    THROW_CHECK(cell >= 0 && cell < 2 * kAxisOffset)
        << "point outside the voxel grid";
    key = (key << 21) | static_cast<uint64_t>(cell);
  }
  return key | (uint64_t{1} << 63);
}

}  // namespace

GtPointCloud::GtPointCloud(const double voxel_size)
    : voxel_size_(voxel_size), slots_(uint64_t{1} << 16, 0) {
  THROW_CHECK_GT(voxel_size, 0.0);
}

void GtPointCloud::Grow() {
  std::vector<uint64_t> old;
  old.swap(slots_);
  slots_.assign(2 * old.size(), 0);
  num_used_ = 0;
  for (const uint64_t key : old) {
    if (key != 0) {
      Insert(key);
    }
  }
}

bool GtPointCloud::Insert(const uint64_t key) {
  if (2 * (num_used_ + 1) > slots_.size()) {
    Grow();
  }
  const size_t mask = slots_.size() - 1;
  for (size_t i = Mix64(key) & mask;; i = (i + 1) & mask) {
    if (slots_[i] == key) {
      return false;
    }
    if (slots_[i] == 0) {
      slots_[i] = key;
      ++num_used_;
      return true;
    }
  }
}

void GtPointCloud::AddView(const CameraIntrinsics& camera,
                           const View& view,
                           const RenderedView& rendered) {
  const size_t num_pixels = static_cast<size_t>(rendered.width) * rendered.height;
  const Eigen::Matrix3d world_from_cam = view.rotation.transpose();
  const Eigen::Vector3d center = view.Center();
  for (int row = 0; row < rendered.height; ++row) {
    for (int col = 0; col < rendered.width; ++col) {
      const size_t idx = static_cast<size_t>(row) * rendered.width + col;
      const double depth = rendered.depth[idx];
      if (depth <= 0.0) {
        continue;
      }
      const Eigen::Vector3d p_cam(depth * (col + 0.5 - camera.cx) / camera.fx,
                                  depth * (row + 0.5 - camera.cy) / camera.fy,
                                  depth);
      const Eigen::Vector3d p = world_from_cam * p_cam + center;
      if (!Insert(VoxelKey(p, voxel_size_))) {
        continue;
      }
      const Eigen::Vector3d n =
          world_from_cam * Eigen::Vector3d(rendered.normals[idx],
                                           rendered.normals[num_pixels + idx],
                                           rendered.normals[2 * num_pixels + idx]);
      PlyPoint point;
      point.x = static_cast<float>(p.x());
      point.y = static_cast<float>(p.y());
      point.z = static_cast<float>(p.z());
      point.nx = static_cast<float>(n.x());
      point.ny = static_cast<float>(n.y());
      point.nz = static_cast<float>(n.z());
      points_.push_back(point);
    }
  }
}

}  // namespace dvp_bench
}  // namespace colmap
