// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/exe/dvp_commands.h"

#include "colmap/exe/dvp_patch_match_command.h"
#include "colmap/exe/dvp_prior_extractor_command.h"

namespace colmap {

void AddDvpCommands(
    std::vector<std::pair<std::string, DvpCommandFunc>>* commands) {
  // Each command is added here once it is complete; see README.md.
  commands->emplace_back("dvp_prior_extractor", &RunDvpPriorExtractor);
  commands->emplace_back("dvp_patch_match_stereo", &RunDvpPatchMatchStereo);
}

}  // namespace colmap
