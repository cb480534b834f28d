// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/prior_planes.h"

#include <cmath>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

using testing::TestIntrinsics;

constexpr int kW = 40, kH = 30;

HostImage PlaneDepthMap(const Intrinsics& K, Vec3 n, float c) {
  HostImage depth;
  depth.width = kW;
  depth.height = kH;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      depth.data.push_back(
          -c / Dot(n, PixelRay(K, static_cast<float>(x), static_cast<float>(y))));
    }
  }
  return depth;
}

const Plane& At(const std::vector<Plane>& planes, int x, int y) { return planes[y * kW + x]; }

TEST(PlanesFromPriorDepth, RecoversATiltedPlanesNormalFacingTheCamera) {
  const Intrinsics K = TestIntrinsics(kW, kH);
  const Vec3 n = Normalized(MakeVec3(0.4f, -0.2f, -1.0f));
  const HostImage depth = PlaneDepthMap(K, n, 3.0f);
  const std::vector<Plane> planes = PlanesFromPriorDepth(depth, K);
  for (int y = 2; y < kH - 2; ++y) {
    for (int x = 2; x < kW - 2; ++x) {
      EXPECT_GT(Dot(At(planes, x, y).n, n), std::cos(0.5f * kPi / 180)) << x << "," << y;
      EXPECT_FLOAT_EQ(At(planes, x, y).depth, depth.data[y * kW + x]);
    }
  }
  // The border has no neighbour on one side: the prior's depth, no normal.
  EXPECT_EQ(Norm(At(planes, 0, 10).n), 0.0f);
  EXPECT_FLOAT_EQ(At(planes, 0, 10).depth, depth.data[10 * kW]);
}

TEST(PlanesFromPriorDepth, GivesNoNormalAcrossADepthJumpOrAHole) {
  const Intrinsics K = TestIntrinsics(kW, kH);
  HostImage depth = PlaneDepthMap(K, MakeVec3(0, 0, -1), 2.0f);
  for (int y = 0; y < kH; ++y) {
    for (int x = kW / 2; x < kW; ++x) depth.data[y * kW + x] = 4.0f;  // background
  }
  depth.data[5 * kW + 5] = 0;  // a hole in the prior
  const std::vector<Plane> planes = PlanesFromPriorDepth(depth, K);
  EXPECT_EQ(Norm(At(planes, kW / 2 - 1, 10).n), 0.0f);  // the edge itself
  EXPECT_EQ(Norm(At(planes, kW / 2 + 1, 10).n), 0.0f);
  EXPECT_LT(At(planes, kW / 2 - 4, 10).n.z, -0.999f);
  EXPECT_LT(At(planes, kW / 2 + 4, 10).n.z, -0.999f);
  EXPECT_EQ(Norm(At(planes, 7, 5).n), 0.0f);  // its neighbour 2 px away is the hole
  EXPECT_EQ(At(planes, 5, 5).depth, 0.0f);
}

TEST(PlanesFromPriorDepth, LeavesPlanesSeenTooCloseToEdgeOnWithoutNormal) {
  const Intrinsics K = TestIntrinsics(kW, kH);
  // Tilted 45 degrees: |cos| to the rays stays between 0.25 and 0.97 here.
  const HostImage depth = PlaneDepthMap(K, Normalized(MakeVec3(1.0f, 0.0f, -1.0f)), 3.0f);
  PriorPlaneOptions options;
  options.max_rel_jump = 1.0f;
  const std::vector<Plane> accepted = PlanesFromPriorDepth(depth, K, options);
  options.min_abs_cos = 0.99f;
  const std::vector<Plane> refused = PlanesFromPriorDepth(depth, K, options);
  for (int y = 2; y < kH - 2; ++y) {
    for (int x = 2; x < kW - 2; ++x) {
      EXPECT_GT(Norm(At(accepted, x, y).n), 0.99f);
      EXPECT_EQ(Norm(At(refused, x, y).n), 0.0f);
      EXPECT_GT(At(refused, x, y).depth, 0.0f);
    }
  }
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
