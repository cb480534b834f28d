// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// What one run of dvp_patch_match_stereo is, once the controller has read
// the workspace: the settings, the problems, the schedule of passes over
// them and the maps it ends with; and what the run did (its summary). The
// parts of a run that the controller orchestrates read it; none of them
// changes it.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "colmap/mvs/dvp/stereo/problem_config.h"
#include "colmap/mvs/dvp/stereo/run_settings.h"
#include "colmap/mvs/dvp/stereo/schedule.h"
#include "colmap/mvs/dvp/stereo/workspace.h"

namespace colmap {
namespace mvs {
namespace dvp {

struct StereoRun {
  RunSettings settings;  // what the options mean for this workspace (ResolveRunSettings)
  std::vector<StereoProblem> problems;  // the usable ones of patch-match.cfg, in its order
  std::vector<size_t> order;            // the order a pass runs them in (problem_order.h)
  std::vector<int> images;              // every reference and source image, sorted
  std::vector<SchedulePass> schedule;
  int num_scales = 0;
  MapType output_type = MapType::kGeometric;  // the maps of the final pass
};

struct DvpRunSummary {
  int num_problems = 0;
  int num_skipped = 0;  // outputs existed already (resume)
  int resumed_from_pass = -1;  // the first pass this run computed, if it resumes
  int num_scales = 0;
  int num_image_loads = 0;  // image pyramids read: more than the images when the cache is small
  std::string backend;
  double seconds = 0;
};

// The reference and source images of the problems (of those `selected`
// marks), sorted, each once.
std::vector<int> ImagesOf(const std::vector<StereoProblem>& problems);
std::vector<int> ImagesOf(const std::vector<StereoProblem>& problems,
                          const std::vector<bool>& selected);

// `pass <p> scale <s>/<n> <name> [writes <type> maps]` per pass, then the
// number of problems and the output type (--DvpPatchMatchStereo.list_passes),
// for drivers (one job array each) and people choosing
// --DvpPatchMatchStereo.pass.
void ListPasses(const StereoRun& run, std::ostream& out);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
