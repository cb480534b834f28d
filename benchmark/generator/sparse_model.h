// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The sparse model SfM would have produced: exact poses and intrinsics, and
// 3D points with tracks only where features are findable.
#pragma once

#include "benchmark/generator/camera_path.h"
#include "benchmark/generator/scene.h"
#include "colmap/scene/reconstruction.h"

#include <cstdint>
#include <vector>

namespace colmap {
namespace dvp_bench {

struct SparseOptions {
  // Candidate points drawn (by random pixel) per view.
  int points_per_view = 150;
  int min_track_length = 3;
  // Albedo luminance change across 1 cm of surface a feature needs.
  double min_albedo_contrast = 0.08;
  // Views seeing the surface more obliquely than this do not match it.
  double max_view_angle_deg = 75.0;
  // Observations stay this far inside the image border, pixels.
  double border_px = 2.0;
  double keypoint_sigma = 0.0;
  uint64_t seed = 0;
};

// Whether `point` (on a surface with world normal `normal`) is seen by
// `view`: in front, inside the image border, not occluded, not grazing.
bool PointVisibleInView(const Scene& scene,
                        const CameraIntrinsics& camera,
                        const View& view,
                        const Eigen::Vector3d& point,
                        const Eigen::Vector3d& normal,
                        const SparseOptions& options,
                        Eigen::Vector2d* xy);

// Camera 1 (PINHOLE) shared by all images; image i has id i + 1 and the
// name views[i].name. All images are registered.
Reconstruction BuildSparseModel(const Scene& scene,
                                const CameraIntrinsics& camera,
                                const std::vector<View>& views,
                                const SparseOptions& options);

}  // namespace dvp_bench
}  // namespace colmap
