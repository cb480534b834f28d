// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/prior_options.h"

#include <filesystem>
#include <stdexcept>

#include "colmap/util/logging.h"

namespace colmap {
namespace mvs {
namespace dvp {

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
  CHECK_OPTION_GE(min_region_size, 3);
  CHECK_OPTION_GE(sigma, -1.0);
  CHECK_OPTION_LE(sigma, 1.0);
  CHECK_OPTION_GT(gamma, 0.0);
  CHECK_OPTION_GE(kappa, 0.0);
  CHECK_OPTION_LE(kappa, 1.0);
  CHECK_OPTION_GT(delta, 0.0);
  CHECK_OPTION_GT(epsilon, 0.0);
  CHECK_OPTION_GT(similarity_offset_scale, 0.0);
  CHECK_OPTION_GE(edge_smoothing, 0.0);
  CHECK_OPTION_GE(edge_min_threshold, 0.0);
  CHECK_OPTION_GE(edge_noise_factor, 0.0);
  CHECK_OPTION_GE(ransac_iterations, 1);
  CHECK_OPTION_GE(min_alignment_points, 2);
  CHECK_OPTION_GT(alignment_inlier_threshold, 0.0);
  CHECK_OPTION_GE(cross_view_weight, 0.0);
  CHECK_OPTION_GE(cross_view_neighbors, 1);
  CHECK_OPTION_NE(num_threads, 0);
  CHECK_OPTION_GE(num_threads, -1);
  try {
    Selection();
  } catch (const std::invalid_argument& error) {
    LOG(ERROR) << error.what();
    return false;
  }
  return true;
}

ShardSelection DvpPriorOptions::Selection() const {
  return ShardSelection::Parse(shard, image_names, "--DvpPriors.");
}

std::string DvpPriorOptions::MonoDepthDir(const std::string& workspace_path) const {
  return mono_depth_path.empty() ? (std::filesystem::path(workspace_path) / "mono_depth").string()
                                 : mono_depth_path;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
