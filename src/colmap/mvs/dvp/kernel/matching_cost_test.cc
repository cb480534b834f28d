// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/matching_cost.h"

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

class MatchingCostTest : public ::testing::Test {
 protected:
  void SetUp() override {
    K = testing::TestIntrinsics(96, 72);
    src_from_ref = testing::TranslatedCamera(MakeVec3(0.2f, 0, 0));
    ref = testing::RenderPlane(plane, K, Rigid(), 96, 72);
    src = testing::RenderPlane(plane, K, src_from_ref, 96, 72);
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
  testing::TexturedPlane plane;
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

#if DVP_STORE_REF_SAMPLES
// The host's PatchCost reads the samples stored at gather time; the GPU's
// re-reads and reweighs them. They must agree to the bit, on patches that
// the labels and the prior surface thin out, at the image border, and
// warped partly out of the source, from plain source images and their
// bilinear quads.
TEST(PatchCost, StoredSamplesCostWhatRecomputedSamplesCost) {
  const int w = 48, h = 40;
  std::vector<float> image(w * h), labels(w * h), prior(w * h);
  Rng rng = Rng::ForPixel(7, 0, 0);
  for (int i = 0; i < w * h; ++i) {
    image[i] = rng.Uniform();
    labels[i] = static_cast<float>(static_cast<int>(3 * rng.Uniform())) - 1.0f;  // -1, 0, 1
    prior[i] = 0.5f + 0.2f * rng.Uniform();
  }
  const ImageView ref{image.data(), w, h};
  std::vector<float> src_data(image.rbegin(), image.rend());
  const ImageView src{src_data.data(), w, h};
  // The CPU backend's layout of the same source.
  std::vector<float> quad_data;
  const ImageView quads = MakeBilinearQuads(src, &quad_data);
  const Intrinsics K = testing::TestIntrinsics(w, h);
  int compared = 0, finite = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int x = static_cast<int>(w * rng.Uniform()), y = static_cast<int>(h * rng.Uniform());
    PatchSampling sampling =
        MakePatchSampling(ref, 0.2f, 5.0f, trial % 2 ? labels.data() : nullptr);
    if (trial % 3 == 0) KeepPatchToPriorSurface(&sampling, prior.data(), 0.1f, K.fx, x, y);
    RefPatch patch;
    GatherRefPatch(sampling, x, y, 5, trial % 4 ? 2 : 5, &patch, labels[y * w + x]);
    Plane plane;
    plane.depth = 1.0f + 2.0f * rng.Uniform();
    plane.n = Normalized(MakeVec3(rng.Uniform() - 0.5f, rng.Uniform() - 0.5f, -1.0f));
    const Rigid src_from_ref = testing::TranslatedCamera(
        MakeVec3(0.4f * (rng.Uniform() - 0.5f), 0.2f * (rng.Uniform() - 0.5f), 0));
    const Homography H =
        PlaneHomography(K, K, src_from_ref, plane.n, PlaneOffset(K, plane, x, y));
    const float stored = PatchCost(sampling, patch, src, H);
    const float recomputed = PatchCostRecomputed(sampling, patch, src, H);
    ASSERT_EQ(stored, recomputed) << "trial " << trial;
    ASSERT_EQ(PatchCost(sampling, patch, quads, H, true), recomputed) << "trial " << trial;
    ++compared;
    finite += stored < kMaxCost;
  }
  // Most patches are valid and land inside the source.
  EXPECT_EQ(compared, 400);
  EXPECT_GT(finite, 200);
}
#endif

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
