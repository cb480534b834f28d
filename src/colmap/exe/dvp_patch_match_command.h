// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#pragma once

namespace colmap {

// `colmap dvp_patch_match_stereo`: DVP-MVS depth and normal maps for a COLMAP
// dense workspace, in the files patch_match_stereo writes.
int RunDvpPatchMatchStereo(int argc, char** argv);

}  // namespace colmap
