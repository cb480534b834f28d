// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/anchors.h"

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

// Host buffers behind a PassContext of one reference and two sources.
struct HostContext {
  HostContext(int w, int h, const TexturedPlane& plane) : width(w), height(h) {
    K = TestIntrinsics(w, h);
    ref = RenderPlane(plane, K, Rigid(), w, h);
    for (float bx : {-0.25f, 0.25f}) {
      SourceView v;
      v.K = K;
      v.src_from_ref = TranslatedCamera(MakeVec3(bx, 0, 0));
      v.ref_from_src = TranslatedCamera(MakeVec3(-bx, 0, 0));
      srcs.push_back(RenderPlane(plane, K, v.src_from_ref, w, h));
      views.push_back(v);
    }
    for (size_t j = 0; j < views.size(); ++j) views[j].image = ImageView{srcs[j].data.data(), w, h};
    const size_t n = static_cast<size_t>(w) * h;
    planes.assign(n, Plane());
    for (auto& p : planes) p.depth = 2.0f;  // the true depth of the default plane
    costs.assign(n, 0.1f);
    masks.assign(n, 0b11u);
    reliable.assign(n, 1);
    anchors.assign(n * 2 * kNumAnchors, 0);
    anchor_masks.assign(n * kNumAnchors, 0);
    num_anchors.assign(n, 0);
    anchor_planes.assign(n, Plane());
    ctx.ref = ImageView{ref.data.data(), w, h};
    ctx.K = K;
    ctx.views = views.data();
    ctx.num_views = 2;
    ctx.state.planes = planes.data();
    ctx.state.costs = costs.data();
    ctx.state.view_masks = masks.data();
    ctx.state.reliable = reliable.data();
    ctx.state.anchors = anchors.data();
    ctx.state.anchor_masks = anchor_masks.data();
    ctx.state.num_anchors = num_anchors.data();
    ctx.state.anchor_planes = anchor_planes.data();
    ctx.params.depth_min = 0.5f;
    ctx.params.depth_max = 10.0f;
    ctx.params.anchor_max_radius = 60;
  }
  int width, height;
  Intrinsics K;
  HostImage ref;
  std::vector<HostImage> srcs;
  std::vector<SourceView> views;
  std::vector<Plane> planes, anchor_planes;
  std::vector<float> costs, labels;
  std::vector<uint32_t> masks, anchor_masks;
  std::vector<uint8_t> reliable, num_anchors;
  std::vector<int16_t> anchors;
  PassContext ctx;
};

TEST(ClassifyReliable, TexturedAtTrueDepthIsReliableTexturelessIsNot) {
  TexturedPlane plane;
  HostContext textured(96, 72, plane);
  EXPECT_TRUE(ClassifyReliable(textured.ctx, 48, 36));
  plane.amplitude = 0.0f;
  HostContext flat(96, 72, plane);
  EXPECT_FALSE(ClassifyReliable(flat.ctx, 48, 36));
}

TEST(FitInverseDepthPlane, RecoversATiltedPlane) {
  const Intrinsics K{300, 300, 160, 120};
  Plane truth;
  truth.n = Normalized(MakeVec3(0.3f, -0.2f, -1.0f));
  truth.depth = 3.0f;
  float us[6], vs[6], ds[6];
  const float pts[6][2] = {{100, 50}, {220, 60}, {150, 200}, {40, 180}, {260, 150}, {120, 120}};
  for (int i = 0; i < 6; ++i) {
    us[i] = pts[i][0];
    vs[i] = pts[i][1];
    ds[i] = DepthOnPlane(K, truth, 160, 120, us[i], vs[i]);
  }
  Plane fit;
  ASSERT_TRUE(FitInverseDepthPlane(K, us, vs, ds, 6, 160, 120, &fit));
  EXPECT_NEAR(fit.depth, 3.0f, 1e-3f);
  EXPECT_GT(Dot(fit.n, truth.n), 0.9999f);
  // Collinear anchors define no plane.
  const float cu[3] = {10, 20, 30}, cv[3] = {10, 20, 30}, cd[3] = {2, 2, 2};
  EXPECT_FALSE(FitInverseDepthPlane(K, cu, cv, cd, 3, 5, 5, &fit));
}

