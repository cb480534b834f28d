// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The options of both commands, listed once: name, field and help text. The
// command line, project files (OptionManager) and the Python binding all
// take them from here, so a flag, an ini key and a Python attribute cannot
// drift apart. The defaults stay in the option structs.
#pragma once

#include "colmap/mvs/dvp/priors/prior_options.h"
#include "colmap/mvs/dvp/stereo/patch_match_options.h"

namespace colmap {

inline constexpr char kDvpPriorSection[] = "DvpPriors";
inline constexpr char kDvpPatchMatchSection[] = "DvpPatchMatchStereo";

// An accessor: options -> the field's reference.
#define DVP_FIELD(member) [](auto& options) -> auto& { return options.member; }

// Calls visit(name, accessor, help) for each --DvpPatchMatchStereo.<name>.
// Kernel parameters bind to KernelParams (options.kernel).
template <typename Visitor>
void VisitDvpPatchMatchOptionFields(Visitor&& visit) {
  visit("max_image_size", DVP_FIELD(max_image_size), "");
  visit("gpu_index", DVP_FIELD(gpu_index),
        "Comma-separated GPU indices, one worker each; -1: all GPUs");
  visit("backend", DVP_FIELD(backend), "{auto, cuda, cpu}");
  visit("num_threads", DVP_FIELD(num_threads), "CPU backend threads; -1: all");
  visit("cache_size", DVP_FIELD(cache_size),
        "GB of host memory for image pyramids, prior maps and source depths");
  visit("depth_min", DVP_FIELD(kernel.depth_min), "<= 0: from the sparse points");
  visit("depth_max", DVP_FIELD(kernel.depth_max), "<= 0: from the sparse points");
  visit("depth_range_from_prior", DVP_FIELD(kernel.depth_range_from_prior),
        "Widen the sparse points' depth range to the prior's coarse depth (ours)");
  visit("num_scales", DVP_FIELD(num_scales), "-1: automatic");
  visit("coarsest_max_size", DVP_FIELD(coarsest_max_size), "");
  visit("num_iterations", DVP_FIELD(kernel.num_iterations), "");
  visit("geom_consistency", DVP_FIELD(geom_consistency), "");
  visit("num_geom_passes", DVP_FIELD(num_geom_passes), "");
  visit("seed", DVP_FIELD(kernel.seed), "");
  visit("window_radius", DVP_FIELD(kernel.patch_radius), "");
  visit("window_step", DVP_FIELD(kernel.patch_step), "");
  visit("sigma_color", DVP_FIELD(kernel.sigma_color), "");
  visit("sigma_spatial", DVP_FIELD(kernel.sigma_spatial), "");
  visit("use_anchors", DVP_FIELD(kernel.use_anchors), "Deformable PatchMatch");
  visit("edge_aligned_anchors", DVP_FIELD(kernel.edge_aligned_anchors),
        "Keep anchors in p's homogeneous area (0: the paper's w/o Agn.)");
  visit("centre_patch_step", DVP_FIELD(kernel.centre_patch_step), "");
  visit("anchor_patch_step", DVP_FIELD(kernel.anchor_patch_step), "");
  visit("lambda", DVP_FIELD(kernel.lambda), "");
  visit("min_anchors", DVP_FIELD(kernel.min_anchors), "");
  visit("anchor_outside_source", DVP_FIELD(kernel.anchor_outside_source),
        "Anchor patch warped out of a source image: 0 max cost (APD), 1 skip per plane, 2 skip by the current plane");
  visit("anchor_max_radius", DVP_FIELD(kernel.anchor_max_radius),
        "px at the current scale; -1: half the long side");
  visit("anchor_area_fallback", DVP_FIELD(kernel.anchor_area_fallback),
        "Sector without an anchor in p's area takes one from any area (ours)");
  visit("area_aware_patches", DVP_FIELD(kernel.area_aware_patches),
        "p's patch ignores samples of other homogeneous areas (ours)");
  visit("prior_depth_patches", DVP_FIELD(kernel.prior_depth_patches),
        "Patches ignore samples off their centre's surface in the coarse depth (ours)");
  visit("prior_patch_tolerance", DVP_FIELD(kernel.prior_patch_tolerance),
        "relative inverse depth");
  visit("planar_prior_weight", DVP_FIELD(kernel.planar_prior_weight),
        "Planar prior for unreliable pixels, 0 off (ours, after ACMP)");
  visit("planar_prior_depth_sigma", DVP_FIELD(kernel.planar_prior_depth_sigma), "relative depth");
  visit("planar_prior_normal_sigma_deg", DVP_FIELD(planar_prior_normal_sigma_deg), "");
  visit("reliable_max_cost", DVP_FIELD(kernel.reliable_max_cost), "");
  visit("reliable_margin", DVP_FIELD(kernel.reliable_margin), "");
  visit("cross_view_prior", DVP_FIELD(cross_view_prior),
        "Visibility maps as a prior (0: both parts off, w/o Cro.)");
  visit("visibility_restoration", DVP_FIELD(kernel.visibility_restoration),
        "Restore visibility by round-trip reprojection (w/o Res.)");
  visit("visibility_aware_anchors", DVP_FIELD(kernel.visibility_aware_anchors),
        "Per-view anchor sets S''_ij (w/o Vis.)");
  visit("restoration_max_error", DVP_FIELD(kernel.restoration_max_error), "epsilon, px");
  visit("geometry_prior", DVP_FIELD(geometry_prior),
        "Geometry-driven propagation and refinement (0: w/o Geo.)");
  visit("normal_aggregation_propagation", DVP_FIELD(kernel.normal_aggregation_propagation),
        "(w/o Pro.)");
  visit("normal_aggregation_refinement", DVP_FIELD(kernel.normal_aggregation_refinement),
        "(w/o Ref.)");
  visit("epipolar_depth_intervals", DVP_FIELD(kernel.epipolar_depth_intervals), "(w/o Dep.)");
  visit("interval_alpha", DVP_FIELD(kernel.interval_alpha), "px");
  visit("interval_beta", DVP_FIELD(kernel.interval_beta), "px");
  visit("interval_mu", DVP_FIELD(kernel.interval_mu), "");
  visit("depth_perturbation", DVP_FIELD(kernel.depth_perturbation), "");
  visit("normal_perturbation_deg", DVP_FIELD(normal_perturbation_deg), "");
  visit("geom_consistency_regularizer", DVP_FIELD(kernel.geom_weight), "");
  visit("geom_consistency_max_cost", DVP_FIELD(kernel.geom_max_error), "");
  visit("filter_max_cost", DVP_FIELD(kernel.filter_max_cost), "");
  visit("filter_min_num_consistent", DVP_FIELD(kernel.filter_min_consistent_views), "");
  visit("filter_geom_consistency_max_error", DVP_FIELD(kernel.filter_max_reproj_error), "");
  visit("filter_max_rel_depth_diff", DVP_FIELD(kernel.filter_max_rel_depth_diff), "");
  visit("prior_path", DVP_FIELD(prior_path),
        "Priors of dvp_prior_extractor (a folder that must exist); empty: "
        "<workspace>/stereo/dvp_priors, without priors when it is absent");
  visit("init_from_prior_depth", DVP_FIELD(init_from_prior_depth),
        "First pass starts from the prior's coarse depth and normals, not random planes (ours)");
  visit("paper_configuration", DVP_FIELD(paper_configuration),
        "The paper's configuration: our components beyond it off");
  visit("overwrite", DVP_FIELD(overwrite),
        "Recompute problems whose outputs exist (default: skip them)");
  visit("pass", DVP_FIELD(pass),
        "Run this pass of the schedule only (list_passes shows them); -1: all passes");
  visit("shard", DVP_FIELD(shard),
        "With pass: only shard i/n of its problems (0 <= i < n); empty: all");
  visit("image_names", DVP_FIELD(image_names),
        "With pass: only these reference images (comma-separated), instead of a shard");
  visit("list_passes", DVP_FIELD(list_passes), "Print the schedule's passes and exit");
}

// Calls visit(name, accessor, help) for each --DvpPriors.<name>: the paper's
// parameters and the ablation switches.
template <typename Visitor>
void VisitDvpPriorOptionFields(Visitor&& visit) {
  visit("mono_depth_path", DVP_FIELD(mono_depth_path),
        "Folder of monocular maps (default <workspace>/mono_depth)");
  visit("mono_depth_type", DVP_FIELD(mono_depth_type), "{inverse_depth, depth}");
  visit("coarse_depth_source", DVP_FIELD(coarse_depth_source),
        "{mono, depth_maps}; empty: mono if the monocular folder exists");
  visit("min_region_size", DVP_FIELD(min_region_size),
        "eta: regions of at most this many pixels get no plane");
  visit("sigma", DVP_FIELD(sigma), "plane-similarity threshold of erosion/dilation");
  visit("gamma", DVP_FIELD(gamma), "erosion needs (r_i + r_j) / (2 r_k) >= gamma");
  visit("kappa", DVP_FIELD(kappa), "reliable plane: inlier ratio >= kappa");
  visit("delta", DVP_FIELD(delta),
        "filtering distance to a plane, ~percent of the region's inverse depth");
  visit("epsilon", DVP_FIELD(epsilon), "heterogeneous pixel: |grad w| / w > epsilon per pixel");
  visit("inlier_threshold", DVP_FIELD(inlier_threshold),
        "RANSAC inlier distance (units of delta); <= 0: delta");
  visit("similarity_offset_scale", DVP_FIELD(similarity_offset_scale),
        "relative inverse-depth gap at which planes count as fully offset");
  visit("erosion", DVP_FIELD(erosion), "");
  visit("dilation", DVP_FIELD(dilation), "");
  visit("filtering", DVP_FIELD(filtering), "");
  visit("edge_smoothing", DVP_FIELD(edge_smoothing),
        "Gaussian sigma (px) before the Roberts operator");
  visit("edge_min_threshold", DVP_FIELD(edge_min_threshold),
        "least Roberts magnitude of an edge (gray levels)");
  visit("edge_noise_factor", DVP_FIELD(edge_noise_factor),
        "edge threshold as a multiple of the image noise");
  visit("ransac_iterations", DVP_FIELD(ransac_iterations), "");
  visit("min_alignment_points", DVP_FIELD(min_alignment_points),
        "SfM points needed to align monocular depth");
  visit("alignment_inlier_threshold", DVP_FIELD(alignment_inlier_threshold),
        "relative inverse-depth residual of an inlier");
  visit("cross_view_weight", DVP_FIELD(cross_view_weight),
        "weight of the other views' coarse depth in the alignment; 0: off");
  visit("cross_view_neighbors", DVP_FIELD(cross_view_neighbors),
        "views sharing the most SfM points that the refit uses");
  visit("paper_configuration", DVP_FIELD(paper_configuration),
        "1: the paper's configuration (cross_view_weight 0)");
  visit("num_threads", DVP_FIELD(num_threads), "-1: all cores");
  visit("overwrite", DVP_FIELD(overwrite), "0: skip images whose outputs exist (resume)");
  visit("write_previews", DVP_FIELD(write_previews), "");
  visit("shard", DVP_FIELD(shard), "Only shard i/n of the images, sorted by name; empty: all");
  visit("image_names", DVP_FIELD(image_names),
        "Only these images (comma-separated), instead of a shard");
}

#undef DVP_FIELD

}  // namespace colmap
