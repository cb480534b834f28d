// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Dense ground-truth point cloud: every surface point some view sees, thinned
// to one point per voxel.
#pragma once

#include "benchmark/generator/camera_path.h"
#include "benchmark/generator/renderer.h"
#include "colmap/util/ply.h"

#include <cstdint>
#include <vector>

namespace colmap {
namespace dvp_bench {

class GtPointCloud {
 public:
  explicit GtPointCloud(double voxel_size);

  // Back-projects the GT depth of a view (pixel centres) and keeps the first
  // point that falls into each voxel; views are added in order, so the
  // result is deterministic.
  void AddView(const CameraIntrinsics& camera,
               const View& view,
               const RenderedView& rendered);

  // x, y, z on the surface; nx, ny, nz the world normal facing the view
  // that contributed the point.
  const std::vector<PlyPoint>& Points() const { return points_; }

 private:
  bool Insert(uint64_t key);
  void Grow();

  double voxel_size_;
  std::vector<PlyPoint> points_;
  // Open addressing; 0 marks an empty slot (keys are never 0).
  std::vector<uint64_t> slots_;
  size_t num_used_ = 0;
};

}  // namespace dvp_bench
}  // namespace colmap
