// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Foreground fattening at occlusion edges (failure (c) of the suite issue),
// measured on one view's depth map against its GT depth. A background pixel
// of the edge band is one whose GT surface lies behind a nearer surface
// within `radius` px: the nearest GT depth in that disc is below
// (1 - min_jump) times its own. It is fattened when its estimate is nearer
// that foreground depth than its own GT depth.
#pragma once

#include "scene_io.h"

#include <cstddef>

namespace colmap {
namespace dvp_eval {

struct EdgeFatteningOptions {
  int radius = 4;         // px at GT resolution
  double min_jump = 0.15;  // relative depth
  void Check() const;
};

struct EdgeFattening {
  size_t num_band_pixels = 0;
  size_t num_estimated = 0;  // band pixels with an estimate
  size_t num_fattened = 0;
  // Percent of the estimated band pixels that are fattened; NaN without any.
  double FattenedPercent() const;
};

// estimate may be null (no map: nothing estimated); a smaller estimate is
// sampled at the nearest pixel, as the other depth metrics do.
EdgeFattening ComputeEdgeFattening(const FloatMap& gt_depth, const FloatMap* estimate,
                                   const EdgeFatteningOptions& options);

}  // namespace dvp_eval
}  // namespace colmap
