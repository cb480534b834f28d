// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Synthetic scenes for the priors' tests: planes seen by a pinhole camera,
// and a complete dense workspace built from them.
#pragma once

#include "colmap/mvs/dvp/priors/region_planes.h"
#include "colmap/mvs/dvp/util/grid.h"
#include "colmap/mvs/dvp/util/test_support.h"

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace colmap {
namespace mvs {
namespace dvp {
namespace testing {

// The size of the priors' test images (the corner scene's too).
constexpr int kWidth = 120;
constexpr int kHeight = 80;

// A 3D plane n . X = d in the camera frame (n unit, d > 0 in front).
struct Plane3D {
  Eigen::Vector3d n;
  double d;
};

PinholeIntrinsics PriorTestIntrinsics(int width = kWidth, int height = kHeight);

// Inverse depth of the plane at pixel index (x, y) (COLMAP pixel centre
// x + 0.5).
double PlaneInverseDepth(const Plane3D& plane,
                         const PinholeIntrinsics& intrinsics,
                         double x,
                         double y);

// Inverse depth of a scene in which pixel (x, y) sees planes[which(x, y)].
Grid<float> RenderInverseDepth(int width,
                               int height,
                               const PinholeIntrinsics& intrinsics,
                               const std::vector<Plane3D>& planes,
                               const std::function<int(int, int)>& which);

// Multiplies each value by (1 + N(0, sigma)), deterministically.
void AddRelativeNoise(Grid<float>* map, double sigma, unsigned seed);

// Expects `actual` to equal `expected` in size and values: a map read back
// as it was written.
template <typename T>
void ExpectSameGrid(const Grid<T>& actual, const Grid<T>& expected) {
  EXPECT_EQ(actual.width, expected.width);
  EXPECT_EQ(actual.height, expected.height);
  EXPECT_EQ(actual.data, expected.data);
}

// The indices of all pixels of a width x height image: a region that
// covers it.
std::vector<int> AllPixels(int width = kWidth, int height = kHeight);

// A room corner: two walls meeting at a vertical crease in the image centre,
// their normals 80 degrees apart, and no image edge between them.
struct CornerScene {
  int width = kWidth;
  int height = kHeight;
  PinholeIntrinsics intrinsics;
  std::vector<Plane3D> planes;
  int crease_x = 60;
  Grid<float> inverse_depth;  // true, metric
  Grid<float> gray;           // uniform with mild noise
};
CornerScene MakeCornerScene();

// Writes a dense workspace of `num_images` views of the corner scene (all
// from the same pose): images/view_<k>.png, sparse/ with one PINHOLE camera
// and `num_points` SfM points per image on the walls, and, if
// `mono_scale` > 0, mono_depth/view_<k>.npy holding the inverse depth as
// (w - mono_shift) / mono_scale at half resolution. With `shared_tracks`,
// every image observes the same points (one track through all images)
// instead of points of its own.
void WriteCornerWorkspace(const std::string& dir,
                          int num_images,
                          int num_points,
                          double mono_scale,
                          double mono_shift,
                          bool shared_tracks = false);

}  // namespace testing
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
