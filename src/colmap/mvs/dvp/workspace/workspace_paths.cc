// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/workspace/workspace_paths.h"

#include <utility>

#include "colmap/util/misc.h"

namespace colmap {
namespace mvs {
namespace dvp {

const char* MapTypeName(MapType type) {
  return type == MapType::kGeometric ? "geometric" : "photometric";
}

std::string MapFileName(const std::string& image_name, const std::string& type_name) {
  return image_name + "." + type_name + ".bin";
}

WorkspacePaths::WorkspacePaths(std::string root) : root_(std::move(root)) {}

std::string WorkspacePaths::ImagesDir() const { return JoinPaths(root_, "images"); }

std::string WorkspacePaths::ImagePath(const std::string& image_name) const {
  return JoinPaths(ImagesDir(), image_name);
}

std::string WorkspacePaths::SparseDir() const { return JoinPaths(root_, "sparse"); }

std::string WorkspacePaths::StereoDir() const { return JoinPaths(root_, "stereo"); }

std::string WorkspacePaths::PatchMatchConfigPath() const {
  return JoinPaths(StereoDir(), "patch-match.cfg");
}

std::string WorkspacePaths::DepthMapsDir() const { return JoinPaths(StereoDir(), "depth_maps"); }

std::string WorkspacePaths::NormalMapsDir() const {
  return JoinPaths(StereoDir(), "normal_maps");
}

std::string WorkspacePaths::DepthMapPath(const std::string& image_name, MapType type) const {
  return JoinPaths(DepthMapsDir(), MapFileName(image_name, MapTypeName(type)));
}

std::string WorkspacePaths::NormalMapPath(const std::string& image_name, MapType type) const {
  return JoinPaths(NormalMapsDir(), MapFileName(image_name, MapTypeName(type)));
}

std::string WorkspacePaths::PriorsDir() const { return JoinPaths(StereoDir(), "dvp_priors"); }

std::string WorkspacePaths::ResumeDir() const { return JoinPaths(StereoDir(), "dvp_resume"); }

std::string WorkspacePaths::LockPrefix(const std::string& command) const {
  return JoinPaths(StereoDir(), "." + command);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
