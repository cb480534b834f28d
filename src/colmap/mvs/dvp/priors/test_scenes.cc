// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/test_scenes.h"

#include "colmap/mvs/dvp/priors/mono_depth.h"
#include "colmap/mvs/dvp/priors/prior_io.h"
#include "colmap/mvs/dvp/util/npy_file.h"
#include "colmap/scene/reconstruction.h"
#include "colmap/util/logging.h"

#include <cmath>
#include <filesystem>
#include <random>

namespace colmap {
namespace mvs {
namespace dvp {
namespace testing {

PinholeIntrinsics PriorTestIntrinsics(const int width, const int height) {
  PinholeIntrinsics intrinsics;
  intrinsics.fx = 100;
  intrinsics.fy = 100;
  intrinsics.cx = 0.5 * width;
  intrinsics.cy = 0.5 * height;
  return intrinsics;
}

double PlaneInverseDepth(const Plane3D& plane,
                         const PinholeIntrinsics& intrinsics,
                         const double x,
                         const double y) {
  const Eigen::Vector3d ray((x + 0.5 - intrinsics.cx) / intrinsics.fx,
                            (y + 0.5 - intrinsics.cy) / intrinsics.fy, 1.0);
  return plane.n.dot(ray) / plane.d;
}

Grid<float> RenderInverseDepth(const int width,
                               const int height,
                               const PinholeIntrinsics& intrinsics,
                               const std::vector<Plane3D>& planes,
                               const std::function<int(int, int)>& which) {
  Grid<float> w(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      w(x, y) = static_cast<float>(
          PlaneInverseDepth(planes.at(which(x, y)), intrinsics, x, y));
    }
  }
  return w;
}

void AddRelativeNoise(Grid<float>* map, const double sigma,
                      const unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (float& value : map->data) {
    value = static_cast<float>(value * (1.0 + noise(rng)));
  }
}

std::vector<int> AllPixels(const int width, const int height) {
  std::vector<int> pixels(width * height);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<int>(i);
  return pixels;
}

CornerScene MakeCornerScene() {
  CornerScene scene;
  scene.intrinsics = PriorTestIntrinsics(scene.width, scene.height);
  // Both walls contain the vertical line X = 0, Z = 2 (the crease, seen at
  // the image centre); their normals are +-40 degrees about the y axis.
  const double angle = 40.0 * M_PI / 180.0;
  for (const double sign : {-1.0, 1.0}) {
    Plane3D plane;
    plane.n = Eigen::Vector3d(sign * std::sin(angle), 0, std::cos(angle));
    plane.d = 2.0 * std::cos(angle);
    scene.planes.push_back(plane);
  }
  const int crease_x = scene.crease_x;
  scene.inverse_depth = RenderInverseDepth(
      scene.width, scene.height, scene.intrinsics, scene.planes,
      [crease_x](int x, int) { return x < crease_x ? 0 : 1; });
  scene.gray = Grid<float>(scene.width, scene.height, 128.0f);
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.5f);
  for (float& value : scene.gray.data) value += noise(rng);
  return scene;
}

namespace {

namespace fs = std::filesystem;

// The 3D point that observation xy of the corner scene sees, on its wall.
Eigen::Vector3d CornerPoint(const CornerScene& scene, const Eigen::Vector2d& xy) {
  const int plane = xy.x() < scene.crease_x ? 0 : 1;
  const double w =
      PlaneInverseDepth(scene.planes[plane], scene.intrinsics, xy.x() - 0.5, xy.y() - 0.5);
  const Eigen::Vector3d ray((xy.x() - scene.intrinsics.cx) / scene.intrinsics.fx,
                            (xy.y() - scene.intrinsics.cy) / scene.intrinsics.fy, 1.0);
  return Eigen::Vector3d(ray / w);
}

// mono_depth/<name without .png>.npy: the scene's inverse depth as
// (w - shift) / scale at half resolution.
void WriteCornerMonoDepth(const std::string& dir, const CornerScene& scene,
                          const std::string& stem, double scale, double shift) {
  Grid<float> mono(scene.width / 2, scene.height / 2);
  for (int y = 0; y < mono.height; ++y) {
    for (int x = 0; x < mono.width; ++x) {
      // Half resolution: pixel (x, y) covers full-resolution pixels
      // 2x..2x+1, so its centre is at full-resolution index 2x + 0.5.
      const int plane = 2 * x + 1 < scene.crease_x ? 0 : 1;
      const double w =
          PlaneInverseDepth(scene.planes[plane], scene.intrinsics, 2 * x + 0.5, 2 * y + 0.5);
      mono(x, y) = static_cast<float>((w - shift) / scale);
    }
  }
  fs::create_directories(fs::path(dir) / "mono_depth");
  WriteNpy((fs::path(dir) / "mono_depth" / (stem + ".npy")).string(), mono);
}

Grid<uint8_t> CornerImage(const CornerScene& scene) {
  Grid<uint8_t> image(scene.width, scene.height);
  for (size_t i = 0; i < image.data.size(); ++i) {
    image.data[i] = static_cast<uint8_t>(std::lround(scene.gray.data[i]));
  }
  return image;
}

}  // namespace

void WriteCornerWorkspace(const std::string& dir,
                          const int num_images,
                          const int num_points,
                          const double mono_scale,
                          const double mono_shift,
                          const bool shared_tracks) {
  const CornerScene scene = MakeCornerScene();
  for (const char* folder : {"images", "sparse", "stereo"}) {
    fs::create_directories(fs::path(dir) / folder);
  }
  Reconstruction reconstruction;
  reconstruction.AddCamera(Camera::CreateFromModelName(
      1, "PINHOLE", scene.intrinsics.fx, scene.width, scene.height));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(2.0, scene.width - 2.0);
  std::uniform_real_distribution<double> v(2.0, scene.height - 2.0);
  std::vector<Eigen::Vector2d> points2D;
  for (int k = 0; k < num_images; ++k) {
    const std::string stem = "view_" + std::to_string(k);
    WriteGrayPng((fs::path(dir) / "images" / (stem + ".png")).string(), CornerImage(scene));
    Image image;
    image.SetImageId(k + 1);
    image.SetCameraId(1);
    image.SetName(stem + ".png");
    if (k == 0 || !shared_tracks) {
      points2D.clear();
      for (int i = 0; i < num_points; ++i) points2D.emplace_back(u(rng), v(rng));
    }
    image.SetPoints2D(points2D);
    reconstruction.AddImage(image);
    reconstruction.RegisterImage(k + 1);
    for (int i = 0; i < num_points && !shared_tracks; ++i) {
      Track track;
      track.AddElement(k + 1, i);
      reconstruction.AddPoint3D(CornerPoint(scene, points2D[i]), track);
    }
    if (mono_scale > 0) WriteCornerMonoDepth(dir, scene, stem, mono_scale, mono_shift);
  }
  for (int i = 0; i < num_points && shared_tracks; ++i) {
    Track track;
    for (int k = 0; k < num_images; ++k) track.AddElement(k + 1, i);
    reconstruction.AddPoint3D(CornerPoint(scene, points2D[i]), track);
  }
  reconstruction.Write((fs::path(dir) / "sparse").string());
}

}  // namespace testing
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
