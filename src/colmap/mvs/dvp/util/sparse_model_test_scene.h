// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The small sparse model of the sparse-model readers' tests, and the file
// surgery that breaks it.
#pragma once

#include <filesystem>
#include <string>

#include "colmap/mvs/dvp/util/test_support.h"
#include "colmap/scene/reconstruction.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace testing {

// `num_images` images of camera `camera_id` seeing `num_points` points (each
// seen by every image), in a fresh folder named after `name`, as text or
// binary.
inline std::filesystem::path WriteSparseModel(const std::string& name, bool text,
                                              int num_images = 3, int num_points = 2,
                                              int camera_id = 1) {
  const std::filesystem::path dir = NewTestDir("sparse_model_" + name);
  Reconstruction rec;
  rec.AddCamera(Camera::CreateFromModelName(camera_id, "PINHOLE", 50, 64, 48));
  for (int i = 1; i <= num_images; ++i) {
    colmap::Image image;
    image.SetImageId(i);
    image.SetCameraId(camera_id);
    image.SetName("view" + std::to_string(i) + ".png");
    rec.AddImage(image);
    rec.RegisterImage(i);
    rec.Image(i).SetPoints2D(
        std::vector<Eigen::Vector2d>(num_points, Eigen::Vector2d(10, 10)));
  }
  for (int k = 0; k < num_points; ++k) {
    Track track;
    for (int i = 1; i <= num_images; ++i) track.AddElement(i, k);
    rec.AddPoint3D(Eigen::Vector3d(0, 0, 2 + k), track);
  }
  if (text) {
    rec.WriteText(dir.string());
  } else {
    rec.WriteBinary(dir.string());
  }
  return dir;
}

}  // namespace testing
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
