// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Where the evaluator finds things. A scene is a COLMAP dense workspace
// plus gt/ (written by dvp_make_scene, the benchmark's own layout); a
// method's output is a dense workspace with stereo/depth_maps and, after
// stereo_fusion, fused.ply.
// <name> is the full image name, e.g. view_000.png.
#pragma once

#include "colmap/mvs/dvp/workspace/workspace_paths.h"
#include "colmap/util/misc.h"

#include <string>

namespace colmap {
namespace dvp_eval {

inline std::string GtDir(const std::string& scene) {
  return JoinPaths(scene, "gt");
}
inline std::string GtDepthPath(const std::string& scene,
                               const std::string& name) {
  return JoinPaths(scene, "gt", "depth_maps", name + ".bin");
}
inline std::string GtNormalPath(const std::string& scene,
                                const std::string& name) {
  return JoinPaths(scene, "gt", "normal_maps", name + ".bin");
}
inline std::string GtTexturelessPath(const std::string& scene,
                                     const std::string& name) {
  return JoinPaths(scene, "gt", "textureless", name + ".png");
}
inline std::string GtPointsPath(const std::string& scene) {
  return JoinPaths(scene, "gt", "points.ply");
}
// The workspace's own files are where the library's layout puts them
// (colmap/mvs/dvp/workspace/workspace_paths.h). input_type: "geometric" or
// "photometric", as patch_match_stereo names its outputs.
inline std::string EstimatedDepthPath(const std::string& workspace,
                                      const std::string& name,
                                      const std::string& input_type) {
  return JoinPaths(mvs::dvp::WorkspacePaths(workspace).DepthMapsDir(),
                   mvs::dvp::MapFileName(name, input_type));
}
inline std::string EstimatedNormalPath(const std::string& workspace,
                                       const std::string& name,
                                       const std::string& input_type) {
  return JoinPaths(mvs::dvp::WorkspacePaths(workspace).NormalMapsDir(),
                   mvs::dvp::MapFileName(name, input_type));
}
inline std::string PatchMatchConfigPath(const std::string& workspace) {
  return mvs::dvp::WorkspacePaths(workspace).PatchMatchConfigPath();
}
inline std::string ImagePath(const std::string& workspace,
                             const std::string& name) {
  return mvs::dvp::WorkspacePaths(workspace).ImagePath(name);
}
// The scene's own model when it has one, else the workspace's.
inline std::string SparsePath(const std::string& scene,
                              const std::string& workspace) {
  const std::string scene_sparse = mvs::dvp::WorkspacePaths(scene).SparseDir();
  return ExistsDir(scene_sparse) ? scene_sparse
                                 : mvs::dvp::WorkspacePaths(workspace).SparseDir();
}

}  // namespace dvp_eval
}  // namespace colmap
