// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/anchor_blocks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

using testing::HostContext;

// The planes' inverse depth is linear in the pixel, so they lie on one
// plane in space, which the anchor planes fit exactly.
float TrueDepth(int x, int y) { return 1.0f / (0.5f + 0.002f * x + 0.001f * y); }

// Areas of 23 x 30 px with a column of no area between them; sparse
// reliable pixels, none in area 1 below its top stripe.
void MakeAreas(HostContext* hc) {
  Rng rng = Rng::ForPixel(11, 12, 13);
  hc->labels.assign(hc->reliable.size(), 0.0f);
  for (int y = 0; y < hc->height; ++y)
    for (int x = 0; x < hc->width; ++x) {
      const int i = y * hc->width + x;
      hc->labels[i] = x % 23 == 22 ? -1.0f : static_cast<float>((x / 23 + 2 * (y / 30)) % 4);
      hc->reliable[i] = rng.Uniform() < (hc->labels[i] == 1.0f && y > 30 ? 0.0f : 0.04f);
      hc->costs[i] = rng.Uniform();
      hc->planes[i].depth = TrueDepth(x, y);
    }
  hc->ctx.state.labels = hc->labels.data();
  hc->ctx.params.edge_aligned_anchors = true;
}

void RunStep(HostContext* hc, void (*step)(const PassContext&, int, int)) {
  for (int y = 0; y < hc->height; ++y)
    for (int x = 0; x < hc->width; ++x) step(hc->ctx, x, y);
}

std::vector<int16_t> AnchorsOf(const HostContext& hc, int idx) {
  const int n = hc.num_anchors[idx];
  return std::vector<int16_t>(hc.anchors.begin() + 2 * kNumAnchors * idx,
                              hc.anchors.begin() + 2 * kNumAnchors * idx + 2 * n);
}

// With blocks, a block's top-left pixel searches as every pixel does
// without; an unreliable pixel of the same area (or, like its leader, of
// none) takes the leader's anchors and the leader's anchor plane at its
// own pixel; every other pixel searches for itself.
TEST(AnchorBlocks, FollowersOfTheLeadersAreaTakeItsAnchors) {
  testing::TexturedPlane scene;
  HostContext plain(96, 72, scene);
  MakeAreas(&plain);
  RunStep(&plain, SearchAnchorsStep);  // blocks of one: every pixel searches
  for (int block : {2, 3}) {
    HostContext hc(96, 72, scene);
    MakeAreas(&hc);
    hc.ctx.params.anchor_share_block = block;
    RunStep(&hc, SearchAnchorsStep);
    RunStep(&hc, ShareAnchorsStep);
    int shared = 0, searched = 0;
    for (int y = 0; y < hc.height; ++y)
      for (int x = 0; x < hc.width; ++x) {
        const int idx = y * hc.width + x;
        const int lidx = (y - y % block) * hc.width + x - x % block;
        const bool shares = idx != lidx && !hc.reliable[idx] && !hc.reliable[lidx] &&
                            hc.labels[idx] == hc.labels[lidx];
        if (!shares) {
          ASSERT_EQ(AnchorsOf(hc, idx), AnchorsOf(plain, idx)) << block << ": " << x << ", " << y;
          EXPECT_EQ(hc.anchor_planes[idx].depth, plain.anchor_planes[idx].depth);
          searched += idx != lidx;
          continue;
        }
        ASSERT_EQ(AnchorsOf(hc, idx), AnchorsOf(hc, lidx)) << block << ": " << x << ", " << y;
        for (int a = 0; a < hc.num_anchors[idx]; ++a) {
          EXPECT_EQ(hc.anchor_masks[idx * kNumAnchors + a], hc.anchor_masks[lidx * kNumAnchors + a]);
        }
        ++shared;
        if (hc.anchor_planes[lidx].depth > 0) {
          EXPECT_NEAR(hc.anchor_planes[idx].depth, TrueDepth(x, y), 1e-4f * TrueDepth(x, y))
              << block << ": " << x << ", " << y;
        } else {
          EXPECT_FALSE(hc.anchor_planes[idx].depth > 0);
        }
      }
    // Most followers share; those across an area's border or beside a
    // reliable leader search.
    EXPECT_GT(shared, 3000) << block;
    EXPECT_GT(searched, 100) << block;
  }
}

TEST(AnchorBlocks, BlocksOfOneHaveNoFollowers) {
  KernelParams p;
  p.anchor_share_block = 1;
  EXPECT_FALSE(IsAnchorBlockFollower(p, 1, 0));
  p.anchor_share_block = 2;
  EXPECT_FALSE(IsAnchorBlockFollower(p, 4, 2));
  EXPECT_TRUE(IsAnchorBlockFollower(p, 4, 3));
  EXPECT_TRUE(IsAnchorBlockFollower(p, 5, 2));
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
