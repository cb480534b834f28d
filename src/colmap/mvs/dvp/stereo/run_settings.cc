// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/run_settings.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// The options' kernel parameters, the angles in radians.
KernelParams FromOptions(const KernelOptions& k) {
  KernelParams p;
#define DVP_OPTION(type, name, default_value, min, max, unit, help) p.name = k.name;
#define DVP_ANGLE(name, default_deg, min_deg, max_deg, help) \
  p.name = RadiansFromDegrees(k.name##_deg);
#include "colmap/mvs/dvp/kernel/kernel_params.inc"
  return p;
}

// The paper's ablation switches: off turns off all their parts, whatever
// the parts' own options say.
void ApplyAblationSwitches(const DvpPatchMatchOptions& options, KernelParams* p) {
  if (!options.cross_view_prior) {
    p->visibility_restoration = false;
    p->visibility_aware_anchors = false;
  }
  if (!options.geometry_prior) {
    p->normal_aggregation_propagation = false;
    p->normal_aggregation_refinement = false;
    p->epipolar_depth_intervals = false;
  }
}

// Every component of ours beyond the paper off, and the final filter as it
// was before the suite chose ours (the paper's code's consistent-view
// minimum and this project's earlier cost limit).
void ApplyPaperConfiguration(RunSettings* s) {
  s->init_from_prior_depth = false;
  s->kernel.anchor_area_fallback = false;
  s->kernel.area_aware_patches = false;
  s->kernel.prior_depth_patches = false;
  s->kernel.planar_prior_weight = 0.0f;
  s->kernel.depth_range_from_prior = false;
  s->kernel.depth_fitted_normals = false;
  s->kernel.cost_anchors = kNumAnchors;
  s->kernel.anchor_share_block = 1;
  s->kernel.filter_min_num_consistent = kPaperFilterMinConsistentViews;
  s->kernel.filter_max_cost = kPaperFilterMaxCost;
}

// Every part that reads a prior map off.
void DropPriors(RunSettings* s) {
  s->init_from_prior_depth = false;
  s->kernel.edge_aligned_anchors = false;
  s->kernel.area_aware_patches = false;
  s->kernel.prior_depth_patches = false;
  s->kernel.planar_prior_weight = 0.0f;
  s->kernel.depth_range_from_prior = false;
}

bool ReadsLabels(const RunSettings& s) {
  const KernelParams& p = s.kernel;
  return (p.use_anchors && p.edge_aligned_anchors) || p.area_aware_patches ||
         p.planar_prior_weight > 0;
}

bool ReadsPriorDepth(const RunSettings& s) {
  const KernelParams& p = s.kernel;
  return s.init_from_prior_depth || p.planar_prior_weight > 0 || p.depth_range_from_prior ||
         p.prior_depth_patches;
}

}  // namespace

RunSettings ResolveRunSettings(const DvpPatchMatchOptions& options, bool workspace_has_priors) {
  RunSettings s;
  s.kernel = FromOptions(options.kernel);
  s.init_from_prior_depth = options.init_from_prior_depth;
  ApplyAblationSwitches(options, &s.kernel);
  if (options.paper_configuration) ApplyPaperConfiguration(&s);
  s.runs_without_priors = (ReadsLabels(s) || ReadsPriorDepth(s)) && !workspace_has_priors;
  if (s.runs_without_priors) DropPriors(&s);
  s.reads_labels = ReadsLabels(s);
  s.reads_prior_depth = ReadsPriorDepth(s);
  return s;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
