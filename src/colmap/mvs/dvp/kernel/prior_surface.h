// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Prior-depth patches (ours): a pixel's surface in the prior's coarse
// inverse depth w, and whether another pixel lies on it. A pixel beside an
// occluding edge has no texture of its own when its surface is plain; if
// its patch keeps the foreground's samples, or it takes anchors there, it
// matches best at the foreground's depth (foreground fattening). The labels
// of the depth-edge prior cannot stop that along the edge itself: the
// monocular depth is steep there, so those pixels belong to no area. The
// coarse depth still tells the sides apart, blurred as it is.
#pragma once

#include "colmap/mvs/dvp/kernel/pixel_math.h"

namespace colmap {
namespace mvs {
namespace dvp {

// A surface seen at more than 80 degrees from its normal changes its
// inverse depth by more than tan(80 deg) / fx of itself per pixel. Steeper
// changes in the prior are its blurred depth edges, whose slope must not
// carry a patch across the edge.
constexpr float kMaxSurfaceTan = 5.67f;

struct PriorSurface {
  const float* w = nullptr;  // the coarse inverse depth (<= 0: none); nullptr: off
  int width = 0;
  float tolerance = 0;  // relative to the centre's w
  // The centre pixel and its surface: w0 (<= 0: none) and slope per pixel.
  int x = -1, y = -1;
  float w0 = 0, gx = 0, gy = 0;
};

// Of two one-sided differences, the smaller when they agree in sign, else
// 0: on a smooth surface its slope, beside a depth edge the slope of the
// side away from the edge (the minmod limiter).
DVP_HD float GentlerSlope(float backward, float forward) {
  if (backward * forward <= 0) return 0.0f;
  return fabsf(backward) < fabsf(forward) ? backward : forward;
}

// The slope of w at (x, y) along (dx, dy); 0 where a neighbour is missing.
DVP_HD float PriorSlope(const PriorSurface& s, int height, int x, int y, int dx, int dy) {
  const int x0 = x - dx, y0 = y - dy, x1 = x + dx, y1 = y + dy;
  if (x0 < 0 || y0 < 0 || x1 >= s.width || y1 >= height) return 0.0f;
  const float w0 = s.w[RowMajorOffset(x0, y0, s.width)];
  const float w1 = s.w[RowMajorOffset(x1, y1, s.width)];
  if (!(w0 > 0 && w1 > 0)) return 0.0f;
  const float w = s.w[RowMajorOffset(x, y, s.width)];
  return GentlerSlope(w - w0, w1 - w);
}

// Makes (x, y) of an image `height` rows high the surface's centre; a
// slope steeper than max_slope (relative per pixel: kMaxSurfaceTan / fx) is
// an edge.
DVP_HD void SetSurfaceCentre(PriorSurface* s, int height, int x, int y, float max_slope) {
  s->x = x;
  s->y = y;
  s->w0 = 0;
  if (s->w == nullptr || x < 0 || y < 0 || x >= s->width || y >= height) return;
  const float w = s->w[RowMajorOffset(x, y, s->width)];
  if (!(w > 0)) return;
  s->w0 = w;
  s->gx = PriorSlope(*s, height, x, y, 1, 0);
  s->gy = PriorSlope(*s, height, x, y, 0, 1);
  const float limit = max_slope * w;
  if (s->gx * s->gx + s->gy * s->gy > limit * limit) {
    s->gx = s->gy = 0;  // on an edge: no surface to follow
  }
}

// Whether pixel (px, py), inside the image, lies off the centre's surface:
// more than the tolerance from w0 extended by the slope. A pixel without
// prior depth is not judged.
DVP_HD bool OffPriorSurface(const PriorSurface& s, int px, int py) {
  if (!(s.w0 > 0)) return false;
  const float w = s.w[RowMajorOffset(px, py, s.width)];
  const float expected = s.w0 + s.gx * (px - s.x) + s.gy * (py - s.y);
  return w > 0 && fabsf(w - expected) > s.tolerance * s.w0;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
