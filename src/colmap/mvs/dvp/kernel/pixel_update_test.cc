// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/pixel_update.h"

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

using testing::HostContext;

// Pixel (x, y) unreliable, with `num` anchors on a ring around it.
void GiveAnchors(HostContext* hc, int x, int y, int num) {
  const int idx = y * hc->width + x;
  hc->reliable[idx] = 0;
  hc->num_anchors[idx] = static_cast<uint8_t>(num);
  for (int a = 0; a < num; ++a) {
    const float angle = a * kAnchorSector;
    hc->anchors[idx * 2 * kNumAnchors + 2 * a] = static_cast<int16_t>(x + 12 * cosf(angle));
    hc->anchors[idx * 2 * kNumAnchors + 2 * a + 1] = static_cast<int16_t>(y + 12 * sinf(angle));
    hc->anchor_masks[idx * kNumAnchors + a] = ~0u;
  }
}

// cost_anchors k of a pixel's n anchors: every ceil(n / k)-th, from the first.
TEST(GatherPatchSet, CostAnchorsTakesEveryKthAnchor) {
  testing::TexturedPlane plane;
  HostContext hc(64, 48, plane);
  const int x = 32, y = 24, idx = y * hc.width + x;
  struct Case {
    int num_anchors, cost_anchors;
    std::vector<int> expected;
  };
  const Case cases[] = {{8, 8, {0, 1, 2, 3, 4, 5, 6, 7}},
                        {8, 4, {0, 2, 4, 6}},
                        {5, 4, {0, 2, 4}},
                        {8, 3, {0, 3, 6}},
                        {6, 8, {0, 1, 2, 3, 4, 5}}};
  for (const Case& c : cases) {
    GiveAnchors(&hc, x, y, c.num_anchors);
    hc.ctx.params.cost_anchors = c.cost_anchors;
    PatchSet ps;
    GatherPatchSet(hc.ctx, x, y, hc.planes[idx], &ps);
    ASSERT_TRUE(ps.deformable);
    ASSERT_EQ(ps.num_anchors, static_cast<int>(c.expected.size())) << c.cost_anchors;
    for (int a = 0; a < ps.num_anchors; ++a) {
      const int16_t* anchor = hc.anchors.data() + idx * 2 * kNumAnchors + 2 * c.expected[a];
      EXPECT_EQ(ps.anchors[a].x, anchor[0]);
      EXPECT_EQ(ps.anchors[a].y, anchor[1]);
    }
  }
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
