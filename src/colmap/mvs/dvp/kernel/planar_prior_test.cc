// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Failure (a) of the suite issue, at small size on the CPU backend: a view
// of one plain wall with a single poster. The poster is its own homogeneous
// area, so with edge-aligned anchors the wall has no anchor at all and stays
// unsolved away from the poster. The area fallback gives wall pixels anchors
// on the (coplanar) poster, and the planar prior pulls them to the anchors'
// plane, or to the wall's plane in the monocular depth where no anchor
// reaches.
#include <cmath>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

constexpr int kWidth = 128, kHeight = 96;

struct PosterWall {
  explicit PosterWall(float mono_error) {
    wall.n = Normalized(MakeVec3(0.15f, 0.05f, -1.0f));
    wall.c = 2.0f * -wall.n.z;
    // The poster covers the left quarter of the view.
    wall.poster_min_x = -1.1f;
    wall.poster_max_x = -0.45f;
    wall.poster_min_y = -0.4f;
    wall.poster_max_y = 0.4f;
    K = testing::TestIntrinsics(kWidth, kHeight);
    ref = testing::RenderPlane(wall, K, Rigid(), kWidth, kHeight, &ref_depth);
    sources = testing::RenderedSources(
        K, {MakeVec3(-0.3f, 0, 0), MakeVec3(0.3f, 0.05f, 0), MakeVec3(0, -0.25f, 0)},
        [&](const Rigid& T) { return testing::RenderPlane(wall, K, T, kWidth, kHeight); }, &srcs);
    // The prior's areas: the poster, the wall, and a boundary between them.
    labels.width = kWidth;
    labels.height = kHeight;
    labels.data.resize(kWidth * kHeight);
    poster.assign(kWidth * kHeight, 0);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const Vec3 X = ref_depth.data[y * kWidth + x] * PixelRay(K, x, y);
        poster[y * kWidth + x] = wall.OnPoster(X);
        labels.data[y * kWidth + x] = wall.OnPoster(X) ? 1.0f : 0.0f;
      }
    for (int y = 1; y + 1 < kHeight; ++y)
      for (int x = 1; x + 1 < kWidth; ++x) {
        const int i = y * kWidth + x;
        if (poster[i] != poster[i + 1] || poster[i] != poster[i + kWidth]) labels.data[i] = -1;
      }
    // An imperfect monocular depth: off by `mono_error` relative.
    mono_planes.resize(kWidth * kHeight);
    problem = testing::LabelledProblem(&ref, K, sources, &labels, 1.0f, 4.0f);
    mono_error_ = mono_error;
  }

  void UsePlanarPrior(float weight) {
    problem.params.anchor_area_fallback = true;
    problem.params.planar_prior_weight = weight;
    for (int i = 0; i < kWidth * kHeight; ++i) {
      mono_planes[i].n = wall.n;
      mono_planes[i].depth = ref_depth.data[i] * (1.0f + mono_error_);
    }
    problem.area_planes = &mono_planes;
  }

  // Share of plain-wall pixels (8 px from the border) within 1 % depth.
  double WallCorrect(const std::vector<Plane>& planes) const {
    int good = 0, total = 0;
    for (int y = 8; y < kHeight - 8; ++y)
      for (int x = 8; x < kWidth - 8; ++x) {
        const int i = y * kWidth + x;
        if (poster[i]) continue;
        good += std::fabs(planes[i].depth - ref_depth.data[i]) < 0.01f * ref_depth.data[i];
        ++total;
      }
    return static_cast<double>(good) / total;
  }

  testing::TexturedPlane wall;
  Intrinsics K;
  HostImage ref, ref_depth, labels;
  std::vector<HostImage> srcs;
  std::vector<PassSource> sources;
  std::vector<uint8_t> poster;
  std::vector<Plane> mono_planes;
  PassProblem problem;
  float mono_error_ = 0;
};

TEST(PlanarPrior, SolvesAPlainWallAroundACoplanarPoster) {
  auto backend = CreateCpuBackend(-1);
  PosterWall before(0.004f);
  const double unsolved = before.WallCorrect(backend->RunPass(before.problem).planes);
  PosterWall after(0.004f);
  after.UsePlanarPrior(0.3f);
  const double solved = after.WallCorrect(backend->RunPass(after.problem).planes);
  std::cout << "plain wall within 1 %: " << 100 * unsolved << " % without the planar prior, "
            << 100 * solved << " % with it" << std::endl;
  EXPECT_LT(unsolved, 0.3);
  EXPECT_GT(solved, 0.8);
}

TEST(PlanarPrior, OffLeavesTheResultUnchanged) {
  auto backend = CreateCpuBackend(2);
  PosterWall a(0.0f), b(0.0f);
  a.problem.params.planar_prior_weight = 0.0f;  // off, and the paper's anchors
  a.problem.params.anchor_area_fallback = false;
  b.UsePlanarPrior(0.0f);  // monocular planes given, but weight 0
  b.problem.params.anchor_area_fallback = false;
  const PassResult ra = backend->RunPass(a.problem);
  const PassResult rb = backend->RunPass(b.problem);
  ASSERT_EQ(ra.planes.size(), rb.planes.size());
  for (size_t i = 0; i < ra.planes.size(); ++i) {
    ASSERT_EQ(ra.planes[i].depth, rb.planes[i].depth) << i;
  }
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
