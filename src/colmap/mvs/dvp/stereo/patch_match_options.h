// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Options of `colmap dvp_patch_match_stereo` (--DvpPatchMatchStereo.xxx).
// Defaults are the paper's parameters where it gives them, else APD-MVS's
// or COLMAP's. The kernel's parameters and their defaults live in
// KernelParams only (pass_context.h); this struct holds them as `kernel` and
// adds what the controller decides: workspace, schedule, priors, and the
// switches of the paper's ablations over several kernel parameters.
#pragma once

#include <string>
#include <vector>

#include "colmap/mvs/dvp/kernel/pass_context.h"
#include "colmap/mvs/dvp/util/shard_selection.h"

namespace colmap {
namespace mvs {
namespace dvp {

struct DvpPatchMatchOptions {
  // Workspace, as in PatchMatchStereo.
  int max_image_size = -1;
  // Comma-separated GPU indices; -1 (or empty): all GPUs. The CPU backend
  // takes only -1 or empty: a GPU index there would be silently ignored.
  std::string gpu_index = "-1";
  std::string backend = "auto";   // auto (CUDA if present, else CPU) | cuda | cpu
  int num_threads = -1;           // CPU backend threads; -1: all cores
  // GB of host memory for image pyramids, prior maps and source depths, as
  // in PatchMatchStereo; the problems in flight hold what they read beyond it.
  double cache_size = 32.0;

  // Schedule: coarse to fine; each scale runs one photometric pass, then
  // num_geom_passes geometric passes (when geom_consistency), then the filter.
  int num_scales = -1;            // -1: until the coarsest long side <= coarsest_max_size
  int coarsest_max_size = 1000;
  bool geom_consistency = true;
  int num_geom_passes = 2;

  // The paper's ablation switches; off turns off all their kernel parts.
  bool cross_view_prior = true;  // visibility_restoration, visibility_aware_anchors (w/o Cro.)
  bool geometry_prior = true;    // the normal_aggregation_* and epipolar_depth_intervals (w/o Geo.)

  // The refinement's normal perturbation in degrees (KernelParams takes radians).
  double normal_perturbation_deg = kNormalPerturbationDeg;

  // The planar prior's normal tolerance in degrees (KernelParams takes radians).
  double planar_prior_normal_sigma_deg = kPlanarPriorNormalSigmaDeg;

  // Priors (colmap dvp_prior_extractor): <workspace>/stereo/dvp_priors unless set.
  std::string prior_path;
  // The first pass starts from the prior's aligned coarse depth and its
  // surface normals instead of random planes (ours; the paper starts
  // randomly). A textureless pixel's cost cannot pull a random plane to the
  // surface; the coarse depth is there already. The suite's choice.
  bool init_from_prior_depth = true;

  // Problems whose outputs exist are skipped unless this is set.
  bool overwrite = false;

  // Cluster runs (tools/dvp_slurm.py): one pass of the schedule (-1: the
  // whole schedule), and of its problems only shard "i/n" or the listed
  // reference images (comma-separated). The passes' states in
  // stereo/dvp_resume/ carry a run from one pass to the next.
  int pass = -1;
  std::string shard;
  std::string image_names;
  // Print the schedule's passes (one `pass <p> ...` line each) and exit.
  bool list_passes = false;

  // The paper's configuration, one switch away from the defaults: every
  // component of ours beyond the paper off (init_from_prior_depth,
  // anchor_area_fallback, area_aware_patches, prior_depth_patches,
  // planar_prior_weight, depth_range_from_prior) and the final filter as it was before the
  // suite chose ours (filter_min_num_consistent 1, as the paper's code
  // has it, and filter_max_cost 0.8), whatever those options say.
  bool paper_configuration = false;

  // Every other option: the parameters of a pass, with their defaults.
  KernelParams kernel;

  // Throws std::invalid_argument naming the option and the valid range.
  void Check() const;

  // gpu_index as numbers: empty for -1 or empty (all GPUs). Throws
  // std::invalid_argument naming the option when it is no list of integers
  // >= 0 (or -1 alone).
  std::vector<int> GpuIndices() const;

  // shard and image_names; throws std::invalid_argument as Check() does.
  ShardSelection Selection() const;

  // `kernel` with the switches and the perturbation applied (the depth range,
  // anchor radius and per-pass fields are the controller's to fill in).
  KernelParams ToKernelParams() const;

  // Which prior maps a run reads: the labels (edge-aligned anchors,
  // area-aware patches, the planar prior) and the aligned monocular depth
  // (init_from_prior_depth, the planar prior, depth_range_from_prior,
  // prior_depth_patches).
  bool NeedsLabels() const;
  bool NeedsPriorDepth() const;
  // init_from_prior_depth unless paper_configuration.
  bool InitFromPriorDepth() const;
  // These options without every part that reads the priors, for a
  // workspace that has none (dvp_prior_extractor has not run).
  DvpPatchMatchOptions WithoutPriors() const;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
