// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Regression test for patches/0001-undistorter-rescale-undistorted-cameras.
//
// COLMAP 3.10's image_undistorter --max_image_size resized the images of
// PINHOLE cameras but wrote the cameras at full size, so patch_match_stereo
// failed with "Check failed: width_ == bitmap_.Width()".

#include "colmap/image/undistortion.h"
#include "colmap/scene/reconstruction.h"
#include "colmap/sensor/bitmap.h"
#include "colmap/util/misc.h"

#include <filesystem>

#include <gtest/gtest.h>

namespace colmap {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 200;
constexpr int kMaxImageSize = 160;

Reconstruction MakePinholeReconstruction() {
  Reconstruction reconstruction;
  Camera camera = Camera::CreateFromModelName(1, "PINHOLE", 300, kWidth, kHeight);
  reconstruction.AddCamera(camera);
  for (image_t image_id = 1; image_id <= 2; ++image_id) {
    Image image;
    image.SetImageId(image_id);
    image.SetCameraId(1);
    image.SetName("image" + std::to_string(image_id) + ".png");
    image.SetPoints2D({Eigen::Vector2d(100, 50), Eigen::Vector2d(300, 190)});
    reconstruction.AddImage(image);
    reconstruction.RegisterImage(image_id);
  }
  return reconstruction;
}

TEST(UndistortReconstruction, RescalesPinholeCamerasToMaxImageSize) {
  Reconstruction reconstruction = MakePinholeReconstruction();
  UndistortCameraOptions options;
  options.max_image_size = kMaxImageSize;
  UndistortReconstruction(options, &reconstruction);

  const Camera& camera = reconstruction.Camera(1);
  EXPECT_EQ(camera.width, kMaxImageSize);
  EXPECT_EQ(camera.height, kMaxImageSize * kHeight / kWidth);
  EXPECT_NEAR(camera.FocalLengthX(), 150.0, 1e-9);
  // Keypoints follow the camera, or triangulation in the dense model breaks.
  const Image& image = reconstruction.Image(1);
  EXPECT_NEAR(image.Point2D(0).xy.x(), 50.0, 1e-6);
  EXPECT_NEAR(image.Point2D(0).xy.y(), 25.0, 1e-6);
}

TEST(COLMAPUndistorter, DenseCamerasMatchDenseImages) {
  const std::filesystem::path root =
      std::filesystem::path(::testing::TempDir()) / "undistorter_rescale_test";
  std::filesystem::remove_all(root);
  const auto image_dir = root / "images";
  const auto dense_dir = root / "dense";
  std::filesystem::create_directories(image_dir);
  std::filesystem::create_directories(dense_dir);

  Reconstruction reconstruction = MakePinholeReconstruction();
  for (const auto& [image_id, image] : reconstruction.Images()) {
    Bitmap bitmap;
    bitmap.Allocate(kWidth, kHeight, /*as_rgb=*/true);
    bitmap.Fill(BitmapColor<uint8_t>(80, 120, 160));
    ASSERT_TRUE(bitmap.Write((image_dir / image.Name()).string()));
  }

  UndistortCameraOptions options;
  options.max_image_size = kMaxImageSize;
  COLMAPUndistorter undistorter(options, reconstruction, image_dir.string(),
                                dense_dir.string());
  undistorter.Run();

  Reconstruction dense;
  dense.Read((dense_dir / "sparse").string());
  for (const auto& [image_id, image] : dense.Images()) {
    Bitmap bitmap;
    ASSERT_TRUE(bitmap.Read((dense_dir / "images" / image.Name()).string()));
    const Camera& camera = dense.Camera(image.CameraId());
    EXPECT_EQ(camera.width, static_cast<size_t>(bitmap.Width())) << image.Name();
    EXPECT_EQ(camera.height, static_cast<size_t>(bitmap.Height())) << image.Name();
  }
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace colmap
