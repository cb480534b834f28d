// The controller of `colmap dvp_patch_match_stereo`: reads a COLMAP dense
// workspace exactly as patch_match_stereo does, runs the coarse-to-fine
// schedule of passes over all problems on the chosen backends, and writes
// depth and normal maps in COLMAP's format for stock stereo_fusion.
#pragma once

#include <string>

#include "colmap/mvs/dvp/kernel/patch_match_options.h"

namespace colmap {
namespace mvs {
namespace dvp {

struct DvpRunSummary {
  int num_problems = 0;
  int num_skipped = 0;  // outputs existed already (resume)
  int num_scales = 0;
  std::string backend;
  double seconds = 0;
};

// Runs the whole workspace. Throws std::runtime_error with a message that
// names the offending file and the fix for bad input.
DvpRunSummary RunDvpPatchMatch(const DvpPatchMatchOptions& options,
                               const std::string& workspace_path,
                               const std::string& workspace_format = "COLMAP",
                               const std::string& config_path = "");

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
