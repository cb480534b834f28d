// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/exe/dvp_patch_match_command.h"

#include <exception>
#include <string>

#include "colmap/controllers/option_manager.h"
#include "colmap/mvs/dvp/stereo/patch_match_controller.h"
#include "colmap/util/logging.h"

namespace colmap {

namespace {

// Workspace, schedule, matching cost and deformable PatchMatch. Kernel
// parameters bind to KernelParams (o->kernel), their defaults' only home.
void AddWorkspaceAndAnchorOptions(OptionManager* options, mvs::dvp::DvpPatchMatchOptions* o) {
  mvs::dvp::KernelParams* k = &o->kernel;
  const std::string p = "DvpPatchMatchStereo.";
  options->AddDefaultOption(p + "max_image_size", &o->max_image_size);
  options->AddDefaultOption(p + "gpu_index", &o->gpu_index,
                            "Comma-separated GPU indices, one worker each; -1: all GPUs");
  options->AddDefaultOption(p + "backend", &o->backend, "{auto, cuda, cpu}");
  options->AddDefaultOption(p + "num_threads", &o->num_threads, "CPU backend threads; -1: all");
  options->AddDefaultOption(p + "cache_size", &o->cache_size, "GB; not used yet");
  options->AddDefaultOption(p + "depth_min", &k->depth_min, "<= 0: from the sparse points");
  options->AddDefaultOption(p + "depth_max", &k->depth_max, "<= 0: from the sparse points");
  options->AddDefaultOption(p + "num_scales", &o->num_scales, "-1: automatic");
  options->AddDefaultOption(p + "coarsest_max_size", &o->coarsest_max_size);
  options->AddDefaultOption(p + "num_iterations", &k->num_iterations);
  options->AddDefaultOption(p + "geom_consistency", &o->geom_consistency);
  options->AddDefaultOption(p + "num_geom_passes", &o->num_geom_passes);
  options->AddDefaultOption(p + "seed", &k->seed);
  options->AddDefaultOption(p + "window_radius", &k->patch_radius);
  options->AddDefaultOption(p + "window_step", &k->patch_step);
  options->AddDefaultOption(p + "sigma_color", &k->sigma_color);
  options->AddDefaultOption(p + "sigma_spatial", &k->sigma_spatial);
  options->AddDefaultOption(p + "use_anchors", &k->use_anchors, "Deformable PatchMatch");
  options->AddDefaultOption(p + "edge_aligned_anchors", &k->edge_aligned_anchors,
                            "Keep anchors in p's homogeneous area (0: the paper's w/o Agn.)");
  options->AddDefaultOption(p + "centre_patch_step", &k->centre_patch_step);
  options->AddDefaultOption(p + "anchor_patch_step", &k->anchor_patch_step);
  options->AddDefaultOption(p + "lambda", &k->lambda);
  options->AddDefaultOption(p + "min_anchors", &k->min_anchors);
  options->AddDefaultOption(p + "anchor_outside_source", &k->anchor_outside_source,
                            "Anchor patch warped out of a source image: 0 max cost (APD), "
                            "1 skip per plane, 2 skip by the current plane");
  options->AddDefaultOption(p + "anchor_max_radius", &k->anchor_max_radius,
                            "px at the current scale; -1: half the long side");
  options->AddDefaultOption(p + "anchor_area_fallback", &k->anchor_area_fallback,
                            "Sector without an anchor in p's area takes one from any area (ours)");
  options->AddDefaultOption(p + "area_aware_patches", &k->area_aware_patches,
                            "p's patch ignores samples of other homogeneous areas (ours)");
  options->AddDefaultOption(p + "planar_prior_weight", &k->planar_prior_weight,
                            "Planar prior for unreliable pixels, 0 off (ours, after ACMP)");
  options->AddDefaultOption(p + "planar_prior_depth_sigma", &k->planar_prior_depth_sigma,
                            "relative depth");
  options->AddDefaultOption(p + "planar_prior_normal_sigma_deg", &o->planar_prior_normal_sigma_deg);
  options->AddDefaultOption(p + "reliable_max_cost", &k->reliable_max_cost);
  options->AddDefaultOption(p + "reliable_margin", &k->reliable_margin);
}

// The cross-view and geometry priors, refinement, filter, priors, resume.
void AddPriorAndFilterOptions(OptionManager* options, mvs::dvp::DvpPatchMatchOptions* o) {
  mvs::dvp::KernelParams* k = &o->kernel;
  const std::string p = "DvpPatchMatchStereo.";
  options->AddDefaultOption(p + "cross_view_prior", &o->cross_view_prior,
                            "Visibility maps as a prior (0: both parts off, w/o Cro.)");
  options->AddDefaultOption(p + "visibility_restoration", &k->visibility_restoration,
                            "Restore visibility by round-trip reprojection (w/o Res.)");
  options->AddDefaultOption(p + "visibility_aware_anchors", &k->visibility_aware_anchors,
                            "Per-view anchor sets S''_ij (w/o Vis.)");
  options->AddDefaultOption(p + "restoration_max_error", &k->restoration_max_error, "epsilon, px");
  options->AddDefaultOption(p + "geometry_prior", &o->geometry_prior,
                            "Geometry-driven propagation and refinement (0: w/o Geo.)");
  options->AddDefaultOption(p + "normal_aggregation_propagation",
                            &k->normal_aggregation_propagation, "(w/o Pro.)");
  options->AddDefaultOption(p + "normal_aggregation_refinement", &k->normal_aggregation_refinement,
                            "(w/o Ref.)");
  options->AddDefaultOption(p + "epipolar_depth_intervals", &k->epipolar_depth_intervals,
                            "(w/o Dep.)");
  options->AddDefaultOption(p + "interval_alpha", &k->interval_alpha, "px");
  options->AddDefaultOption(p + "interval_beta", &k->interval_beta, "px");
  options->AddDefaultOption(p + "interval_mu", &k->interval_mu);
  options->AddDefaultOption(p + "depth_perturbation", &k->depth_perturbation);
  options->AddDefaultOption(p + "normal_perturbation_deg", &o->normal_perturbation_deg);
  options->AddDefaultOption(p + "geom_consistency_regularizer", &k->geom_weight);
  options->AddDefaultOption(p + "geom_consistency_max_cost", &k->geom_max_error);
  options->AddDefaultOption(p + "filter_max_cost", &k->filter_max_cost);
  options->AddDefaultOption(p + "filter_min_num_consistent", &k->filter_min_consistent_views);
  options->AddDefaultOption(p + "filter_geom_consistency_max_error",
                            &k->filter_max_reproj_error);
  options->AddDefaultOption(p + "filter_max_rel_depth_diff", &k->filter_max_rel_depth_diff);
  options->AddDefaultOption(p + "prior_path", &o->prior_path,
                            "Priors of dvp_prior_extractor; empty: <workspace>/stereo/dvp_priors");
  options->AddDefaultOption(p + "init_from_prior_depth", &o->init_from_prior_depth);
  options->AddDefaultOption(p + "paper_configuration", &o->paper_configuration,
                            "The paper's configuration: our components beyond it off");
  options->AddDefaultOption(p + "overwrite", &o->overwrite,
                            "Recompute problems whose outputs exist (default: skip them)");
}

}  // namespace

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
  AddWorkspaceAndAnchorOptions(&options, &o);
  AddPriorAndFilterOptions(&options, &o);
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
