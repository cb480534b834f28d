// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/anchors.h"

#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "colmap/mvs/dvp/kernel/area_count_tables.h"
#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

using testing::HostContext;

TEST(ClassifyReliable, TexturedAtTrueDepthIsReliableTexturelessIsNot) {
  testing::TexturedPlane plane;
  HostContext textured(96, 72, plane);
  EXPECT_TRUE(ClassifyReliable(textured.ctx, 48, 36));
  plane.amplitude = 0.0f;
  HostContext flat(96, 72, plane);
  EXPECT_FALSE(ClassifyReliable(flat.ctx, 48, 36));
}

// ClassifyReliable as it evaluated every sample of the sweep: the oracle
// for the samples the kernel leaves out.
bool ReliableByFullSweep(const PassContext& ctx, int x, int y) {
  const KernelParams& p = ctx.params;
  ReliabilitySweep r;
  if (!PrepareReliabilitySweep(ctx, x, y, &r)) return false;
  float centre_cost = kMaxCost, far_min = kMaxCost;
  const int n = ReliabilitySamples(p);
  for (int s = 0; s < n; ++s) {
    const float shift = ReliabilityShift(p, s, n);
    const bool centre = fabsf(shift) < 1e-3f;
    const float depth = centre ? r.plane.depth : EpipolarShiftDepth(r.ray, r.plane.depth, shift);
    if (!(depth > 0)) continue;
    const float cost = SweepCostAt(ctx, r, depth);
    if (centre) {
      centre_cost = cost;
    } else if (fabsf(shift) >= 6.0f && cost < far_min) {
      far_min = cost;
    }
  }
  return centre_cost <= p.reliable_max_cost && far_min - centre_cost >= p.reliable_margin;
}

// The sweep stops at the first far sample that decides the verdict; the
// verdict must be the full sweep's, on planes near and far from the truth.
TEST(ClassifyReliable, StoppingEarlyKeepsTheFullSweepsVerdict) {
  testing::TexturedPlane plane;
  plane.poster_min_x = -0.3f;  // a plain margin around a textured poster
  plane.poster_max_x = 0.3f;
  plane.poster_min_y = -0.25f;
  plane.poster_max_y = 0.25f;
  HostContext hc(96, 72, plane);
  Rng rng = Rng::ForPixel(3, 4, 5);
  // Depths up to about 5 px of disparity off: the curve's minimum lies
  // anywhere from the centre to past the first far samples.
  for (auto& p : hc.planes) p.depth = 2.0f / (1.0f + 0.9f * (rng.Uniform() - 0.5f));
  // 20 samples have none at the centre: no pixel is reliable then. A short
  // sweep with a wide margin makes the samples next to 6 px decide.
  for (int samples : {21, 20, 13}) {
    hc.ctx.params.reliability_samples = samples;
    hc.ctx.params.reliability_range = samples == 13 ? 12.0f : 30.0f;
    hc.ctx.params.reliable_margin = samples == 13 ? 0.3f : 0.1f;
    int reliable = 0, unreliable = 0;
    for (int y = 0; y < hc.height; y += 2) {
      for (int x = 0; x < hc.width; x += 2) {
        const bool verdict = ClassifyReliable(hc.ctx, x, y);
        ASSERT_EQ(verdict, ReliableByFullSweep(hc.ctx, x, y)) << x << ", " << y;
        reliable += verdict;
        unreliable += !verdict;
      }
    }
    EXPECT_EQ(reliable > 50, samples != 20) << samples;
    EXPECT_GT(unreliable, 50) << samples;
  }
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

// The robust plane's triple search as it reads plainly: each triple's
// plane by FitInverseDepthPlane, its inliers by DepthOnPlane.
bool PlainFitAnchorPlaneRobust(const Intrinsics& K, const float* us, const float* vs,
                               const float* depths, int n, float u, float v, float tolerance,
                               Plane* plane) {
  int best_inliers = 0;
  uint32_t best_mask = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        const float tu[3] = {us[i], us[j], us[k]}, tv[3] = {vs[i], vs[j], vs[k]};
        const float td[3] = {depths[i], depths[j], depths[k]};
        Plane candidate;
        if (!FitInverseDepthPlane(K, tu, tv, td, 3, u, v, &candidate)) continue;
        int inliers = 0;
        uint32_t mask = 0;
        for (int m = 0; m < n; ++m) {
          const float d = DepthOnPlane(K, candidate, u, v, us[m], vs[m]);
          if (d > 0 && fabsf(1.0f / d - 1.0f / depths[m]) <= tolerance / depths[m]) {
            ++inliers;
            mask |= 1u << m;
          }
        }
        if (inliers > best_inliers) best_inliers = inliers, best_mask = mask;
      }
  if (best_inliers < 3) return false;
  float iu[kNumAnchors], iv[kNumAnchors], id[kNumAnchors];
  int m = 0;
  for (int a = 0; a < n; ++a) {
    if ((best_mask >> a) & 1u) iu[m] = us[a], iv[m] = vs[a], id[m] = depths[a], ++m;
  }
  return FitInverseDepthPlane(K, iu, iv, id, m, u, v, plane);
}

