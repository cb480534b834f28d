// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/pixel_math.h"

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

TEST(PlaneHomography, MapsPlanePointsToTheirProjection) {
  const Intrinsics Kr{500, 520, 320, 240}, Ks{480, 470, 300, 250};
  Rigid T;
  // A small rotation about y and a translation.
  const float a = 0.1f;
  T.R.m[0] = std::cos(a); T.R.m[2] = std::sin(a);
  T.R.m[6] = -std::sin(a); T.R.m[8] = std::cos(a);
  T.t = MakeVec3(0.3f, -0.05f, 0.02f);
  Plane plane;
  plane.n = Normalized(MakeVec3(0.2f, -0.1f, -1.0f));
  plane.depth = 3.0f;
  const float c = PlaneOffset(Kr, plane, 100, 80);
  const Homography H = PlaneHomography(Kr, Ks, T, plane.n, c);
  for (float u : {0.0f, 150.0f, 400.0f}) {
    for (float v : {10.0f, 240.0f, 470.0f}) {
      const float d = DepthOnPlane(Kr, plane, 100, 80, u, v);
      ASSERT_GT(d, 0);
      const Vec3 X = d * PixelRay(Kr, u, v);
      EXPECT_NEAR(Dot(plane.n, X) + c, 0.0f, 1e-4f);
      float pu, pv, hu, hv;
      ASSERT_TRUE(ProjectPoint(Ks, Apply(T, X), &pu, &pv));
      ASSERT_TRUE(ApplyHomography(H, u, v, &hu, &hv));
      EXPECT_NEAR(hu, pu, 1e-2f);
      EXPECT_NEAR(hv, pv, 1e-2f);
    }
  }
}

TEST(SampleBilinear, InterpolatesAndRejectsOutside) {
  const float data[4] = {0, 1, 2, 3};
  const ImageView img{data, 2, 2};
  float v;
  ASSERT_TRUE(SampleBilinear(img, 0.5f, 0.5f, &v));
  EXPECT_FLOAT_EQ(v, 1.5f);
  ASSERT_TRUE(SampleBilinear(img, 1.0f, 0.0f, &v));
  EXPECT_FLOAT_EQ(v, 1.0f);
  EXPECT_FALSE(SampleBilinear(img, -0.01f, 0.5f, &v));
  EXPECT_FALSE(SampleBilinear(img, 1.01f, 0.5f, &v));
}

TEST(Rng, CounterBasedAndUniform) {
  Rng a = Rng::ForPixel(7, 1234, 3), b = Rng::ForPixel(7, 1234, 3), c = Rng::ForPixel(7, 1235, 3);
  double sum = 0;
  int same_as_neighbour = 0;
  for (int i = 0; i < 10000; ++i) {
    const float x = a.Uniform();
    EXPECT_EQ(x, b.Uniform());
    if (x == c.Uniform()) ++same_as_neighbour;
    ASSERT_GE(x, 0.0f);
    ASSERT_LT(x, 1.0f);
    sum += x;
  }
  EXPECT_NEAR(sum / 10000, 0.5, 0.02);
  EXPECT_LT(same_as_neighbour, 5);
}

TEST(RandomFacingNormal, AlwaysFacesTheCameraAndIsUnit) {
  Rng rng = Rng::ForPixel(1, 2, 3);
  const Vec3 ray = MakeVec3(0.3f, -0.2f, 1.0f);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 n = RandomFacingNormal(&rng, ray);
    EXPECT_LT(Dot(n, ray), 0.0f);
    EXPECT_NEAR(Norm(n), 1.0f, 1e-4f);
    const Vec3 p = PerturbNormal(&rng, n, 0.2f, ray);
    EXPECT_LT(Dot(p, ray), 0.0f);
    EXPECT_GE(Dot(p, n), std::cos(0.2f) - 1e-4f);
  }
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
