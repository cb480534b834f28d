// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Test fixture geometry: PINHOLE 64 x 48 views with focal length 50 and
// identity rotation at (x, 0, 0), looking at the plane z = 2. A world point
// (x, y, 2) lands in the view at x0 on column 25 * (x - x0) + 32, so views
// 0.2 m apart see the plane 5 columns apart.
#pragma once

#include "scene_io.h"

#include "colmap/scene/camera.h"

namespace colmap {
namespace dvp_eval {
namespace testing_scene {

constexpr int kWidth = 64;
constexpr int kHeight = 48;
constexpr double kFocal = 50.0;
constexpr double kPlaneZ = 2.0;

inline Camera MakeCamera() {
  return Camera::CreateFromModelName(1, "PINHOLE", kFocal, kWidth, kHeight);
}

inline Rigid3d CamFromWorldAt(const double x) {
  return Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(-x, 0, 0));
}

inline View MakeView(const std::string& name, const double x) {
  return View(name, MakeCamera(), CamFromWorldAt(x));
}

inline FloatMap PlaneDepth(const float depth = kPlaneZ) {
  FloatMap map(kWidth, kHeight, 1);
  map.Fill(depth);
  return map;
}

}  // namespace testing_scene
}  // namespace dvp_eval
}  // namespace colmap
