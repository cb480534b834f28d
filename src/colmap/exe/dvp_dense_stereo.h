// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The dense steps of DVP-MVS for one undistorted workspace, as the commands,
// automatic_reconstructor and the Python binding run them.
#pragma once

#include <string>

#include "colmap/controllers/automatic_reconstruction.h"
#include "colmap/exe/dvp_options.h"

namespace colmap {

// dvp_prior_extractor. Throws std::runtime_error naming the failed images.
void ExtractDvpPriors(const mvs::dvp::DvpPriorOptions& options, const std::string& workspace_path);

// Priors, then DVP PatchMatch. Without monocular maps (<workspace>/mono_depth
// or DvpPriors.mono_depth_path), the prior's coarse depth comes from a first,
// photometric-only DVP pass without priors, which the second pass then
// overwrites. The shared options (options.shared, --Dvp.<name>) apply to
// both. Returns the input type stock fusion reads.
std::string RunDvpDenseStereo(const DvpDenseOptions& options, const std::string& workspace_path);

// automatic_reconstructor's --dense_stereo: "patch_match" keeps COLMAP's,
// "dvp" runs RunDvpDenseStereo with `dvp` after the quality preset. Throws
// std::invalid_argument for another method or quality.
void SetAutomaticDenseStereo(const std::string& method, const std::string& quality,
                             DvpDenseOptions dvp,
                             AutomaticReconstructionController::Options* options);

// Logs an error and returns false when a command got no workspace path.
bool CheckWorkspacePathGiven(const std::string& workspace_path);

}  // namespace colmap
