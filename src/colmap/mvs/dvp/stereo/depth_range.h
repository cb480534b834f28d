// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// A problem's depth range: COLMAP's, from the sparse points an image sees,
// and ours, widened to the prior's coarse depth.
//
// Why widen: the sparse points lie on texture. A view that faces a plain
// wall at close range (the suite's failure (a)) has its points on the
// furniture behind, so the wall lies in front of COLMAP's range. Random
// hypotheses never reach it, and a start from the coarse depth there is
// thrown away as out of range (traced on furnished_a, view 4: a side wall
// at 0.7 to 1.5 m, whose area plane at 0.97 m fell below the range).
#pragma once

#include <utility>
#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"

namespace colmap {
namespace mvs {
namespace dvp {

// (min, max); min <= 0 means no range.
using DepthRange = std::pair<float, float>;

// mvs::Model::ComputeDepthRanges for one image's depths: the 1st and 99th
// percentiles, stretched by a quarter; (-1, -1) when there are none.
// Reorders `depths`.
DepthRange StretchedDepthRange(std::vector<float>* depths);

// StretchedDepthRange of a depth map's positive pixels, read on a grid of
// at most about max_samples of them.
DepthRange DepthMapRange(const HostImage& depth, int max_samples = 65536);

// The smallest range holding both; a range without a positive min is none.
DepthRange UnionOfRanges(const DepthRange& a, const DepthRange& b);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
