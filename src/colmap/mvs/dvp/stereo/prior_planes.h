// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Initial planes from the aligned coarse depth (init_from_prior_depth): the
// prior's depth with the normal of the surface the prior shows around the
// pixel. A random normal is what a textureless pixel's photometric cost
// cannot correct, and a tilted plane spreads through propagation; the
// coarse depth's own surface normal is a far better start there.
#pragma once

#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"

namespace colmap {
namespace mvs {
namespace dvp {

struct PriorPlaneOptions {
  // Neighbours this many pixels away on either side give the tangents.
  int step = 2;
  // A relative depth change between the two neighbours larger than this is
  // an edge (foreground against background), not one surface.
  float max_rel_jump = 0.2f;
  // Planes seen this close to edge-on (|cos| of normal and ray) are no
  // start: they are usually two surfaces blurred together.
  float min_abs_cos = 0.05f;
};

// Per pixel of `depth` (row-major, K at its size), the prior's depth and
// the normal from central differences of its back-projected neighbours,
// facing the camera. Where a neighbour has no depth, the depth jumps or the
// plane is edge-on, the normal is (0, 0, 0), which the kernel's
// initialisation replaces by a random facing normal; depth <= 0 stays
// (the kernel then draws a random plane).
std::vector<Plane> PlanesFromPriorDepth(const HostImage& depth, const Intrinsics& K,
                                        const PriorPlaneOptions& options = PriorPlaneOptions());

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
