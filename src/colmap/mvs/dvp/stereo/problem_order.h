// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The order a pass runs its problems in. Results do not depend on it (a
// pass reads only the pass before); what the image cache hits does.
#pragma once

#include <cstddef>
#include <vector>

#include "colmap/mvs/dvp/stereo/problem_config.h"

namespace colmap {
namespace mvs {
namespace dvp {

// A permutation of the problems in which each problem shares as many images
// (reference and sources) as possible with the one before it; ties and
// problems that share none go by their order in patch-match.cfg. Greedy,
// over the problems that share an image only, so it stays fast on
// thousands of problems.
std::vector<size_t> CacheFriendlyOrder(const std::vector<StereoProblem>& problems);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
