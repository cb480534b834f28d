// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/cross_view_alignment.h"

#include <cmath>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/priors/test_scenes.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 120;
// The monocular maps hold (1/z - kTrueShift) / kTrueScale.
constexpr double kTrueScale = 0.5;
constexpr double kTrueShift = 0.1;

// A plain wall n . X = 3 (world frame), tilted 40 degrees, seen by cameras
// that look along +z from `centre`.
testing::Plane3D WallInCamera(const Eigen::Vector3d& centre) {
  const double tilt = 40.0 * M_PI / 180.0;
  const Eigen::Vector3d n(std::sin(tilt), 0.0, std::cos(tilt));
  return {n, 3.0 - n.dot(centre)};
}

// A view at `centre`, its samples every 2 px, aligned by `scale`, `shift`.
CoarseView MakeView(const Eigen::Vector3d& centre, double scale, double shift) {
  CoarseView view;
  view.intrinsics = testing::PriorTestIntrinsics(kWidth, kHeight);
  view.translation = -centre;
  Grid<float> mono = testing::RenderInverseDepth(kWidth, kHeight, view.intrinsics,
                                                 {WallInCamera(centre)}, [](int, int) { return 0; });
  for (float& w : mono.data) w = static_cast<float>((w - kTrueShift) / kTrueScale);
  view.samples = SampleCoarse(mono, kWidth / 2, &view.step);
  view.alignment.success = true;
  view.alignment.scale = scale;
  view.alignment.shift = shift;
  return view;
}

// SfM points on a square of side `size` px around the image centre.
std::vector<DepthObservation> PointsOnSquare(const Eigen::Vector3d& centre, int size) {
  const PinholeIntrinsics k = testing::PriorTestIntrinsics(kWidth, kHeight);
  std::vector<DepthObservation> points;
  for (int y = (kHeight - size) / 2; y < (kHeight + size) / 2; y += std::max(1, size / 6)) {
    for (int x = (kWidth - size) / 2; x < (kWidth + size) / 2; x += std::max(1, size / 6)) {
      const double w = testing::PlaneInverseDepth(WallInCamera(centre), k, x, y);
      points.push_back({x + 0.5, y + 0.5, 1.0 / w});
    }
  }
  return points;
}

// The largest relative inverse-depth error of the view's map aligned by
// (scale, shift), over all its samples.
double MaxError(const CoarseView& view, const Eigen::Vector3d& centre, double scale, double shift) {
  double worst = 0;
  for (int v = 0; v < view.samples.height; ++v) {
    for (int u = 0; u < view.samples.width; ++u) {
      const double raw = view.samples(u, v);
      const double truth = kTrueScale * raw + kTrueShift;
      worst = std::max(worst, std::abs(scale * raw + shift - truth) / truth);
    }
  }
  return worst;
}

// View 0 sees the wall's poster only (a 12 px square of points): a scale 30 %
// too large, with the shift that still fits the poster, passes its points.
struct PosterScene {
  std::vector<CoarseView> views;
  std::vector<Eigen::Vector3d> centres = {
      Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.6, 0.1, -0.5), Eigen::Vector3d(-0.6, 0, -0.4)};
  PosterScene() {
    const double wrong_scale = 1.3 * kTrueScale;
    const double poster_raw =
        (1.0 / PointsOnSquare(centres[0], 12)[20].depth - kTrueShift) / kTrueScale;
    const double wrong_shift = kTrueScale * poster_raw + kTrueShift - wrong_scale * poster_raw;
    views.push_back(MakeView(centres[0], wrong_scale, wrong_shift));
    views[0].points = PointsOnSquare(centres[0], 12);
    for (size_t i = 1; i < centres.size(); ++i) {
      views.push_back(MakeView(centres[i], kTrueScale, kTrueShift));
    }
  }
};

TEST(CrossViewAlignment, OtherViewsFixWhatThePointsLeaveOpen) {
  const PosterScene scene;
  const CoarseView& view = scene.views[0];
  ASSERT_GT(MaxError(view, scene.centres[0], view.alignment.scale, view.alignment.shift), 0.05);
  const CrossViewFit fit = RefitAcrossViews(scene.views, 0, {0, 1, 2}, 1.0);
  EXPECT_EQ(fit.num_views, 2);
  EXPECT_GT(fit.num_samples, 1000);
  EXPECT_LT(MaxError(view, scene.centres[0], fit.scale, fit.shift), 0.002);
}

