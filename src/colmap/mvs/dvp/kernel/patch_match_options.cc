#include "colmap/mvs/dvp/kernel/patch_match_options.h"

#include <sstream>
#include <stdexcept>

#include "colmap/mvs/dvp/kernel/matching_cost.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

template <class T>
void CheckRange(const char* name, T value, T min_value, T max_value) {
  if (value < min_value || value > max_value) {
    std::ostringstream msg;
    msg << "--DvpPatchMatchStereo." << name << " is " << value << "; it must lie in ["
        << min_value << ", " << max_value << "].";
    throw std::invalid_argument(msg.str());
  }
}

int PatchSide(int radius, int step) { return 2 * (radius / step) + 1; }

}  // namespace

void DvpPatchMatchOptions::Check() const {
  if (max_image_size == 0 || max_image_size < -1) {
    throw std::invalid_argument("--DvpPatchMatchStereo.max_image_size must be -1 or positive.");
  }
  if (backend != "auto" && backend != "cuda" && backend != "cpu") {
    throw std::invalid_argument("--DvpPatchMatchStereo.backend is '" + backend +
                                "'; it must be auto, cuda or cpu.");
  }
  if (depth_min > 0 && depth_max > 0 && depth_min >= depth_max) {
    throw std::invalid_argument("--DvpPatchMatchStereo.depth_min must be below depth_max.");
  }
  CheckRange("num_scales", num_scales, -1, 8);
  if (num_scales == 0) throw std::invalid_argument("--DvpPatchMatchStereo.num_scales must not be 0.");
  CheckRange("coarsest_max_size", coarsest_max_size, 16, 100000);
  CheckRange("num_iterations", num_iterations, 1, 100);
  CheckRange("num_geom_passes", num_geom_passes, 0, 10);
  if (geom_consistency && num_geom_passes < 1) {
    throw std::invalid_argument(
        "--DvpPatchMatchStereo.geom_consistency 1 needs num_geom_passes >= 1 (or set "
        "geom_consistency 0 for photometric maps only).");
  }
  CheckRange("window_radius", window_radius, 1, 10);
  CheckRange("window_step", window_step, 1, window_radius);
  CheckRange("centre_patch_step", centre_patch_step, 1, window_radius);
  CheckRange("anchor_patch_step", anchor_patch_step, 1, window_radius);
  for (int step : {window_step, centre_patch_step, anchor_patch_step}) {
    const int side = PatchSide(window_radius, step);
    if (side * side > kMaxPatchSamples) {
      std::ostringstream msg;
      msg << "A window of radius " << window_radius << " sampled every " << step
          << " px has " << side * side << " samples; at most " << kMaxPatchSamples
          << " are supported (use a step >= 2 for radius 5).";
      throw std::invalid_argument(msg.str());
    }
  }
  CheckRange("sigma_color", sigma_color, 1e-3, 10.0);
  CheckRange("sigma_spatial", sigma_spatial, 1e-3, 100.0);
  CheckRange("lambda", lambda, 0.0, 1.0);
  CheckRange("min_anchors", min_anchors, 1, kNumAnchors);
  CheckRange("anchor_outside_source", anchor_outside_source, 0, 2);
  CheckRange("planar_prior_weight", planar_prior_weight, 0.0, 10.0);
  CheckRange("planar_prior_depth_sigma", planar_prior_depth_sigma, 1e-4, 1.0);
  CheckRange("planar_prior_normal_sigma_deg", planar_prior_normal_sigma_deg, 0.1, 90.0);
  CheckRange("reliable_max_cost", reliable_max_cost, 0.0, 2.0);
  CheckRange("reliable_margin", reliable_margin, 0.0, 2.0);
  CheckRange("depth_perturbation", depth_perturbation, 0.0, 1.0);
  CheckRange("restoration_max_error", restoration_max_error, 0.0, 100.0);
  CheckRange("interval_alpha", interval_alpha, 0.01, 100.0);
  CheckRange("interval_beta", interval_beta, 0.01, 100.0);
  CheckRange("interval_mu", interval_mu, 1, kMaxSourceViews);
  CheckRange("normal_perturbation_deg", normal_perturbation_deg, 0.0, 90.0);
  CheckRange("geom_consistency_regularizer", geom_consistency_regularizer, 0.0, 10.0);
  CheckRange("geom_consistency_max_cost", geom_consistency_max_cost, 0.0, 100.0);
  CheckRange("filter_max_cost", filter_max_cost, 0.0, 100.0);
  CheckRange("filter_min_num_consistent", filter_min_num_consistent, 0, kMaxSourceViews);
  CheckRange("filter_geom_consistency_max_error", filter_geom_consistency_max_error, 0.0, 100.0);
  CheckRange("filter_max_rel_depth_diff", filter_max_rel_depth_diff, 0.0, 1.0);
}

KernelParams DvpPatchMatchOptions::ToKernelParams() const {
  KernelParams p;
  p.seed = static_cast<uint32_t>(seed);
  p.patch_radius = window_radius;
  p.patch_step = window_step;
  p.sigma_color = static_cast<float>(sigma_color);
  p.sigma_spatial = static_cast<float>(sigma_spatial);
  p.use_anchors = use_anchors;
  p.edge_aligned_anchors = edge_aligned_anchors;
  p.centre_patch_step = centre_patch_step;
  p.anchor_patch_step = anchor_patch_step;
  p.lambda = static_cast<float>(lambda);
  p.min_anchors = min_anchors;
  p.anchor_outside_source = anchor_outside_source;
  p.anchor_area_fallback = anchor_area_fallback;
  p.area_aware_patches = area_aware_patches;
  p.planar_prior_weight = static_cast<float>(planar_prior_weight);
  p.planar_prior_depth_sigma = static_cast<float>(planar_prior_depth_sigma);
  p.planar_prior_normal_sigma =
      static_cast<float>(planar_prior_normal_sigma_deg * 3.14159265358979 / 180.0);
  p.reliable_max_cost = static_cast<float>(reliable_max_cost);
  p.reliable_margin = static_cast<float>(reliable_margin);
  p.num_iterations = num_iterations;
  p.depth_perturbation = static_cast<float>(depth_perturbation);
  p.visibility_restoration = cross_view_prior && visibility_restoration;
  p.visibility_aware_anchors = cross_view_prior && visibility_aware_anchors;
  p.restoration_max_error = static_cast<float>(restoration_max_error);
  p.normal_aggregation_propagation = geometry_prior && normal_aggregation_propagation;
  p.normal_aggregation_refinement = geometry_prior && normal_aggregation_refinement;
  p.epipolar_depth_intervals = geometry_prior && epipolar_depth_intervals;
  p.interval_alpha = static_cast<float>(interval_alpha);
  p.interval_beta = static_cast<float>(interval_beta);
  p.interval_mu = interval_mu;
  p.normal_perturbation = static_cast<float>(normal_perturbation_deg * 3.14159265358979 / 180.0);
  p.geom_weight = static_cast<float>(geom_consistency_regularizer);
  p.geom_max_error = static_cast<float>(geom_consistency_max_cost);
  p.filter_max_cost = static_cast<float>(filter_max_cost);
  p.filter_max_reproj_error = static_cast<float>(filter_geom_consistency_max_error);
  p.filter_max_rel_depth_diff = static_cast<float>(filter_max_rel_depth_diff);
  p.filter_min_consistent_views = filter_min_num_consistent;
  return p;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
