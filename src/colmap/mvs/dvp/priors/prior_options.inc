// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The options of dvp_prior_extractor (--DvpPriors.<name>), one row each, as
// kernel/kernel_params.inc describes (DVP_OPTION, DVP_SWITCH); DvpPriorOptions
// holds them. Defaults are the paper's values where it gives one; the
// units are ours, because the paper states none (see README and
// region_planes.h for why they were chosen).
#ifndef DVP_OPTION
#define DVP_OPTION(type, name, default_value, min, max, unit, help)
#endif
#ifndef DVP_SWITCH
#define DVP_SWITCH(name, default_value, help) \
  DVP_OPTION(bool, name, default_value, kNoLimit, kNoLimit, "", help)
#endif

DVP_OPTION(std::string, mono_depth_path, "", kNoLimit, kNoLimit, "",
           "folder of monocular maps; empty: <workspace>/mono_depth")
// Depth Anything V2's relative output is affine in 1/depth. Check() names
// the values.
DVP_OPTION(std::string, mono_depth_type, "inverse_depth", kNoLimit, kNoLimit, "",
           "what the monocular maps hold: {inverse_depth, depth}")
// depth_maps: an earlier patch_match_stereo run in stereo/depth_maps.
DVP_OPTION(std::string, coarse_depth_source, "", kNoLimit, kNoLimit, "",
           "where the coarse depth comes from: {mono, depth_maps}; empty: mono if the "
           "monocular folder exists, else depth_maps")

DVP_OPTION(int, min_region_size, 300, 3, kNoLimit, "px",
           "eta: regions of at most this many pixels get no plane of their own")
// sim is in [-1, 1]; see region_planes.h.
DVP_OPTION(double, sigma, 0.5, -1.0, 1.0, "",
           "plane-similarity threshold of erosion (split if sim <= sigma) and dilation (merge "
           "if sim >= sigma)")
DVP_OPTION(double, gamma, 1.2, Above(0.0), kNoLimit, "",
           "erosion needs (r_i + r_j) / (2 r_k) >= gamma")
DVP_OPTION(double, kappa, 0.7, 0.0, 1.0, "", "a plane is reliable when its inlier ratio r >= kappa")
// The space is (x [px], y [px], 100 * w / w_k), with w the inverse depth and
// w_k the median inverse depth of the plane's region.
DVP_OPTION(double, delta, 0.8, Above(0.0), kNoLimit, "",
           "filtering's distance to a plane, about delta percent of the region's inverse "
           "depth; RANSAC's inlier threshold unless inlier_threshold says otherwise")
// Equal to |grad log depth|. Heterogeneous pixels are never reassigned by
// filtering.
DVP_OPTION(double, epsilon, 0.005, Above(0.0), kNoLimit, "",
           "a pixel is heterogeneous (on a depth edge) when |grad w| / w > epsilon, per pixel "
           "of the workspace image")
// It sets what r, and so gamma and kappa, measure. On monocular maps that
// bend large planes by several percent, walls then get r < kappa: they keep
// their label but dilation and filtering do not extend them. Larger values
// make them reliable but let fewer regions reach r_k <= 1 / gamma, so
// erosion splits less (measured on the benchmark: purity 0.98 -> 0.95 at
// 2.0).
DVP_OPTION(double, inlier_threshold, -1, kNoLimit, kNoLimit, "",
           "RANSAC inlier distance, in delta's units; <= 0: delta")
DVP_OPTION(double, similarity_offset_scale, 0.1, Above(0.0), kNoLimit, "",
           "the relative inverse-depth gap between two planes (where their regions meet) at "
           "which the offset term of sim reaches its maximum of 1")

// The paper's rows "w/o Ero.", "w/o Dil.", "w/o Fil.".
DVP_SWITCH(erosion, true, "")
DVP_SWITCH(dilation, true, "")
DVP_SWITCH(filtering, true, "")

// Roberts edges: a pixel is an edge when its magnitude exceeds
// max(edge_min_threshold, edge_noise_factor * noise), where noise is the
// per-component standard deviation implied by the median magnitude
// (median / 1.1774, the median of a Rayleigh distribution). Gray levels
// are 0..255.
DVP_OPTION(double, edge_smoothing, 1.0, 0.0, kNoLimit, "px",
           "Gaussian sigma of the smoothing before the Roberts operator")
DVP_OPTION(double, edge_min_threshold, 4.0, 0.0, kNoLimit, "",
           "least Roberts magnitude of an edge (gray levels)")
DVP_OPTION(double, edge_noise_factor, 4.0, 0.0, kNoLimit, "",
           "edge threshold as a multiple of the image noise")

DVP_OPTION(int, ransac_iterations, 200, 1, kNoLimit, "", "")
// Scale/shift alignment of the monocular inverse depth to the SfM points.
DVP_OPTION(int, min_alignment_points, 10, 2, kNoLimit, "",
           "SfM points needed to align monocular depth")
DVP_OPTION(double, alignment_inlier_threshold, 0.05, Above(0.0), kNoLimit, "",
           "relative inverse-depth residual of an inlier")
// Cross-view refit of the alignment (ours, cross_view_alignment.h): the
// weight of the other views' aligned coarse depth against the view's own
// SfM points (1). Each view uses the cross_view_neighbors images it shares
// the most SfM points with.
DVP_OPTION(double, cross_view_weight, 1.0, 0.0, kNoLimit, "",
           "ours: weight of the other views' coarse depth in the alignment; 0: off")
DVP_OPTION(int, cross_view_neighbors, 8, 1, kNoLimit, "",
           "views sharing the most SfM points that the refit uses")

// -1 or positive (Check).
DVP_OPTION(int, num_threads, -1, -1, kNoLimit, "", "-1: all cores")
DVP_SWITCH(overwrite, false, "0: skip images whose outputs exist (resume)")
DVP_SWITCH(write_previews, false, "PNG previews of the priors")
// Cluster runs: images sorted by name, as dvp_patch_match_stereo shards
// problems.
DVP_OPTION(std::string, shard, "", kNoLimit, kNoLimit, "",
           "only shard i/n of the images, sorted by name; empty: all")
DVP_OPTION(std::string, image_names, "", kNoLimit, kNoLimit, "",
           "only these images (comma-separated), instead of a shard")

#undef DVP_OPTION
#undef DVP_SWITCH
