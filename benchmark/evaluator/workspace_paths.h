// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Where the evaluator finds things. A scene is a COLMAP dense workspace
// plus gt/ (written by dvp_make_scene); a method's output is a dense
// workspace with stereo/depth_maps and, after stereo_fusion, fused.ply.
// <name> is the full image name, e.g. view_000.png.
#pragma once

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
// input_type: "geometric" or "photometric", as patch_match_stereo names
// its outputs.
inline std::string EstimatedDepthPath(const std::string& workspace,
                                      const std::string& name,
                                      const std::string& input_type) {
  return JoinPaths(workspace, "stereo", "depth_maps",
                   name + "." + input_type + ".bin");
}
inline std::string EstimatedNormalPath(const std::string& workspace,
                                       const std::string& name,
                                       const std::string& input_type) {
  return JoinPaths(workspace, "stereo", "normal_maps",
                   name + "." + input_type + ".bin");
}
inline std::string PatchMatchConfigPath(const std::string& workspace) {
  return JoinPaths(workspace, "stereo", "patch-match.cfg");
}
inline std::string ImagePath(const std::string& workspace,
                             const std::string& name) {
  return JoinPaths(workspace, "images", name);
}
// The scene's own model when it has one, else the workspace's.
inline std::string SparsePath(const std::string& scene,
                              const std::string& workspace) {
  const std::string scene_sparse = JoinPaths(scene, "sparse");
  return ExistsDir(scene_sparse) ? scene_sparse
                                 : JoinPaths(workspace, "sparse");
}

}  // namespace dvp_eval
}  // namespace colmap