TEST(CrossViewAlignment, NoWeightOrNoAlignedNeighbourKeepsThePointsFit) {
  PosterScene scene;
  for (const double weight : {0.0, -1.0}) {
    const CrossViewFit fit = RefitAcrossViews(scene.views, 0, {1, 2}, weight);
    EXPECT_EQ(fit.scale, scene.views[0].alignment.scale);
    EXPECT_EQ(fit.num_samples, 0);
  }
  scene.views[1].alignment.success = false;
  scene.views[2].alignment.success = false;
  const CrossViewFit fit = RefitAcrossViews(scene.views, 0, {1, 2}, 1.0);
  EXPECT_EQ(fit.shift, scene.views[0].alignment.shift);
  EXPECT_EQ(fit.num_views, 0);
}

TEST(CrossViewAlignment, AWronglyAlignedNeighbourBarelyMovesAWellPointedView) {
  PosterScene scene;
  // View 0's points now cover the image: they fix scale and shift.
  scene.views[0].points = PointsOnSquare(scene.centres[0], 100);
  scene.views[0].alignment.scale = kTrueScale;
  scene.views[0].alignment.shift = kTrueShift;
  scene.views[1].alignment.scale = 1.2 * kTrueScale;  // 20 % off, everywhere
  const CrossViewFit fit = RefitAcrossViews(scene.views, 0, {1}, 1.0);
  EXPECT_GT(fit.num_samples, 1000);
  EXPECT_LT(MaxError(scene.views[0], scene.centres[0], fit.scale, fit.shift), 0.01);
}

TEST(CrossViewAlignment, SampleCoarseKeepsAtMostTheAskedSamples) {
  Grid<float> map(161, 80, 2.0f);
  map(0, 0) = std::nanf("");
  int step = 0;
  const Grid<float> samples = SampleCoarse(map, 40, &step);
  EXPECT_EQ(step, 5);
  EXPECT_EQ(samples.width, 32);
  EXPECT_EQ(samples.height, 16);
  EXPECT_FLOAT_EQ(samples(1, 1), 2.0f);
}

// Image 1 shares 4 points with image 3, 2 with image 2 and 1 with image 4.
TEST(CrossViewAlignment, NeighboursAreTheImagesSharingTheMostPoints) {
  Reconstruction rec;
  rec.AddCamera(Camera::CreateFromModelName(1, "PINHOLE", 50, 64, 48));
  for (int i = 1; i <= 4; ++i) {
    colmap::Image image;
    image.SetImageId(i);
    image.SetCameraId(1);
    image.SetName("view" + std::to_string(i) + ".png");
    rec.AddImage(image);
    rec.RegisterImage(i);
    rec.Image(i).SetPoints2D(std::vector<Eigen::Vector2d>(6, Eigen::Vector2d(10, 10)));
  }
  for (int k = 0; k < 6; ++k) {
    Track track;
    track.AddElement(1, k);
    if (k < 4) track.AddElement(3, k);
    if (k >= 4) track.AddElement(2, k);
    if (k == 5) track.AddElement(4, k);
    rec.AddPoint3D(Eigen::Vector3d(0, 0, 2 + k), track);
  }
  const CompactSparseModel model =
      CompactFromReconstruction(rec, SparseModelParts::kWithObservations);
  // The image ids of the views most overlapping image `id`'s.
  const auto most_overlapping = [&](image_t id, int max_images) {
    int view = 0;
    while (model.view_observations[view].image_id != id) ++view;
    std::vector<image_t> ids;
    for (const int other : MostOverlappingViews(model, view, max_images)) {
      ids.push_back(model.view_observations[other].image_id);
    }
    return ids;
  };
  EXPECT_EQ(most_overlapping(1, 8), (std::vector<image_t>{3, 2, 4}));
  EXPECT_EQ(most_overlapping(1, 2), (std::vector<image_t>{3, 2}));
  EXPECT_EQ(most_overlapping(4, 8), (std::vector<image_t>{1, 2}));
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
