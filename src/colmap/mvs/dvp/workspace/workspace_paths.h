// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The layout of a COLMAP dense workspace, as both commands and the
// benchmark read and write it: images/, sparse/, and under stereo/ COLMAP's
// patch-match.cfg and depth and normal maps, and what colmap-dvp adds there
// (dvp_priors/, dvp_resume/, the commands' lock files). The one place that
// spells these names.
#pragma once

#include <string>

namespace colmap {
namespace mvs {
namespace dvp {

// The two kinds of maps, named as COLMAP names them in its file names.
enum class MapType { kPhotometric, kGeometric };
const char* MapTypeName(MapType type);
// <image name>.<type name>.bin, COLMAP's file name of a map.
std::string MapFileName(const std::string& image_name, const std::string& type_name);

class WorkspacePaths {
 public:
  explicit WorkspacePaths(std::string root);

  const std::string& Root() const { return root_; }
  std::string ImagesDir() const;
  // images/<image name>.
  std::string ImagePath(const std::string& image_name) const;
  std::string SparseDir() const;
  std::string StereoDir() const;
  std::string PatchMatchConfigPath() const;
  std::string DepthMapsDir() const;
  std::string NormalMapsDir() const;
  // stereo/{depth,normal}_maps/<image name>.<type>.bin, as COLMAP names them.
  std::string DepthMapPath(const std::string& image_name, MapType type) const;
  std::string NormalMapPath(const std::string& image_name, MapType type) const;
  // stereo/dvp_priors: dvp_prior_extractor's outputs (priors/prior_io.h).
  std::string PriorsDir() const;
  // stereo/dvp_resume: the pass states of a resumable stereo run.
  std::string ResumeDir() const;
  // stereo/.<command>: the prefix of a command's lock files.
  std::string LockPrefix(const std::string& command) const;

 private:
  std::string root_;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
