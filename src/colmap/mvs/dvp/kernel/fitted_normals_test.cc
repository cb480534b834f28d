// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/fitted_normals.h"

#include <cmath>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

using testing::PlaneDepth;
using testing::TestIntrinsics;

constexpr int kW = 48, kH = 36;

float AngleDeg(Vec3 a, Vec3 b) {
  const float c = Dot(Normalized(a), Normalized(b));
  return std::acos(std::fmin(1.0f, std::fmax(-1.0f, c))) * 180.0f / kPi;
}

// A reproducible relative error in [-amplitude, amplitude] per pixel.
float Noise(int x, int y, float amplitude) {
  const uint32_t bits = MixBits(static_cast<uint32_t>(y * kW + x) * 2654435761u);
  return amplitude * (2.0f * (bits & 0xffff) / 65535.0f - 1.0f);
}

struct DepthMap {
  std::vector<float> data = std::vector<float>(kW * kH, 0.0f);
  ImageView View() const { return ImageView{data.data(), kW, kH}; }
  float& operator()(int x, int y) { return data[y * kW + x]; }
};

const Vec3 kTilted = Normalized(MakeVec3(0.5f, -0.3f, -1.0f));
const Vec3 kFacing = MakeVec3(0, 0, -1);

// n turned by `deg` degrees about the camera's x axis: a PatchMatch normal
// that is that far off.
Vec3 TurnedAboutX(Vec3 n, float deg) {
  const float a = deg * kPi / 180.0f;
  return Normalized(MakeVec3(n.x, std::cos(a) * n.y - std::sin(a) * n.z,
                             std::sin(a) * n.y + std::cos(a) * n.z));
}

Plane PlaneAt(Vec3 n, float depth) {
  Plane p;
  p.n = n;
  p.depth = depth;
  return p;
}

// A slanted plane seen with a wide lens (TestIntrinsics): depth changes by
// about 2 % a pixel, so a fixed depth tolerance around the centre would
// keep only a strip of the window; the pixel's own plane, 12 degrees off,
// still predicts the window.
TEST(DepthFittedNormal, RecoversANoisySlantedPlanesNormalThatItsPlaneMisses) {
  const Intrinsics K = TestIntrinsics(kW, kH);
  DepthMap depth;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      depth(x, y) = PlaneDepth(K, kTilted, 3.0f, x, y) * (1 + Noise(x, y, 0.002f));
    }
  }
  const Vec3 off = TurnedAboutX(kTilted, 12.0f);
  for (int y = 0; y < kH; y += 5) {
    for (int x = 0; x < kW; x += 5) {
      const Vec3 n = DepthFittedNormal(depth.View(), K, x, y, 1, PlaneAt(off, depth(x, y)));
      EXPECT_LT(AngleDeg(n, kTilted), 3.0f) << x << "," << y;
      EXPECT_LT(Dot(n, PixelRay(K, static_cast<float>(x), static_cast<float>(y))), 0.0f);
    }
  }
}

TEST(DepthFittedNormal, LeavesOutTheOtherSideOfADepthEdge) {
  const Intrinsics K = TestIntrinsics(kW, kH);
  DepthMap depth;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      // Left: the slanted plane about 3.5 m away; right: a wall facing the camera at 5 m.
      depth(x, y) = x < kW / 2 ? PlaneDepth(K, kTilted, 3.0f, x, y) : 5.0f;
    }
  }
  for (int x = kW / 2 - 2; x <= kW / 2 + 1; ++x) {
    const Vec3 truth = x < kW / 2 ? kTilted : kFacing;
    const Plane own = PlaneAt(TurnedAboutX(truth, 8.0f), depth(x, kH / 2));
    EXPECT_LT(AngleDeg(DepthFittedNormal(depth.View(), K, x, kH / 2, 1, own), truth), 0.5f) << x;
  }
}

TEST(DepthFittedNormal, KeepsThePlanesNormalWithoutDepthOrNeighbours) {
  const Intrinsics K = TestIntrinsics(kW, kH);
  DepthMap depth;
  const Plane own = PlaneAt(Normalized(MakeVec3(0.1f, 0.2f, -1.0f)), 2.0f);
  const Vec3 none = DepthFittedNormal(depth.View(), K, 10, 10, 1, own);
  EXPECT_EQ(none.x, own.n.x);
  EXPECT_EQ(none.z, own.n.z);
  // A short row of depth: too few samples on the surface for a fit.
  for (int x = 8; x < 8 + kFittedNormalMinSamples - 1; ++x) depth(x, 10) = 2.0f;
  const Vec3 few = DepthFittedNormal(depth.View(), K, 10, 10, 1, own);
  EXPECT_EQ(few.x, own.n.x);
  EXPECT_EQ(few.y, own.n.y);
}

TEST(DepthFittedNormal, SamplesStepPixelsApart) {
  const Intrinsics K = TestIntrinsics(kW, kH);
  DepthMap depth;
  // Depth only on every sixth row and column: a fit one pixel apart sees
  // the centre alone, one six pixels apart sees a window of them.
  for (int y = 0; y < kH; y += 6) {
    for (int x = 0; x < kW; x += 6) depth(x, y) = PlaneDepth(K, kTilted, 3.0f, x, y);
  }
  const Plane own = PlaneAt(TurnedAboutX(kTilted, 1.0f), depth(24, 18));
  EXPECT_EQ(DepthFittedNormal(depth.View(), K, 24, 18, 1, own).x, own.n.x);
  EXPECT_LT(AngleDeg(DepthFittedNormal(depth.View(), K, 24, 18, 6, own), kTilted), 0.2f);
}

TEST(FittedNormalStep, GrowsWithTheLongSide) {
  EXPECT_EQ(FittedNormalStep(256, 160), 1);
  EXPECT_EQ(FittedNormalStep(575, 400), 1);
  EXPECT_EQ(FittedNormalStep(768, 480), 2);
  EXPECT_EQ(FittedNormalStep(480, 768), 2);
  EXPECT_EQ(FittedNormalStep(1536, 1024), 4);
  EXPECT_EQ(FittedNormalStep(1, 1), 1);
}

TEST(NormalsToWrite, FitsOnlyWhenTheSwitchIsOn) {
  const Intrinsics K = TestIntrinsics(kW, kH);
  PassResult result;
  result.planes.resize(kW * kH);
  result.filtered_depth.resize(kW * kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const float d = PlaneDepth(K, kTilted, 3.0f, x, y);
      result.filtered_depth[y * kW + x] = d;
      result.planes[y * kW + x] = PlaneAt(TurnedAboutX(kTilted, 8.0f), d);
    }
  }
  KernelParams params;
  params.depth_fitted_normals = false;
  const Vec3 own = result.planes[0].n;
  for (const Vec3& n : NormalsToWrite(result, kW, kH, K, params, 1)) {
    ASSERT_EQ(n.z, own.z);
    ASSERT_EQ(n.x, own.x);
  }
  params.depth_fitted_normals = true;
  const std::vector<Vec3> fitted = NormalsToWrite(result, kW, kH, K, params, 2);
  for (size_t i = 0; i < fitted.size(); ++i) ASSERT_LT(AngleDeg(fitted[i], kTilted), 0.5f) << i;
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