// The kept per-anchor terms and the vector inlier test change no bit:
// random anchors on a plane with outliers, with a depth that is not
// positive, collinear, on a fronto-parallel plane, and (where a bit decides)
// with the last anchor within a few ulps of the inlier tolerance, 1 to 8.
TEST(FitAnchorPlaneRobust, ComputesWhatThePlainTripleSearchComputes) {
  Intrinsics K;
  K.fx = 600;
  K.fy = 610;
  K.cx = 160.5f;
  K.cy = 100.25f;
  Rng rng = Rng::ForPixel(11, 12, 13);
  int fitted = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int n = 1 + trial % kNumAnchors, kind = trial % 5;
    float us[kNumAnchors], vs[kNumAnchors], ds[kNumAnchors];
    for (int a = 0; a < n; ++a) {
      us[a] = floorf(320 * rng.Uniform());
      vs[a] = kind == 2 ? 0.5f * us[a] : floorf(200 * rng.Uniform());
      ds[a] = kind == 3 ? 3.0f : 3.0f + 0.002f * us[a] + 0.001f * vs[a];
      if (rng.Uniform() < 0.2f) ds[a] = 2 + 3 * rng.Uniform();
      if (kind == 1 && a == 2) ds[a] = -1;
      if (kind == 4) {
        // On the plane 1/z = 0.3 + 1e-4 u + 5e-5 v, the last anchor off it
        // by the tolerance (0.01 of its inverse depth), give or take ulps.
        const float w = 0.3f + 1e-4f * us[a] + 5e-5f * vs[a];
        ds[a] = a + 1 < n ? 1.0f / w
                          : (rng.Uniform() < 0.5f ? 1.01f : 0.99f) / w *
                                (1.0f + 1.2e-7f * (static_cast<int>(9 * rng.Uniform()) - 4));
      }
    }
    const float u = floorf(320 * rng.Uniform()), v = floorf(200 * rng.Uniform());
    Plane kept, plain;
    const bool fit = FitAnchorPlaneRobust(K, us, vs, ds, n, u, v, 0.01f, &kept);
    ASSERT_EQ(fit, PlainFitAnchorPlaneRobust(K, us, vs, ds, n, u, v, 0.01f, &plain)) << trial;
    if (!fit) continue;
    ++fitted;
    ASSERT_EQ(kept.depth, plain.depth) << trial;
    ASSERT_EQ(kept.n.x, plain.n.x) << trial;
    ASSERT_EQ(kept.n.y, plain.n.y) << trial;
    ASSERT_EQ(kept.n.z, plain.n.z) << trial;
  }
  EXPECT_GT(fitted, 8000);
}

