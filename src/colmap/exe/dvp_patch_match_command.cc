#include "colmap/exe/dvp_patch_match_command.h"

#include <exception>

#include "colmap/controllers/option_manager.h"
#include "colmap/mvs/dvp/kernel/dvp_patch_match.h"
#include "colmap/util/logging.h"

namespace colmap {

int RunDvpPatchMatchStereo(int argc, char** argv) {
  std::string workspace_path;
  std::string workspace_format = "COLMAP";
  std::string config_path;
  mvs::dvp::DvpPatchMatchOptions o;

  OptionManager options;
  options.AddRequiredOption("workspace_path", &workspace_path,
                            "A COLMAP dense workspace (from image_undistorter)");
  options.AddDefaultOption("workspace_format", &workspace_format, "{COLMAP, PMVS}");
  options.AddDefaultOption("config_path", &config_path,
                           "patch-match.cfg to use instead of <workspace>/stereo/patch-match.cfg");
  const std::string p = "DvpPatchMatchStereo.";
  options.AddDefaultOption(p + "max_image_size", &o.max_image_size);
  options.AddDefaultOption(p + "gpu_index", &o.gpu_index,
                           "Comma-separated GPU indices, one worker each; -1: all GPUs");
  options.AddDefaultOption(p + "backend", &o.backend, "{auto, cuda, cpu}");
  options.AddDefaultOption(p + "num_threads", &o.num_threads, "CPU backend threads; -1: all");
  options.AddDefaultOption(p + "cache_size", &o.cache_size);
  options.AddDefaultOption(p + "depth_min", &o.depth_min, "<= 0: from the sparse points");
  options.AddDefaultOption(p + "depth_max", &o.depth_max, "<= 0: from the sparse points");
  options.AddDefaultOption(p + "num_scales", &o.num_scales, "-1: automatic");
  options.AddDefaultOption(p + "coarsest_max_size", &o.coarsest_max_size);
  options.AddDefaultOption(p + "num_iterations", &o.num_iterations);
  options.AddDefaultOption(p + "geom_consistency", &o.geom_consistency);
  options.AddDefaultOption(p + "num_geom_passes", &o.num_geom_passes);
  options.AddDefaultOption(p + "seed", &o.seed);
  options.AddDefaultOption(p + "window_radius", &o.window_radius);
  options.AddDefaultOption(p + "window_step", &o.window_step);
  options.AddDefaultOption(p + "sigma_color", &o.sigma_color);
  options.AddDefaultOption(p + "sigma_spatial", &o.sigma_spatial);
  options.AddDefaultOption(p + "use_anchors", &o.use_anchors, "Deformable PatchMatch");
  options.AddDefaultOption(p + "edge_aligned_anchors", &o.edge_aligned_anchors,
                           "Keep anchors in p's homogeneous area (0: the paper's w/o Agn.)");
  options.AddDefaultOption(p + "centre_patch_step", &o.centre_patch_step);
  options.AddDefaultOption(p + "anchor_patch_step", &o.anchor_patch_step);
  options.AddDefaultOption(p + "lambda", &o.lambda);
  options.AddDefaultOption(p + "min_anchors", &o.min_anchors);
  options.AddDefaultOption(p + "anchor_outside_source", &o.anchor_outside_source,
                           "Anchor patch warped out of a source image: 0 max cost (APD), "
                           "1 skip per plane, 2 skip by the current plane");
  options.AddDefaultOption(p + "anchor_max_radius", &o.anchor_max_radius);
  options.AddDefaultOption(p + "anchor_area_fallback", &o.anchor_area_fallback,
                           "Sector without an anchor in p's area takes one from any area (ours)");
  options.AddDefaultOption(p + "area_aware_patches", &o.area_aware_patches,
                           "p's patch ignores samples of other homogeneous areas (ours)");
  options.AddDefaultOption(p + "planar_prior_weight", &o.planar_prior_weight,
                           "Planar prior for unreliable pixels, 0 off (ours, after ACMP)");
  options.AddDefaultOption(p + "planar_prior_depth_sigma", &o.planar_prior_depth_sigma,
                           "relative depth");
  options.AddDefaultOption(p + "planar_prior_normal_sigma_deg", &o.planar_prior_normal_sigma_deg);
  options.AddDefaultOption(p + "reliable_max_cost", &o.reliable_max_cost);
  options.AddDefaultOption(p + "reliable_margin", &o.reliable_margin);
  options.AddDefaultOption(p + "cross_view_prior", &o.cross_view_prior,
                           "Visibility maps as a prior (0: both parts off, w/o Cro.)");
  options.AddDefaultOption(p + "visibility_restoration", &o.visibility_restoration,
                           "Restore visibility by round-trip reprojection (w/o Res.)");
  options.AddDefaultOption(p + "visibility_aware_anchors", &o.visibility_aware_anchors,
                           "Per-view anchor sets S''_ij (w/o Vis.)");
  options.AddDefaultOption(p + "restoration_max_error", &o.restoration_max_error, "epsilon, px");
  options.AddDefaultOption(p + "geometry_prior", &o.geometry_prior,
                           "Geometry-driven propagation and refinement (0: w/o Geo.)");
  options.AddDefaultOption(p + "normal_aggregation_propagation",
                           &o.normal_aggregation_propagation, "(w/o Pro.)");
  options.AddDefaultOption(p + "normal_aggregation_refinement", &o.normal_aggregation_refinement,
                           "(w/o Ref.)");
  options.AddDefaultOption(p + "epipolar_depth_intervals", &o.epipolar_depth_intervals,
                           "(w/o Dep.)");
  options.AddDefaultOption(p + "interval_alpha", &o.interval_alpha, "px");
  options.AddDefaultOption(p + "interval_beta", &o.interval_beta, "px");
  options.AddDefaultOption(p + "interval_mu", &o.interval_mu);
  options.AddDefaultOption(p + "depth_perturbation", &o.depth_perturbation);
  options.AddDefaultOption(p + "normal_perturbation_deg", &o.normal_perturbation_deg);
  options.AddDefaultOption(p + "geom_consistency_regularizer", &o.geom_consistency_regularizer);
  options.AddDefaultOption(p + "geom_consistency_max_cost", &o.geom_consistency_max_cost);
  options.AddDefaultOption(p + "filter_max_cost", &o.filter_max_cost);
  options.AddDefaultOption(p + "filter_min_num_consistent", &o.filter_min_num_consistent);
  options.AddDefaultOption(p + "filter_geom_consistency_max_error",
                           &o.filter_geom_consistency_max_error);
  options.AddDefaultOption(p + "filter_max_rel_depth_diff", &o.filter_max_rel_depth_diff);
  options.AddDefaultOption(p + "prior_path", &o.prior_path,
                           "Priors of dvp_prior_extractor; empty: <workspace>/stereo/dvp_priors");
  options.AddDefaultOption(p + "init_from_prior_depth", &o.init_from_prior_depth);
  options.AddDefaultOption(p + "overwrite", &o.overwrite,
                           "Recompute problems whose outputs exist (default: skip them)");
  options.Parse(argc, argv);

  try {
    mvs::dvp::RunDvpPatchMatch(o, workspace_path, workspace_format, config_path);
  } catch (const std::exception& e) {
    LOG(ERROR) << e.what();
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

}  // namespace colmap
