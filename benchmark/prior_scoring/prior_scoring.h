// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Scores a label map against ground-truth planar segments (the benchmark's
// <scene>/gt/segments/<image_name>.bin, COLMAP Mat of float ids, where the
// generator writes 0 for "no surface"). Pixels whose id is negative or
// equals `no_surface_id` are ignored.
#pragma once

#include "colmap/mvs/dvp/util/grid.h"
#include "colmap/mvs/dvp/priors/prior_io.h"

#include <string>

namespace colmap {
namespace mvs {
namespace dvp {

struct PriorScore {
  // Fraction of pixels (with a GT segment) that carry an area label.
  double coverage = 0;
  // Pixel-weighted share of each area that lies in its majority GT segment.
  double purity = 0;
  // Pixel-weighted share of each GT segment that lies in its majority area
  // (1 when no segment is cut into pieces or left unlabelled).
  double completeness = 0;
  // Boundaries: predicted = label -1 or a 4-neighbour with another label;
  // GT = a 4-neighbour with another segment id. A pixel matches when the
  // other kind lies within `tolerance` pixels (Chebyshev).
  double boundary_precision = 0;
  double boundary_recall = 0;
  // What the kernel's anchors see, over pixel pairs 5 and 10 px apart:
  // leak = share of same-label pairs whose GT segments differ (anchors that
  // would cross a depth edge; lower is better); connect = share of
  // same-segment pairs that carry the same label (anchors kept; higher is
  // better).
  double pair_leak = 0;
  double pair_connect = 0;
  // With a textureless mask: the share of textureless pixels (with a GT
  // segment) that carry a label, where the kernel needs anchors most; -1
  // without a mask.
  double textureless_coverage = -1;
  int num_areas = 0;
  int num_segments = 0;
};

// Reads a GT segment map (integer-valued floats) and maps ignored ids
// (negative or `no_surface_id`) to -1; throws naming the file.
Grid<int32_t> ReadSegmentMap(const std::string& path, int no_surface_id = 0);

// `segments` uses -1 for ignored pixels (as ReadSegmentMap returns them);
// `textureless`, if given, is nonzero at textureless pixels.
PriorScore ScoreLabels(const LabelMap& labels,
                       const Grid<int32_t>& segments,
                       int tolerance = 2,
                       const Grid<uint8_t>* textureless = nullptr);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
