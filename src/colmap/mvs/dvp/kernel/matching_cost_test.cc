// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/matching_cost.h"

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

using testing::RenderPlane;
using testing::TestIntrinsics;
using testing::TexturedPlane;
using testing::TranslatedCamera;

class MatchingCostTest : public ::testing::Test {
 protected:
  void SetUp() override {
    K = TestIntrinsics(96, 72);
    src_from_ref = TranslatedCamera(MakeVec3(0.2f, 0, 0));
    ref = RenderPlane(plane, K, Rigid(), 96, 72);
    src = RenderPlane(plane, K, src_from_ref, 96, 72);
  }
  float Cost(float depth, int step) const {
    const PatchSampling sampling =
        MakePatchSampling(ImageView{ref.data.data(), 96, 72}, 0.2f, 5.0f);
    RefPatch patch;
    GatherRefPatch(sampling, 48, 36, 5, step, &patch);
    Plane p;
    p.depth = depth;
    const Homography H =
        PlaneHomography(K, K, src_from_ref, p.n, PlaneOffset(K, p, 48, 36));
    return PatchCost(sampling, patch, ImageView{src.data.data(), 96, 72}, H);
  }
  TexturedPlane plane;
  Intrinsics K;
  Rigid src_from_ref;
  HostImage ref, src;
};

TEST_F(MatchingCostTest, TrueDepthMatchesWrongDepthDoesNot) {
  for (int step : {2, 5}) {
    EXPECT_LT(Cost(2.0f, step), 0.05f) << "step " << step;
    EXPECT_GT(Cost(2.8f, step), 0.3f) << "step " << step;
  }
}

TEST_F(MatchingCostTest, TexturelessPatchHasMaximalCost) {
  plane.amplitude = 0;
  SetUp();
  EXPECT_EQ(Cost(2.0f, 2), kMaxCost);
}

TEST_F(MatchingCostTest, PatchLeavingTheSourceImageHasMaximalCost) {
  // At 0.2 m depth the 0.2 m baseline moves the patch far out of the image.
  EXPECT_EQ(Cost(0.2f, 2), kMaxCost);
}

TEST(GatherRefPatch, SamplesEveryOtherRowAndColumn) {
  std::vector<float> data(21 * 21);
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<float>(i % 7) / 7.0f;
  const PatchSampling sampling = MakePatchSampling(ImageView{data.data(), 21, 21}, 0.2f, 5.0f);
  RefPatch patch;
  GatherRefPatch(sampling, 10, 10, 5, 2, &patch);
  EXPECT_EQ(patch.n1, 5);  // offsets -4, -2, 0, 2, 4
  GatherRefPatch(sampling, 10, 10, 5, 5, &patch);
  EXPECT_EQ(patch.n1, 3);  // offsets -5, 0, 5
  EXPECT_TRUE(patch.valid);
}

// Area-aware patches: a plain pixel beside a textured area of another
// label has no texture of its own once the other area's samples are left
// out; samples of its own area and of no area (-1) still count.
TEST(GatherRefPatch, LabelsConfineThePatchToItsArea) {
  const int w = 21, h = 21;
  std::vector<float> data(w * h, 0.5f), labels(w * h, 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < 8; ++x) {
      data[y * w + x] = 0.5f + 0.08f * ((x + 3 * y) % 4);  // textured, area 1
      labels[y * w + x] = 1.0f;
    }
  const ImageView ref{data.data(), w, h};
  RefPatch patch;
  GatherRefPatch(MakePatchSampling(ref, 0.2f, 5.0f), 9, 10, 5, 2, &patch);
  EXPECT_TRUE(patch.valid);  // borrows the texture across the edge
  const PatchSampling confined = MakePatchSampling(ref, 0.2f, 5.0f, labels.data());
  GatherRefPatch(confined, 9, 10, 5, 2, &patch, 0.0f);
  EXPECT_FALSE(patch.valid);
  // The textured side's boundary column as no area: it counts again.
  for (int y = 0; y < h; ++y) labels[y * w + 7] = -1.0f;
  GatherRefPatch(confined, 9, 10, 5, 2, &patch, 0.0f);
  EXPECT_TRUE(patch.valid);
  // A boundary pixel (label -1) is confined to nothing.
  GatherRefPatch(confined, 9, 10, 5, 2, &patch, -1.0f);
  EXPECT_TRUE(patch.valid);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
