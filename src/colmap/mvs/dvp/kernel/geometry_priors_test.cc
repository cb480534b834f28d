// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/geometry_priors.h"

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/pixel_update.h"
#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Random source cameras around the reference, looking roughly the same way.
std::vector<SourceView> RandomViews(Rng* rng, int n) {
  std::vector<SourceView> views(n);
  for (auto& v : views) {
    const Vec3 c = MakeVec3(2.0f * (rng->Uniform() - 0.5f), 1.0f * (rng->Uniform() - 0.5f),
                            0.6f * (rng->Uniform() - 0.5f));
    v = testing::TranslatedSource<SourceView>(Intrinsics{500, 500, 320, 240}, c);
  }
  return views;
}

// Property test: sampled normals never face away from a camera that sees
// the point, whatever the poses.
TEST(SampleVisibleNormal, NeverFacesAwayFromAVisibleCamera) {
  Rng rng = Rng::ForPixel(11, 12, 13);
  int constrained = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<SourceView> views = RandomViews(&rng, 1 + static_cast<int>(6 * rng.Uniform()));
    PassContext ctx;
    ctx.views = views.data();
    ctx.num_views = static_cast<int>(views.size());
    const Vec3 X = MakeVec3(2.0f * (rng.Uniform() - 0.5f), rng.Uniform() - 0.5f,
                            1.0f + 4.0f * rng.Uniform());
    const uint32_t mask = (1u << ctx.num_views) - 1;
    for (int s = 0; s < 50; ++s) {
      const Vec3 n = SampleVisibleNormal(ctx, &rng, X, mask);
      EXPECT_NEAR(Norm(n), 1.0f, 1e-4f);
      EXPECT_LE(Dot(n, X), 0.0f);
      for (const SourceView& v : views) EXPECT_LE(Dot(n, X - SourceCentre(v)), 1e-5f);
      EXPECT_TRUE(NormalFacesViews(ctx, n, X, mask));
    }
    // Unconstrained reference-hemisphere samples often violate some view:
    // the constraint is not vacuous.
    for (int s = 0; s < 50; ++s) {
      constrained += !NormalFacesViews(ctx, RandomFacingNormal(&rng, X), X, mask);
    }
  }
  EXPECT_GT(constrained, 100);
}

TEST(EpipolarDepthIntervals, OrderStatisticsAcrossViews) {
  Rng rng = Rng::ForPixel(1, 2, 3);
  std::vector<SourceView> views = RandomViews(&rng, 5);
  PassContext ctx;
  ctx.K = Intrinsics{500, 500, 320, 240};
  ctx.views = views.data();
  ctx.num_views = 5;
  const float u = 300, v = 200, depth = 3.0f;
  DepthIntervals iv;
  ASSERT_TRUE(EpipolarDepthIntervals(ctx, u, v, depth, 0b11111u, 1.0f, 4.0f, 3, &iv));
  EXPECT_LT(iv.left_min, iv.left_max);
  EXPECT_LT(iv.left_max, depth);
  EXPECT_GT(iv.right_min, depth);
  EXPECT_LT(iv.right_min, iv.right_max);
  // A depth inside the right interval moves the match by at least alpha in
  // at least mu = 3 views and by at most alpha + beta in at least 3 views.
  for (float d : {iv.right_min + 1e-4f, 0.5f * (iv.right_min + iv.right_max), iv.right_max - 1e-4f}) {
    int at_least_alpha = 0, at_most_alpha_beta = 0;
    for (const SourceView& view : views) {
      const EpipolarRay e = MakeEpipolarRay(ctx.K, view.K, view.src_from_ref, u, v);
      float u0, v0, u1, v1;
      ASSERT_TRUE(EpipolarPoint(e, depth, &u0, &v0));
      ASSERT_TRUE(EpipolarPoint(e, d, &u1, &v1));
      const float moved = std::hypot(u1 - u0, v1 - v0);
      at_least_alpha += moved >= 1.0f - 1e-3f;
      at_most_alpha_beta += moved <= 5.0f + 1e-3f;
    }
    EXPECT_GE(at_least_alpha, 3);
    EXPECT_GE(at_most_alpha_beta, 3);
  }
  // Invisible views do not count: with one view the intervals are its own.
  ASSERT_TRUE(EpipolarDepthIntervals(ctx, u, v, depth, 0b00100u, 1.0f, 4.0f, 3, &iv));
  const EpipolarRay e = MakeEpipolarRay(ctx.K, views[2].K, views[2].src_from_ref, u, v);
  EXPECT_NEAR(iv.left_max, EpipolarShiftDepth(e, depth, -1.0f), 1e-5f);
  EXPECT_NEAR(iv.right_max, EpipolarShiftDepth(e, depth, 5.0f), 1e-5f);
}

