// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The coarse-to-fine schedule of a run of dvp_patch_match_stereo: per
// scale, coarsest first, a photometric pass and, with geom_consistency,
// num_geom_passes geometric ones. A pass's index is its place in the
// schedule: it seeds the pass's random streams and names its saved states
// (pass_checkpoint.h), so the schedule must be the same in every process of
// a run (resumed, or sharded over a job array).
#pragma once

#include <vector>

#include "colmap/mvs/dvp/stereo/workspace.h"

namespace colmap {
namespace mvs {
namespace dvp {

// One pass of the schedule over every unfinished problem.
struct SchedulePass {
  int index = 0;  // distinct per pass, for the random streams
  int scale = 0;
  bool geometric = false;
  const char* name = "";
  bool write_maps = false;  // at the finest scale, the last pass of its type
};

MapType MapTypeOf(const SchedulePass& pass);

// The passes in the order they run.
std::vector<SchedulePass> MakeSchedule(int num_scales, bool geom_consistency,
                                       int num_geom_passes);

// num_scales as the options ask (-1: automatic): the automatic choice halves
// the largest image side until it is at most coarsest_max_size, taking at
// most kMaxAutoScales scales.
int NumScalesFor(int num_scales_option, int max_side, int coarsest_max_size);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
