// Options of `colmap dvp_patch_match_stereo` (--DvpPatchMatchStereo.xxx).
// Defaults are the paper's parameters where it gives them, else APD-MVS's
// or COLMAP's.
#pragma once

#include <string>

#include "colmap/mvs/dvp/kernel/pass_context.h"

namespace colmap {
namespace mvs {
namespace dvp {

struct DvpPatchMatchOptions {
  // Workspace, as in PatchMatchStereo.
  int max_image_size = -1;
  std::string gpu_index = "-1";   // comma-separated; -1: all GPUs
  std::string backend = "auto";   // auto (CUDA if present, else CPU) | cuda | cpu
  int num_threads = -1;           // CPU backend threads; -1: all cores
  double cache_size = 32.0;       // GB of images kept in memory
  // Depth range; <= 0: from the sparse points, as COLMAP computes it.
  double depth_min = -1;
  double depth_max = -1;

  // Schedule: coarse to fine; each scale runs one photometric pass, then
  // num_geom_passes geometric passes (when geom_consistency), then the filter.
  int num_scales = -1;            // -1: until the coarsest long side <= coarsest_max_size
  int coarsest_max_size = 1000;
  int num_iterations = 3;         // per pass
  bool geom_consistency = true;
  int num_geom_passes = 2;
  int seed = 0;

  // Matching cost: 1 - bilateral-weighted NCC on 11x11 patches, every other
  // row and column.
  int window_radius = 5;
  int window_step = 2;
  double sigma_color = 0.2;
  double sigma_spatial = 5.0;

  // Deformable PatchMatch.
  bool use_anchors = true;
  bool edge_aligned_anchors = true;  // S' = anchors inside p's homogeneous area
  int centre_patch_step = 5;         // paper: centre B_p sampled every 5 px
  int anchor_patch_step = 2;         // paper: anchor B_s sampled every 2 px
  double lambda = 0.25;
  int min_anchors = 4;
  // An anchor patch the plane warps out of a source image: 0 costs the
  // maximum (APD), 1 is left out for that plane, 2 is left out of the view
  // when the pixel's current plane warps it out (see pass_context.h).
  int anchor_outside_source = 0;
  int anchor_max_radius = -1;        // px at the current scale; -1: half the long side
  // Ours, beyond the paper (see KernelParams): a sector with no anchor in
  // p's area takes one from any area; the planar prior's weight (0: off)
  // and its depth and normal tolerances.
  bool anchor_area_fallback = false;
  bool area_aware_patches = false;  // p's patch ignores other areas' samples
  double planar_prior_weight = 0.0;
  double planar_prior_depth_sigma = 0.02;
  double planar_prior_normal_sigma_deg = 15.0;
  double reliable_max_cost = 0.5;
  double reliable_margin = 0.1;

  // Cross-view prior (visibility maps): restoration by round-trip
  // reprojection within epsilon px, and per-view anchor sets S''_ij.
  bool cross_view_prior = true;  // off: both parts off (the paper's w/o Cro.)
  bool visibility_restoration = true;
  bool visibility_aware_anchors = true;
  double restoration_max_error = 2.0;  // epsilon

  // Geometry-driven propagation and refinement.
  bool geometry_prior = true;  // off: all three parts off (w/o Geo.)
  bool normal_aggregation_propagation = true;
  bool normal_aggregation_refinement = true;
  bool epipolar_depth_intervals = true;
  double interval_alpha = 1.0;
  double interval_beta = 4.0;
  int interval_mu = 3;

  // Refinement.
  double depth_perturbation = 0.02;  // the fixed ratio epipolar intervals replace
  double normal_perturbation_deg = 15;

  // Geometric consistency: cost + geom_consistency_regularizer * min(err, max).
  double geom_consistency_regularizer = 0.2;
  double geom_consistency_max_cost = 3.0;

  // Final filter.
  double filter_max_cost = 0.8;
  int filter_min_num_consistent = 1;
  double filter_geom_consistency_max_error = 1.0;
  double filter_max_rel_depth_diff = 0.01;

  // Priors (colmap dvp_prior_extractor): <workspace>/stereo/dvp_priors unless set.
  std::string prior_path;
  bool init_from_prior_depth = false;

  // Problems whose outputs exist are skipped unless this is set.
  bool overwrite = false;

  // Throws std::invalid_argument naming the option and the valid range.
  void Check() const;

  // The kernel parameters these options give (depth range and per-pass
  // fields are filled in by the controller).
  KernelParams ToKernelParams() const;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