// Two-plane occlusion scene: the reference sees a far wall (z = 4); source
// view 0 sits behind a near occluder that hides the left half of what the
// reference sees. Round-trip reprojection restores exactly the pixels that
// the source really sees.
TEST(RestoresView, RestoresVisiblePixelsOnly) {
  const int w = 80, h = 60;
  const Intrinsics K = testing::TestIntrinsics(w, h);
  std::vector<SourceView> views = {testing::TranslatedSource<SourceView>(K, MakeVec3(0.5f, 0, 0))};
  // The source's depth map: wall at 4 m, except where an occluder at 1 m
  // covers its columns below 40.
  std::vector<float> src_depth(w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) src_depth[y * w + x] = x < 40 ? 1.0f : 4.0f;
  views[0].depth = ImageView{src_depth.data(), w, h};
  PassContext ctx;
  ctx.K = K;
  ctx.views = views.data();
  ctx.num_views = 1;
  int restored_visible = 0, restored_occluded = 0, visible = 0, occluded = 0;
  for (int x = 0; x < w; ++x) {
    const int y = 30;
    float su, sv;
    const Vec3 X = 4.0f * PixelRay(K, static_cast<float>(x), static_cast<float>(y));
    if (!ProjectPoint(K, Apply(views[0].src_from_ref, X), &su, &sv) || su < 0 || su > w - 1) continue;
    const bool truly_visible = static_cast<int>(su + 0.5f) >= 40;
    const bool restored = RestoresView(ctx, x, y, 4.0f, 0);
    if (truly_visible) {
      ++visible;
      restored_visible += restored;
    } else {
      ++occluded;
      restored_occluded += restored;
    }
  }
  ASSERT_GT(visible, 5);
  ASSERT_GT(occluded, 5);
  EXPECT_EQ(restored_visible, visible);
  EXPECT_EQ(restored_occluded, 0);
}

// A deformable patch set on row 36: the centre patch at x (step 5) and two
// anchor patches at a0 and a1 (step 2), the anchors in every view.
PatchSet TwoAnchorPatchSet(const PassContext& ctx, int x, int a0, int a1) {
  PatchSet ps;
  ps.deformable = true;
  ps.sampling = MakePatchSampling(ctx.ref, 0.2f, 5.0f);
  GatherRefPatch(ps.sampling, x, 36, 5, 5, &ps.centre);
  GatherRefPatch(ps.sampling, a0, 36, 5, 2, &ps.anchors[0]);
  GatherRefPatch(ps.sampling, a1, 36, 5, 2, &ps.anchors[1]);
  ps.num_anchors = 2;
  ps.anchor_masks[0] = ps.anchor_masks[1] = ~0u;
  return ps;
}

// S''_ij: an anchor invisible in view j does not enter view j's cost.
TEST(ViewCost, DropsAnchorsInvisibleInTheView) {
  testing::PlaneScene scene(testing::TexturedPlane(), 96, 72,
                            {MakeVec3(0.25f, 0, 0), MakeVec3(-0.25f, 0, 0)});
  // View 1 shows garbage where anchor 0's patch lands.
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < 30; ++x) {
      scene.srcs[1].data[y * scene.width + x] = ((x * 7 + y * 13) % 5) / 5.0f;
    }
  const PassContext& ctx = scene.ctx;
  PatchSet ps = TwoAnchorPatchSet(ctx, 48, 20, 70);
  Plane truth;
  truth.depth = 2.0f;
  const float with_invisible = ViewCost(ctx, ps, 1, truth, 48, 36);
  ps.anchor_masks[0] = 0b01u;  // anchor 0 invisible in view 1
  const float without = ViewCost(ctx, ps, 1, truth, 48, 36);
  EXPECT_LT(without, with_invisible - 0.1f);
  // View 0 still uses both anchors.
  EXPECT_LT(ViewCost(ctx, ps, 0, truth, 48, 36), 0.1f);
}

// The three readings of an anchor that the plane warps out of a source
// image, with the per-view anchor sets off (every anchor in every view):
// the pixel (60, 36) on the true plane, anchor 0 inside the source, anchor
// 1 outside it.
class AnchorWarpedOutOfTheSourceImage : public ::testing::Test {
 protected:
  // The source sees the plane shifted by about 25 px: the patch at x = 8
  // lands left of the image, the one at x = 70 inside it.
  AnchorWarpedOutOfTheSourceImage()
      : scene(testing::TexturedPlane(), 96, 72, {MakeVec3(0.6f, 0, 0)}),
        ctx(scene.ctx),
        view(scene.views[0]),
        ps(TwoAnchorPatchSet(ctx, 60, 70, 8)) {
    truth.depth = 2.0f;
  }

  void SetUp() override {
    ASSERT_TRUE(PatchInsideSource(ps.anchors[0], view.image, HomographyOf(truth)));
    ASSERT_FALSE(PatchInsideSource(ps.anchors[1], view.image, HomographyOf(truth)));
    ASSERT_EQ(PatchCost(ps.sampling, ps.anchors[1], view.image, HomographyOf(truth)), kMaxCost);
    PatchSet inside = ps;
    inside.num_anchors = 1;
    inside_only = ViewCost(ctx, inside, 0, truth, 60, 36);
    EXPECT_LT(inside_only, 0.1f);
  }

