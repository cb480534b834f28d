// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// What the controller keeps of every image of a run: its image pyramid with
// intrinsics per scale, its pose, and the prior's maps. Built from the
// workspace's files once per run.
#pragma once

#include <string>
#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/stereo/workspace.h"

namespace colmap {
namespace mvs {
namespace dvp {

struct ImageScale {
  HostImage gray;
  Intrinsics K;
};

struct ViewInfo {
  std::string name;
  std::vector<ImageScale> scales;  // index 0 = finest
  HostImage labels;                // at the finest working size; empty: none
  HostImage prior_depth;           // aligned metric depth of the prior; empty: none
  Rigid world_to_cam;
};

// The image, pose and intrinsics of an image at num_scales scales, each
// half the size of the one before (no prior maps: the controller decides
// which images need them).
ViewInfo ReadView(const DvpWorkspace& workspace, int image_idx, int num_scales);
// The same without pixels (the images' sizes are set, their data empty),
// from the model alone: what every image of a run keeps in memory.
ViewInfo ReadViewGeometry(const DvpWorkspace& workspace, int image_idx, int num_scales);

// The source's pose relative to the reference, for a PassSource.
Rigid SourceFromReference(const ViewInfo& src, const ViewInfo& ref);
Rigid Inverse(const Rigid& a);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
