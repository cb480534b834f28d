// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/area_planes.h"

#include <cmath>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/pixel_update.h"
#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

using testing::PlaneDepth;
using testing::TestIntrinsics;

constexpr int kW = 80, kH = 60;

// Three areas: a tilted plane (left), a fronto-parallel one (right), and a
// broken one (bottom rows: two depths) that is no plane.
struct AreaScene {
  AreaScene() : K(TestIntrinsics(kW, kH)) {
    labels.width = depth.width = kW;
    labels.height = depth.height = kH;
    labels.data.assign(kW * kH, -1.0f);
    depth.data.assign(kW * kH, 0.0f);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const int i = y * kW + x;
        if (y >= 45) {
          labels.data[i] = 2;
          depth.data[i] = x < kW / 2 ? 2.0f : 3.5f;
        } else if (x < 38) {
          labels.data[i] = 0;
          depth.data[i] = PlaneDepth(K, tilted, 2.5f, x, y);
        } else if (x > 41) {
          labels.data[i] = 1;
          depth.data[i] = 3.0f;
        }
      }
  }
  Intrinsics K;
  Vec3 tilted = Normalized(MakeVec3(0.4f, -0.2f, -1.0f));
  HostImage labels, depth;
};

TEST(AreaPriorPlanes, FitsEachAreaAndRejectsBrokenOnes) {
  AreaScene scene;
  // A few wild pixels (a thin object the monocular map saw) do not tilt it.
  scene.depth.data[10 * kW + 10] = 0.5f;
  scene.depth.data[11 * kW + 12] = 9.0f;
  const std::vector<Plane> planes =
      AreaPriorPlanes(scene.labels, scene.depth, scene.K, AreaPlaneOptions());
  ASSERT_EQ(planes.size(), static_cast<size_t>(kW * kH));
  const Plane& left = planes[20 * kW + 15];
  EXPECT_NEAR(left.depth, PlaneDepth(scene.K, scene.tilted, 2.5f, 15, 20), 1e-3f);
  EXPECT_GT(Dot(left.n, scene.tilted), 0.999f);
  // The outlier pixel itself gets its area's plane.
  EXPECT_NEAR(planes[10 * kW + 10].depth, PlaneDepth(scene.K, scene.tilted, 2.5f, 10, 10), 1e-3f);
  const Plane& right = planes[20 * kW + 60];
  EXPECT_NEAR(right.depth, 3.0f, 1e-3f);
  EXPECT_GT(-right.n.z, 0.999f);
  // Boundary pixels and the broken area: none.
  EXPECT_LE(planes[20 * kW + 40].depth, 0.0f);
  EXPECT_LE(planes[50 * kW + 10].depth, 0.0f);
}

TEST(AreaPriorPlanes, SmallAreasGetNone) {
  AreaScene scene;
  AreaPlaneOptions options;
  options.min_pixels = 100000;
  for (const Plane& plane : AreaPriorPlanes(scene.labels, scene.depth, scene.K, options)) {
    EXPECT_LE(plane.depth, 0.0f);
  }
}

TEST(PriorPenalty, GrowsWithDepthAndNormalDistanceUpToTheWeight) {
  KernelParams p;
  p.planar_prior_weight = 0.3f;
  Plane prior;
  prior.depth = 2.0f;
  Plane none;
  none.depth = -1.0f;
  EXPECT_EQ(PriorPenalty(p, none, prior), 0.0f);
  EXPECT_NEAR(PriorPenalty(p, prior, prior), 0.0f, 1e-6f);
  Plane near = prior, far = prior;
  near.depth = 2.0f * (1 + p.planar_prior_depth_sigma);
  far.depth = 3.0f;
  // One sigma: weight * (1 - exp(-1/2)).
  EXPECT_NEAR(PriorPenalty(p, prior, near), 0.3f * (1 - std::exp(-0.5f)), 1e-4f);
  EXPECT_NEAR(PriorPenalty(p, prior, far), 0.3f, 1e-4f);
  Plane tilted = prior;
  tilted.n = Normalized(MakeVec3(0.5f, 0, -1));
  EXPECT_GT(PriorPenalty(p, prior, tilted), PriorPenalty(p, prior, near));
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
