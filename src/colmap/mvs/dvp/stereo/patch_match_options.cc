// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/patch_match_options.h"

#include <sstream>
#include <stdexcept>

#include "colmap/math/math.h"
#include "colmap/mvs/dvp/kernel/matching_cost.h"
#include "colmap/util/string.h"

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

// The kernel's parameters, named as their options.
void CheckKernelParams(const KernelParams& k) {
  if (k.depth_min > 0 && k.depth_max > 0 && k.depth_min >= k.depth_max) {
    throw std::invalid_argument("--DvpPatchMatchStereo.depth_min must be below depth_max.");
  }
  CheckRange("num_iterations", k.num_iterations, 1, 100);
  CheckRange("window_radius", k.patch_radius, 1, 10);
  CheckRange("window_step", k.patch_step, 1, k.patch_radius);
  CheckRange("centre_patch_step", k.centre_patch_step, 1, k.patch_radius);
  CheckRange("anchor_patch_step", k.anchor_patch_step, 1, k.patch_radius);
  for (int step : {k.patch_step, k.centre_patch_step, k.anchor_patch_step}) {
    const int side = PatchSide(k.patch_radius, step);
    if (side * side > kMaxPatchSamples) {
      std::ostringstream msg;
      msg << "A window of radius " << k.patch_radius << " sampled every " << step
          << " px has " << side * side << " samples; at most " << kMaxPatchSamples
          << " are supported (use a step >= 2 for radius 5).";
      throw std::invalid_argument(msg.str());
    }
  }
  CheckRange("sigma_color", k.sigma_color, 1e-3f, 10.0f);
  CheckRange("sigma_spatial", k.sigma_spatial, 1e-3f, 100.0f);
  CheckRange("lambda", k.lambda, 0.0f, 1.0f);
  CheckRange("min_anchors", k.min_anchors, 1, kNumAnchors);
  CheckRange("anchor_outside_source", k.anchor_outside_source, 0, 2);
  CheckRange("reliable_max_cost", k.reliable_max_cost, 0.0f, 2.0f);
  CheckRange("reliable_margin", k.reliable_margin, 0.0f, 2.0f);
  CheckRange("depth_perturbation", k.depth_perturbation, 0.0f, 1.0f);
  CheckRange("restoration_max_error", k.restoration_max_error, 0.0f, 100.0f);
  CheckRange("interval_alpha", k.interval_alpha, 0.01f, 100.0f);
  CheckRange("interval_beta", k.interval_beta, 0.01f, 100.0f);
  CheckRange("interval_mu", k.interval_mu, 1, kMaxSourceViews);
  CheckRange("geom_consistency_regularizer", k.geom_weight, 0.0f, 10.0f);
  CheckRange("geom_consistency_max_cost", k.geom_max_error, 0.0f, 100.0f);
  CheckRange("filter_max_cost", k.filter_max_cost, 0.0f, 100.0f);
  CheckRange("filter_min_num_consistent", k.filter_min_consistent_views, 0, kMaxSourceViews);
  CheckRange("filter_geom_consistency_max_error", k.filter_max_reproj_error, 0.0f, 100.0f);
  CheckRange("filter_max_rel_depth_diff", k.filter_max_rel_depth_diff, 0.0f, 1.0f);
}

}  // namespace

