// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/image_name.h"

#include <sstream>

namespace colmap {
namespace mvs {
namespace dvp {

std::string UnsafeImageNameReason(const std::string& name) {
  if (!name.empty() && name.front() == '/') return "is absolute";
  std::istringstream components(name);
  std::string component;
  while (std::getline(components, component, '/')) {
    if (component == "..") return "has a '..' component";
  }
  return "";
}

std::string UnsafeImageNameMessage(const std::string& name, const std::string& reason) {
  return "image name '" + name + "' " + reason +
         ": the outputs of an image are written at <workspace>/stereo/<folder>/<image "
         "name>.<suffix>, so it would write outside the workspace. Name the image by its "
         "path relative to images/, without '..' (in the sparse model and in "
         "stereo/patch-match.cfg).";
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