// S' = {s in S | s in R_p}: with labels, no anchor leaves p's area.
TEST(SearchAnchors, EdgeAlignedAnchorsStayInTheHomogeneousArea) {
  testing::TexturedPlane plane;
  HostContext hc(96, 72, plane);
  const int px = 40, py = 36, boundary_x = 48;
  // Unreliable disc around p: anchors must come from farther away.
  hc.SetAreas([&](int x, int) { return x >= boundary_x ? 1.0f : 0.0f; },
              [&](int x, int y) { return (x - px) * (x - px) + (y - py) * (y - py) < 12 * 12; });
  const int idx = py * hc.width + px;

  auto anchors_right_of_boundary = [&]() {
    int n = 0;
    for (int a = 0; a < hc.num_anchors[idx]; ++a) n += hc.AnchorX(idx, a) >= boundary_x;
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
  testing::TexturedPlane plane;
  HostContext hc(96, 72, plane);
  const int px = 24, py = 36, boundary_x = 40;
  // p's area (label 0): unreliable throughout.
  hc.SetAreas([&](int x, int) { return x < boundary_x ? 0.0f : 1.0f; },
              [&](int x, int) { return x < boundary_x; });
  const int idx = py * hc.width + px;
  hc.ctx.params.edge_aligned_anchors = true;
  hc.ctx.params.anchor_area_fallback = false;
  SearchAnchors(hc.ctx, px, py);
  EXPECT_EQ(hc.num_anchors[idx], 0);

  hc.ctx.params.anchor_area_fallback = true;
  SearchAnchors(hc.ctx, px, py);
  EXPECT_GE(hc.num_anchors[idx], 3);
  for (int a = 0; a < hc.num_anchors[idx]; ++a) {
    EXPECT_GE(hc.AnchorX(idx, a), boundary_x);
  }
}

// Every angle of a sector has its cosine and sine inside the sector's
// bounds, whichever axes the sector straddles.
TEST(MakeSectorBounds, HoldsEveryAngleOfTheSector) {
  Rng rng = Rng::ForPixel(1, 2, 3);
  const float half = 0.5f * kAnchorSector;
  for (int trial = 0; trial < 2000; ++trial) {
    const float theta = 8 * kAnchorSector * rng.Uniform();
    const SectorBounds b = MakeSectorBounds(theta, half);
    for (int i = 0; i <= 20; ++i) {
      const float a = theta - half + 2 * half * i / 20.0f;
      ASSERT_GE(cosf(a), b.cos_lo - 1e-6f) << theta;
      ASSERT_LE(cosf(a), b.cos_hi + 1e-6f) << theta;
      ASSERT_GE(sinf(a), b.sin_lo - 1e-6f) << theta;
      ASSERT_LE(sinf(a), b.sin_hi + 1e-6f) << theta;
    }
    // Tight: the bounds are reached (up to the sampling of the angles).
    ASSERT_LT(b.cos_hi - b.cos_lo, 0.77f) << theta;
  }
}

// The summed-area table of hc's reliable flags (PixelState::reliable_counts).
std::vector<int32_t> ReliableCounts(const HostContext& hc) {
  const int stride = hc.width + 1;
  std::vector<int32_t> counts(static_cast<size_t>(stride) * (hc.height + 1), 0);
  for (int y = 0; y < hc.height; ++y)
    for (int x = 0; x < hc.width; ++x) {
      counts[(y + 1) * stride + x + 1] = counts[y * stride + x + 1] + counts[(y + 1) * stride + x] -
                                         counts[y * stride + x] + hc.reliable[y * hc.width + x];
    }
  return counts;
}

// Searches every third pixel's anchors plainly and with a shortcut
// (use(false) and use(true) set the context for each), asserts that the
// anchors and the anchor plane are the same, and returns how many of those
// pixels have anchors.
int PixelsWithTheSameAnchors(HostContext* hc, const std::function<void(bool)>& use) {
  int with_anchors = 0;
  for (int y = 0; y < hc->height; y += 3) {
    for (int x = 0; x < hc->width; x += 3) {
      const int idx = y * hc->width + x;
      use(false);
      SearchAnchors(hc->ctx, x, y);
      const std::vector<int16_t> plain(hc->anchors.begin() + 2 * kNumAnchors * idx,
                                       hc->anchors.begin() + 2 * kNumAnchors * (idx + 1));
      const int num_plain = hc->num_anchors[idx];
      const float depth_plain = hc->anchor_planes[idx].depth;
      use(true);
      SearchAnchors(hc->ctx, x, y);
      EXPECT_EQ(hc->num_anchors[idx], num_plain) << x << ", " << y;
      for (int a = 0; a < 2 * num_plain; ++a) {
        EXPECT_EQ(hc->anchors[2 * kNumAnchors * idx + a], plain[a]) << x << ", " << y;
      }
      EXPECT_EQ(hc->anchor_planes[idx].depth, depth_plain) << x << ", " << y;
      with_anchors += num_plain > 0;
    }
  }
  return with_anchors;
}

// The reliable counts only let the search skip windows and whole sector
// steps without a reliable pixel: with and without them, every pixel gets
// the same anchors.
TEST(SearchAnchors, ReliableCountsChangeNoAnchor) {
  testing::TexturedPlane plane;
  HostContext hc(96, 72, plane);
  Rng rng = Rng::ForPixel(5, 6, 7);
  hc.labels.assign(hc.reliable.size(), 0.0f);
  for (int y = 0; y < hc.height; ++y)
    for (int x = 0; x < hc.width; ++x) {
      const int i = y * hc.width + x;
      // Sparse reliable pixels, none in a band: long walks and empty windows.
      hc.reliable[i] = (x < 30 || x > 60) && rng.Uniform() < 0.05f;
      hc.costs[i] = rng.Uniform();
      hc.labels[i] = x < 70 ? 0.0f : 1.0f;
    }
  hc.ctx.state.labels = hc.labels.data();
  const std::vector<int32_t> counts = ReliableCounts(hc);
  // The window test against counting by hand, windows partly outside included.
  hc.ctx.state.reliable_counts = counts.data();
  for (int trial = 0; trial < 500; ++trial) {
    const int x0 = static_cast<int>(110 * rng.Uniform()) - 7;
    const int y0 = static_cast<int>(86 * rng.Uniform()) - 7;
    const int k = 1 + static_cast<int>(3 * rng.Uniform());
    bool any = false;
    for (int y = y0; y <= y0 + 2 * k; ++y)
      for (int x = x0; x <= x0 + 2 * k; ++x)
        any = any || (InImage(hc.ctx, x, y) && hc.reliable[y * hc.width + x]);
    ASSERT_EQ(MayHoldReliable(hc.ctx, x0, y0, x0 + 2 * k, y0 + 2 * k), any) << trial;
  }
  for (bool fallback : {false, true}) {
    hc.ctx.params.edge_aligned_anchors = true;
    hc.ctx.params.anchor_area_fallback = fallback;
    const int with_anchors = PixelsWithTheSameAnchors(&hc, [&](bool with_counts) {
      hc.ctx.state.reliable_counts = with_counts ? counts.data() : nullptr;
    });
    EXPECT_GT(with_anchors, 100) << fallback;
  }
}

// The areas' reliable counts let a search that only p's area may anchor
// skip windows of other areas' reliable pixels: every pixel still gets the
// same anchors as with the counts of all reliable pixels alone, with and
// without the fallback to other areas, which must not use them.
TEST(SearchAnchors, AreaReliableCountsChangeNoAnchor) {
  testing::TexturedPlane plane;
  HostContext hc(96, 72, plane);
  Rng rng = Rng::ForPixel(8, 9, 10);
  hc.labels.assign(hc.reliable.size(), 0.0f);
  for (int y = 0; y < hc.height; ++y)
    for (int x = 0; x < hc.width; ++x) {
      const int i = y * hc.width + x;
      hc.labels[i] = x % 23 == 22 ? -1.0f : static_cast<float>((x / 23 + 2 * (y / 30)) % 4);
      // Area 1 has reliable pixels only in its top stripe, so its pixels
      // below walk past other areas' reliable pixels.
      hc.reliable[i] = rng.Uniform() < (hc.labels[i] == 1.0f && y > 30 ? 0.0f : 0.04f);
      hc.costs[i] = rng.Uniform();
    }
  hc.ctx.state.labels = hc.labels.data();
  const std::vector<int32_t> counts = ReliableCounts(hc);
  hc.ctx.state.reliable_counts = counts.data();
  AreaCountTables tables;
  tables.Layout(hc.labels.data(), hc.width, hc.height, 2 * hc.width * hc.height);
  tables.Count(hc.reliable.data());
  ASSERT_NE(tables.View().tables, nullptr);
  // A window of area 0's reliable pixels holds none of area 2's.
  int ox = -1, oy = -1;
  for (int i = 0; i < hc.width * hc.height && ox < 0; ++i) {
    if (hc.reliable[i] && hc.labels[i] == 0.0f) ox = i % hc.width, oy = i / hc.width;
  }
  ASSERT_GE(ox, 0);
  hc.ctx.state.area_reliable_counts = tables.View();
  EXPECT_TRUE(SearchMayHoldReliable(hc.ctx, -1.0f, ox, oy, ox, oy));
  EXPECT_TRUE(SearchMayHoldReliable(hc.ctx, 0.0f, ox, oy, ox, oy));
  EXPECT_FALSE(SearchMayHoldReliable(hc.ctx, 2.0f, ox, oy, ox, oy));
  for (bool fallback : {false, true}) {
    hc.ctx.params.edge_aligned_anchors = true;
    hc.ctx.params.anchor_area_fallback = fallback;
    const int with_anchors = PixelsWithTheSameAnchors(&hc, [&](bool with_areas) {
      hc.ctx.state.area_reliable_counts = with_areas ? tables.View() : AreaReliableCounts();
    });
    EXPECT_GT(with_anchors, 100) << fallback;
  }
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
