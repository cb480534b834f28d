// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// What a run of dvp_patch_match_stereo does with its options: the one
// place that applies the paper's configuration, the ablation switches,
// the run without priors and the angles' degrees. The controller resolves
// them once, at the start of a run, and reads only the result.
#pragma once

#include "colmap/mvs/dvp/kernel/pass_context.h"
#include "colmap/mvs/dvp/stereo/patch_match_options.h"

namespace colmap {
namespace mvs {
namespace dvp {

struct RunSettings {
  // The parameters of every pass; the controller adds each problem's depth
  // range and anchor radius and the per-pass fields.
  KernelParams kernel;
  // The first pass starts from the prior's coarse depth.
  bool init_from_prior_depth = false;
  // Which prior maps the run reads: the labels (edge-aligned anchors,
  // area-aware patches, the planar prior) and the aligned monocular depth
  // (init_from_prior_depth, the planar prior, depth_range_from_prior,
  // prior_depth_patches).
  bool reads_labels = false;
  bool reads_prior_depth = false;
  // The options use priors that the workspace lacks: every part that reads
  // them is off, as stock DVP runs without its prior maps.
  bool runs_without_priors = false;
};

// Everything that reads a prior map off, when the options use priors and
// the workspace has none (dvp_prior_extractor has not run); the rest as
// the options say.
RunSettings ResolveRunSettings(const DvpPatchMatchOptions& options, bool workspace_has_priors);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
