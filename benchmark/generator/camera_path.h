// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Calibrated pinhole views of a person walking the room: stations in front
// of the interesting objects, each with a few views side by side.
#pragma once

#include "benchmark/generator/primitives.h"
#include "benchmark/generator/scene.h"
#include "benchmark/generator/scene_options.h"

#include <string>
#include <vector>

#include <Eigen/Core>

namespace colmap {
namespace dvp_bench {

// COLMAP PINHOLE intrinsics. Image coordinates follow COLMAP's sparse
// model: the upper-left image corner is (0, 0), so pixel (col, row) is
// centred at (col + 0.5, row + 0.5).
struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;

  static CameraIntrinsics FromFov(int width, int height, double fov_deg);
};

struct View {
  std::string name;  // image file name, "view_000.png"
  int station = 0;
  // cam_from_world: x_cam = rotation * x_world + translation; camera x right,
  // y down, z forward (COLMAP).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d Center() const {
    return -rotation.transpose() * translation;
  }
  // World ray through image point (x, y); its unit direction d has camera
  // z component d_z, so a hit at ray distance t lies at depth t * d_z.
  Ray ImageRay(const CameraIntrinsics& camera,
               double x,
               double y,
               double* depth_per_distance) const;
  // Image point and depth of a world point; false behind the camera.
  bool Project(const CameraIntrinsics& camera,
               const Eigen::Vector3d& world,
               Eigen::Vector2d* xy,
               double* depth) const;
};

std::string ViewName(int index);

// Deterministic in options.seed; throws if the room leaves no free spot.
std::vector<View> MakeCameraPath(const Scene& scene,
                                 const SceneOptions& options);

}  // namespace dvp_bench
}  // namespace colmap
