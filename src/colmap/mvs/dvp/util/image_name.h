// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Image names (of the sparse model, of patch-match.cfg) become paths: both
// commands write <folder>/<image name>.<suffix> (stereo/depth_maps,
// stereo/normal_maps, stereo/dvp_priors, stereo/dvp_resume) and read
// images/<image name>. A name that is absolute or climbs out with `..`
// would read and write outside the workspace, so it is refused by name.
// Subfolders (`cam1/0001.jpg`) are fine: COLMAP names images that way.
#pragma once

#include <string>

namespace colmap {
namespace mvs {
namespace dvp {

// Why `name` cannot be used as a path inside the workspace ("is absolute",
// "has a '..' component"), or "" when it can.
std::string UnsafeImageNameReason(const std::string& name);

// "image name '<name>' <reason>: ... <fix>", the message of both commands
// and of the readers that refuse the name (which prefix where they read it).
std::string UnsafeImageNameMessage(const std::string& name, const std::string& reason);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
