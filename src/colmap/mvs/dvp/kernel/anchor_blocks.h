// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Anchors searched once per block of anchor_share_block x anchor_share_block
// pixels (ours, for speed; 1: every pixel searches, the paper's).
//
// The search walks eight sectors outwards with random tries, and at 768x480
// it was two fifths of a pass (benchmark/RESULTS.md): a pixel of a large
// plain wall walks far before a reliable pixel of its area turns up, and
// its neighbours walk the same way to much the same pixels. A block's
// top-left pixel (its leader) searches; every other pixel of the block
// takes the leader's anchors when both are unreliable and the same anchors
// are admissible to both (AnchorRulesMatch), and searches itself otherwise.
// The anchors are reliable pixels, so a follower is never its own anchor;
// the leader's anchor plane is the same plane in space, re-expressed at the
// follower's pixel.
//
// Two steps, so that each pixel writes only its own state and reads no
// state its step writes: SearchAnchorsStep (leaders, and every pixel with
// blocks of one), then ShareAnchorsStep (followers), which reads the
// leaders' results.
#pragma once

#include "colmap/mvs/dvp/kernel/anchors.h"

namespace colmap {
namespace mvs {
namespace dvp {

DVP_HD bool IsAnchorBlockFollower(const KernelParams& p, int x, int y) {
  const int b = p.anchor_share_block;
  return b > 1 && (x % b != 0 || y % b != 0);
}

// Whether a search for (fx, fy) admits exactly the reliable pixels a search
// for (lx, ly) admits: both by their area's label with the same label, or
// both without any rule. A pixel held to its surface in the coarse depth
// (no area, prior-depth patches) admits its own surface's pixels only.
DVP_HD bool AnchorRulesMatch(const PassContext& ctx, int lx, int ly, int fx, int fy) {
  const AnchorRule leader = MakeAnchorRule(ctx, lx, ly);
  const AnchorRule follower = MakeAnchorRule(ctx, fx, fy);
  if (leader.surface.w != nullptr || follower.surface.w != nullptr) return false;
  if (leader.by_label != follower.by_label) return false;
  return !leader.by_label || leader.own_label == follower.own_label;
}

// Pixel (x, y) takes its block leader's anchors, their view masks and the
// leader's anchor plane at (x, y); false (nothing written) when it cannot.
DVP_HD bool TakeLeaderAnchors(const PassContext& ctx, int x, int y) {
  const KernelParams& p = ctx.params;
  const int lx = x - x % p.anchor_share_block, ly = y - y % p.anchor_share_block;
  const PixelOffset idx = PixelIndex(ctx, x, y), lidx = PixelIndex(ctx, lx, ly);
  if (!p.use_anchors || ctx.state.reliable[idx] || ctx.state.reliable[lidx]) return false;
  if (!AnchorRulesMatch(ctx, lx, ly, x, y)) return false;
  // StoreAnchor gives each anchor the leader's view mask: the view masks
  // do not change between the two steps.
  const int num = ctx.state.num_anchors[lidx];
  const int16_t* leader_anchors = ctx.state.anchors + AnchorCoordinatesOffset(lidx);
  for (int a = 0; a < num; ++a) {
    StoreAnchor(ctx, idx, a, leader_anchors[2 * a], leader_anchors[2 * a + 1]);
  }
  ctx.state.num_anchors[idx] = static_cast<uint8_t>(num);
  Plane plane = ctx.state.anchor_planes[lidx];
  if (plane.depth > 0) {
    plane.depth = DepthOnPlane(ctx.K, plane, static_cast<float>(lx), static_cast<float>(ly),
                               static_cast<float>(x), static_cast<float>(y));
    if (!(plane.depth >= p.depth_min && plane.depth <= p.depth_max)) plane.depth = -1.0f;
  }
  ctx.state.anchor_planes[idx] = plane;
  return true;
}

DVP_HD void SearchAnchorsStep(const PassContext& ctx, int x, int y) {
  if (!IsAnchorBlockFollower(ctx.params, x, y)) SearchAnchors(ctx, x, y);
}

DVP_HD void ShareAnchorsStep(const PassContext& ctx, int x, int y) {
  if (IsAnchorBlockFollower(ctx.params, x, y) && !TakeLeaderAnchors(ctx, x, y)) {
    SearchAnchors(ctx, x, y);
  }
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