// S' = {s in S | s in R_p}: with labels, no anchor leaves p's area.
TEST(SearchAnchors, EdgeAlignedAnchorsStayInTheHomogeneousArea) {
  TexturedPlane plane;
  HostContext hc(96, 72, plane);
  const int px = 40, py = 36, boundary_x = 48;
  hc.labels.assign(hc.reliable.size(), 0.0f);
  for (int y = 0; y < hc.height; ++y)
    for (int x = 0; x < hc.width; ++x) {
      if (x >= boundary_x) hc.labels[y * hc.width + x] = 1.0f;
      // Unreliable disc around p: anchors must come from farther away.
      if ((x - px) * (x - px) + (y - py) * (y - py) < 12 * 12) hc.reliable[y * hc.width + x] = 0;
    }
  hc.ctx.state.labels = hc.labels.data();
  const int idx = py * hc.width + px;

  auto anchors_right_of_boundary = [&]() {
    int n = 0;
    for (int a = 0; a < hc.num_anchors[idx]; ++a) {
      if (hc.anchors[idx * 2 * kNumAnchors + 2 * a] >= boundary_x) ++n;
    }
    return n;
  };
  hc.ctx.params.edge_aligned_anchors = false;
  SearchAnchors(hc.ctx, px, py);
  EXPECT_EQ(hc.num_anchors[idx], kNumAnchors);
  EXPECT_GT(anchors_right_of_boundary(), 0);

  hc.ctx.params.edge_aligned_anchors = true;
  hc.ctx.params.anchor_area_fallback = false;  // the paper's S': p's own area only
  SearchAnchors(hc.ctx, px, py);
  EXPECT_GE(hc.num_anchors[idx], 4);
  EXPECT_LT(hc.num_anchors[idx], kNumAnchors);
  EXPECT_EQ(anchors_right_of_boundary(), 0);
  // The anchors' plane is the true plane z = 2.
  EXPECT_NEAR(hc.anchor_planes[idx].depth, 2.0f, 1e-3f);

  // Reliable pixels get no anchors.
  const int r = 5 * hc.width + 5;
  SearchAnchors(hc.ctx, 5, 5);
  EXPECT_EQ(hc.num_anchors[r], 0);
}

// anchor_area_fallback: a pixel whose area holds no reliable pixel (a plain
// wall around a poster) takes its anchors from the other areas; without it,
// it has none. (Here they line up along the areas' border, so no plane
// goes through them: PriorPlane prefers the area's plane then.)
TEST(SearchAnchors, AreaFallbackGivesAnchorsWhereTheOwnAreaHasNone) {
  TexturedPlane plane;
  HostContext hc(96, 72, plane);
  const int px = 24, py = 36, boundary_x = 40;
  hc.labels.assign(hc.reliable.size(), 1.0f);
  for (int y = 0; y < hc.height; ++y)
    for (int x = 0; x < boundary_x; ++x) {
      hc.labels[y * hc.width + x] = 0.0f;  // p's area: unreliable throughout
      hc.reliable[y * hc.width + x] = 0;
    }
  hc.ctx.state.labels = hc.labels.data();
  const int idx = py * hc.width + px;
  hc.ctx.params.edge_aligned_anchors = true;
  hc.ctx.params.anchor_area_fallback = false;
  SearchAnchors(hc.ctx, px, py);
  EXPECT_EQ(hc.num_anchors[idx], 0);

  hc.ctx.params.anchor_area_fallback = true;
  SearchAnchors(hc.ctx, px, py);
  EXPECT_GE(hc.num_anchors[idx], 3);
  for (int a = 0; a < hc.num_anchors[idx]; ++a) {
    EXPECT_GE(hc.anchors[idx * 2 * kNumAnchors + 2 * a], boundary_x);
  }
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