  Homography HomographyOf(const Plane& plane) const {
    return PlaneHomography(scene.K, view.K, view.src_from_ref, plane.n,
                           PlaneOffset(scene.K, plane, 60, 36));
  }

  testing::PlaneScene scene;
  PassContext& ctx;
  const SourceView& view;
  PatchSet ps;
  Plane truth;
  float inside_only = 0;  // the view's cost on anchor 0 alone
};

TEST_F(AnchorWarpedOutOfTheSourceImage, SkippedPerPlaneLeavesTheAnchorsInside) {
  ctx.params.anchor_outside_source = kAnchorOutsideSkipPerPlane;
  EXPECT_FLOAT_EQ(ViewCost(ctx, ps, 0, truth, 60, 36), inside_only);
}

// APD's reading (the default): the anchor outside costs the maximum.
TEST_F(AnchorWarpedOutOfTheSourceImage, CostsTheMaximumByDefault) {
  ASSERT_EQ(KernelParams().anchor_outside_source, kAnchorOutsideMaxCost);
  ctx.params.anchor_outside_source = kAnchorOutsideMaxCost;
  const float lambda = ctx.params.lambda;
  EXPECT_GT(ViewCost(ctx, ps, 0, truth, 60, 36),
            inside_only + (1.0f - lambda) * 0.5f * kMaxCost - 0.15f);
}

// Decided by the current plane: with the true plane current, anchor 1
// leaves the view's mask, and any other hypothesis is then scored on
// anchor 0 alone, even one that would keep anchor 1 inside.
TEST_F(AnchorWarpedOutOfTheSourceImage, DecidedByTheCurrentPlane) {
  ctx.params.anchor_outside_source = kAnchorOutsideSkipByCurrent;
  PatchSet by_current = ps;
  DropAnchorsOutsideSources(ctx, 60, 36, truth, &by_current);
  EXPECT_EQ(by_current.anchor_masks[0] & 1u, 1u);
  EXPECT_EQ(by_current.anchor_masks[1] & 1u, 0u);
  EXPECT_FLOAT_EQ(ViewCost(ctx, by_current, 0, truth, 60, 36), inside_only);
  Plane far = truth;
  far.depth = 50.0f;  // parallax of about 1 px: both anchors inside
  ASSERT_TRUE(PatchInsideSource(ps.anchors[1], view.image, HomographyOf(far)));
  PatchSet one_anchor = ps;
  one_anchor.num_anchors = 1;
  EXPECT_FLOAT_EQ(ViewCost(ctx, by_current, 0, far, 60, 36),
                  ViewCost(ctx, one_anchor, 0, far, 60, 36));
  // With the far plane current, both anchors stay in the view.
  PatchSet by_far = ps;
  DropAnchorsOutsideSources(ctx, 60, 36, far, &by_far);
  EXPECT_EQ(by_far.anchor_masks[1] & 1u, 1u);
}

// Refinement stops evaluating a hypothesis's views once its partial score
// reaches the best score; ScoreBelow must still say exactly whether the
// full WeightedCost plus the penalty scores below the bound.
TEST(ScoreBelow, DecidesAsTheFullWeightedCostDoes) {
  Rng rng = Rng::ForPixel(8, 9, 10);
  std::vector<Vec3> centres(4);
  for (Vec3& c : centres) {
    c = MakeVec3(0.5f * (rng.Uniform() - 0.5f), 0.3f * (rng.Uniform() - 0.5f), 0);
  }
  const testing::PlaneScene scene(testing::TexturedPlane(), 96, 72, centres);
  const PassContext& ctx = scene.ctx;
  int below = 0, not_below = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int x = 10 + static_cast<int>(76 * rng.Uniform());
    const int y = 10 + static_cast<int>(52 * rng.Uniform());
    PatchSet ps;
    ps.sampling = MakePatchSampling(ctx.ref, 0.2f, 5.0f);
    GatherRefPatch(ps.sampling, x, y, 5, 2, &ps.centre);
    float weights[4];
    for (float& wj : weights) wj = rng.Uniform() < 0.25f ? 0.0f : rng.Uniform();
    Plane hyp;
    hyp.depth = 2.0f * (1.0f + 0.3f * (rng.Uniform() - 0.5f));
    const float penalty = 0.1f * rng.Uniform();
    const float full = WeightedCost(ctx, ps, hyp, x, y, weights);
    // Bounds on both sides of the full score, and the score itself.
    const float score = full + penalty;
    for (float bound : {score, score * (0.5f + rng.Uniform()), nextafterf(score, 10.0f)}) {
      float cost = -1.0f;
      const bool is_below = ScoreBelow(ctx, ps, hyp, x, y, weights, penalty, bound, &cost);
      ASSERT_EQ(is_below, score < bound) << trial;
      if (is_below) ASSERT_EQ(cost, full) << trial;
      below += is_below;
      not_below += !is_below;
    }
  }
  EXPECT_GT(below, 100);
  EXPECT_GT(not_below, 100);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
