// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/workspace/workspace_paths.h"

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// COLMAP's stereo_fusion and the benchmark find the maps by these names.
TEST(WorkspacePaths, SpellsColmapsLayout) {
  const WorkspacePaths paths("/data/ws");
  EXPECT_EQ(paths.ImagePath("cam1/a.jpg"), "/data/ws/images/cam1/a.jpg");
  EXPECT_EQ(paths.SparseDir(), "/data/ws/sparse");
  EXPECT_EQ(paths.PatchMatchConfigPath(), "/data/ws/stereo/patch-match.cfg");
  EXPECT_EQ(paths.DepthMapPath("a.jpg", MapType::kGeometric),
            "/data/ws/stereo/depth_maps/a.jpg.geometric.bin");
  EXPECT_EQ(paths.NormalMapPath("a.jpg", MapType::kPhotometric),
            "/data/ws/stereo/normal_maps/a.jpg.photometric.bin");
}

TEST(WorkspacePaths, SpellsWhatColmapDvpAdds) {
  const WorkspacePaths paths("ws/");
  EXPECT_EQ(paths.PriorsDir(), "ws/stereo/dvp_priors");
  EXPECT_EQ(paths.ResumeDir(), "ws/stereo/dvp_resume");
  EXPECT_EQ(paths.LockPrefix("dvp_prior_extractor"), "ws/stereo/.dvp_prior_extractor");
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
