// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/epipolar.h"

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

Rigid RandomPose(Rng* rng) {
  const float a = 0.3f * (rng->Uniform() - 0.5f), b = 0.3f * (rng->Uniform() - 0.5f);
  Rigid T;
  const float ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  // R = Ry(a) * Rx(b)
  const float Ry[9] = {ca, 0, sa, 0, 1, 0, -sa, 0, ca};
  const float Rx[9] = {1, 0, 0, 0, cb, -sb, 0, sb, cb};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      float s = 0;
      for (int m = 0; m < 3; ++m) s += Ry[3 * i + m] * Rx[3 * m + k];
      T.R.m[3 * i + k] = s;
    }
  T.t = MakeVec3(0.8f * (rng->Uniform() - 0.5f), 0.3f * (rng->Uniform() - 0.5f),
                 0.2f * (rng->Uniform() - 0.5f));
  return T;
}

// Shifted depths project to the requested pixel distance along the epipolar
// line, on the side of larger depths for positive shifts.
TEST(EpipolarShiftDepth, EndPointsLieAtTheRequestedDistance) {
  Rng rng = Rng::ForPixel(3, 4, 5);
  const Intrinsics Kr{600, 600, 320, 240}, Ks{580, 590, 330, 235};
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Rigid T = RandomPose(&rng);
    const float u = 640 * rng.Uniform(), v = 480 * rng.Uniform();
    const float depth = 1.0f + 5.0f * rng.Uniform();
    const EpipolarRay e = MakeEpipolarRay(Kr, Ks, T, u, v);
    float u0, v0;
    if (!EpipolarPoint(e, depth, &u0, &v0)) continue;
    for (float shift : {-5.0f, -1.0f, 1.0f, 5.0f}) {
      const float d = EpipolarShiftDepth(e, depth, shift);
      if (d < 0) continue;
      float u1, v1;
      ASSERT_TRUE(EpipolarPoint(e, d, &u1, &v1));
      EXPECT_NEAR(std::hypot(u1 - u0, v1 - v0), std::fabs(shift), 0.05f);
      EXPECT_EQ(d > depth, shift > 0);
      ++checked;
    }
  }
  EXPECT_GT(checked, 600);
}

TEST(ReprojectionError, ZeroForConsistentDepthsAndLargeForWrongOnes) {
  const Intrinsics K{100, 100, 32, 24};
  Rigid src_from_ref;
  src_from_ref.t = MakeVec3(-0.3f, 0, 0);
  Rigid ref_from_src;
  ref_from_src.t = MakeVec3(0.3f, 0, 0);
  // Source sees the fronto-parallel plane z = 2 too.
  std::vector<float> depth(64 * 48, 2.0f);
  const ImageView src_depth{depth.data(), 64, 48};
  float sd, pd;
  EXPECT_NEAR(ReprojectionError(K, K, src_from_ref, ref_from_src, src_depth, 40, 20, 2.0f, &sd, &pd),
              0.0f, 1e-3f);
  EXPECT_FLOAT_EQ(sd, 2.0f);
  EXPECT_GT(ReprojectionError(K, K, src_from_ref, ref_from_src, src_depth, 40, 20, 2.5f, &sd, &pd),
            2.0f);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