void DvpPatchMatchOptions::Check() const {
  if (!(cache_size > 0)) {
    throw std::invalid_argument("--DvpPatchMatchStereo.cache_size must be positive (GB).");
  }
  if (max_image_size == 0 || max_image_size < -1) {
    throw std::invalid_argument("--DvpPatchMatchStereo.max_image_size must be -1 or positive.");
  }
  if (backend != "auto" && backend != "cuda" && backend != "cpu") {
    throw std::invalid_argument("--DvpPatchMatchStereo.backend is '" + backend +
                                "'; it must be auto, cuda or cpu.");
  }
  const std::vector<int> gpus = GpuIndices();  // its syntax, on every backend
  if (backend == "cpu" && !gpus.empty()) {
    throw std::invalid_argument("--DvpPatchMatchStereo.gpu_index " + gpu_index +
                                " names GPUs, but --DvpPatchMatchStereo.backend is cpu; pass "
                                "gpu_index -1 (the CPU backend takes no GPU index).");
  }
  CheckRange("num_scales", num_scales, -1, 8);
  if (num_scales == 0) throw std::invalid_argument("--DvpPatchMatchStereo.num_scales must not be 0.");
  CheckRange("coarsest_max_size", coarsest_max_size, 16, 100000);
  CheckRange("num_geom_passes", num_geom_passes, 0, 10);
  if (geom_consistency && num_geom_passes < 1) {
    throw std::invalid_argument(
        "--DvpPatchMatchStereo.geom_consistency 1 needs num_geom_passes >= 1 (or set "
        "geom_consistency 0 for photometric maps only).");
  }
  CheckRange("normal_perturbation_deg", normal_perturbation_deg, 0.0, 90.0);
  CheckRange("planar_prior_weight", kernel.planar_prior_weight, 0.0f, 10.0f);
  CheckRange("planar_prior_depth_sigma", kernel.planar_prior_depth_sigma, 1e-4f, 1.0f);
  CheckRange("prior_patch_tolerance", kernel.prior_patch_tolerance, 1e-3f, 10.0f);
  CheckRange("planar_prior_normal_sigma_deg", planar_prior_normal_sigma_deg, 0.1, 90.0);
  CheckKernelParams(kernel);
  CheckRange("pass", pass, -1, 1000);
  if (pass < 0 && !Selection().All()) {
    throw std::invalid_argument(
        "--DvpPatchMatchStereo.shard and image_names need --DvpPatchMatchStereo.pass: the "
        "passes of a schedule wait for each other, so only one pass at a time can be sharded.");
  }
}

ShardSelection DvpPatchMatchOptions::Selection() const {
  return ShardSelection::Parse(shard, image_names, "--DvpPatchMatchStereo.");
}

std::vector<int> DvpPatchMatchOptions::GpuIndices() const {
  std::string spec = gpu_index;
  StringTrim(&spec);
  if (spec.empty() || spec == "-1") return {};
  std::vector<int> gpus;
  for (std::string item : StringSplit(spec, ",")) {
    StringTrim(&item);
    const bool digits = !item.empty() && item.size() <= 4 &&
                        item.find_first_not_of("0123456789") == std::string::npos;
    if (!digits) {
      throw std::invalid_argument("--DvpPatchMatchStereo.gpu_index '" + gpu_index +
                                  "' is not -1 or a comma-separated list of GPU indices "
                                  "(0, 1, ...).");
    }
    gpus.push_back(std::stoi(item));
  }
  return gpus;
}

KernelParams DvpPatchMatchOptions::ToKernelParams() const {
  KernelParams p = kernel;
  p.visibility_restoration = cross_view_prior && kernel.visibility_restoration;
  p.visibility_aware_anchors = cross_view_prior && kernel.visibility_aware_anchors;
  p.normal_aggregation_propagation = geometry_prior && kernel.normal_aggregation_propagation;
  p.normal_aggregation_refinement = geometry_prior && kernel.normal_aggregation_refinement;
  p.epipolar_depth_intervals = geometry_prior && kernel.epipolar_depth_intervals;
  p.normal_perturbation = static_cast<float>(DegToRad(normal_perturbation_deg));
  p.planar_prior_normal_sigma = static_cast<float>(DegToRad(planar_prior_normal_sigma_deg));
  if (paper_configuration) {
    p.anchor_area_fallback = false;
    p.area_aware_patches = false;
    p.prior_depth_patches = false;
    p.planar_prior_weight = 0.0f;
    p.depth_range_from_prior = false;
    p.filter_min_consistent_views = kPaperFilterMinConsistentViews;
    p.filter_max_cost = kPaperFilterMaxCost;
  }
  return p;
}

bool DvpPatchMatchOptions::NeedsLabels() const {
  const KernelParams p = ToKernelParams();
  return (p.use_anchors && p.edge_aligned_anchors) || p.area_aware_patches ||
         p.planar_prior_weight > 0;
}

bool DvpPatchMatchOptions::NeedsPriorDepth() const {
  const KernelParams p = ToKernelParams();
  return InitFromPriorDepth() || p.planar_prior_weight > 0 || p.depth_range_from_prior ||
         p.prior_depth_patches;
}

bool DvpPatchMatchOptions::InitFromPriorDepth() const {
  return init_from_prior_depth && !paper_configuration;
}

DvpPatchMatchOptions DvpPatchMatchOptions::WithoutPriors() const {
  DvpPatchMatchOptions options = *this;
  options.init_from_prior_depth = false;
  options.kernel.edge_aligned_anchors = false;
  options.kernel.area_aware_patches = false;
  options.kernel.prior_depth_patches = false;
  options.kernel.planar_prior_weight = 0.0f;
  options.kernel.depth_range_from_prior = false;
  return options;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
