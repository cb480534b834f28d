// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#pragma once

namespace colmap {

// `colmap dvp_prior_extractor --workspace_path DIR [--DvpPriors.* ...]`:
// the depth-edge aligned prior of every image of a dense workspace, written
// to DIR/stereo/dvp_priors/ (see mvs/dvp/priors/prior_io.h).
int RunDvpPriorExtractor(int argc, char** argv);

}  // namespace colmap
