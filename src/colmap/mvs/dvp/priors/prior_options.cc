// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/prior_options.h"

#include <filesystem>
#include <stdexcept>
#include <string>

#include "colmap/util/logging.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

const std::string kPrefix = std::string(kDvpPriorSection) + ".";

}  // namespace

bool DvpPriorOptions::Check() const {
  if (mono_depth_type != "inverse_depth" && mono_depth_type != "depth") {
    LOG(ERROR) << "DvpPriors.mono_depth_type must be inverse_depth or depth, "
                  "not '"
               << mono_depth_type << "'.";
    return false;
  }
  if (!coarse_depth_source.empty() && coarse_depth_source != "mono" &&
      coarse_depth_source != "depth_maps") {
    LOG(ERROR) << "DvpPriors.coarse_depth_source must be mono, depth_maps or "
                  "empty (automatic), not '"
               << coarse_depth_source << "'.";
    return false;
  }
  if (num_threads == 0) {
    LOG(ERROR) << "--" << kPrefix << "num_threads must be -1 (all cores) or positive.";
    return false;
  }
  try {
    VisitDvpPriorOptions(
        [this](const auto& spec, auto field) { CheckOptionRange(kPrefix, spec, field(*this)); });
    Selection();
  } catch (const std::invalid_argument& error) {
    LOG(ERROR) << error.what();
    return false;
  }
  return true;
}

ShardSelection DvpPriorOptions::Selection() const {
  return ShardSelection::Parse(shard, image_names, "--" + kPrefix);
}

std::string DvpPriorOptions::MonoDepthDir(const std::string& workspace_path) const {
  return mono_depth_path.empty() ? (std::filesystem::path(workspace_path) / "mono_depth").string()
                                 : mono_depth_path;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
