// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/exe/dvp_prior_extractor_command.h"

#include "colmap/controllers/option_manager.h"
#include "colmap/mvs/dvp/priors/prior_extractor.h"
#include "colmap/mvs/dvp/priors/prior_options.h"
#include "colmap/util/logging.h"

#include <cstdlib>

namespace colmap {

namespace {

// --DvpPriors.<name>: the paper's parameters and the ablation switches.
void AddDvpPriorOptions(OptionManager* options, mvs::dvp::DvpPriorOptions* prior) {
  options->AddDefaultOption(
      "DvpPriors.mono_depth_path", &prior->mono_depth_path,
      "Folder of monocular maps (default <workspace>/mono_depth)");
  options->AddDefaultOption("DvpPriors.mono_depth_type", &prior->mono_depth_type,
                            "{inverse_depth, depth}");
  options->AddDefaultOption(
      "DvpPriors.coarse_depth_source", &prior->coarse_depth_source,
      "{mono, depth_maps}; empty: mono if the monocular folder exists");
  options->AddDefaultOption("DvpPriors.min_region_size", &prior->min_region_size,
                            "eta: regions of at most this many pixels get no "
                            "plane");
  options->AddDefaultOption("DvpPriors.sigma", &prior->sigma,
                            "plane-similarity threshold of erosion/dilation");
  options->AddDefaultOption("DvpPriors.gamma", &prior->gamma,
                            "erosion needs (r_i + r_j) / (2 r_k) >= gamma");
  options->AddDefaultOption("DvpPriors.kappa", &prior->kappa,
                            "reliable plane: inlier ratio >= kappa");
  options->AddDefaultOption("DvpPriors.delta", &prior->delta,
                            "filtering distance to a plane, ~percent of the "
                            "region's inverse depth");
  options->AddDefaultOption("DvpPriors.epsilon", &prior->epsilon,
                            "heterogeneous pixel: |grad w| / w > epsilon per "
                            "pixel");
  options->AddDefaultOption("DvpPriors.inlier_threshold",
                            &prior->inlier_threshold,
                            "RANSAC inlier distance (units of delta); <= 0: "
                            "delta");
  options->AddDefaultOption("DvpPriors.similarity_offset_scale",
                            &prior->similarity_offset_scale,
                            "relative inverse-depth gap at which planes count "
                            "as fully offset");
  options->AddDefaultOption("DvpPriors.erosion", &prior->erosion);
  options->AddDefaultOption("DvpPriors.dilation", &prior->dilation);
  options->AddDefaultOption("DvpPriors.filtering", &prior->filtering);
  options->AddDefaultOption("DvpPriors.edge_smoothing", &prior->edge_smoothing,
                            "Gaussian sigma (px) before the Roberts operator");
  options->AddDefaultOption("DvpPriors.edge_min_threshold",
                            &prior->edge_min_threshold,
                            "least Roberts magnitude of an edge (gray levels)");
  options->AddDefaultOption("DvpPriors.edge_noise_factor",
                            &prior->edge_noise_factor,
                            "edge threshold as a multiple of the image noise");
  options->AddDefaultOption("DvpPriors.ransac_iterations",
                            &prior->ransac_iterations);
  options->AddDefaultOption("DvpPriors.min_alignment_points",
                            &prior->min_alignment_points,
                            "SfM points needed to align monocular depth");
  options->AddDefaultOption("DvpPriors.alignment_inlier_threshold",
                            &prior->alignment_inlier_threshold,
                            "relative inverse-depth residual of an inlier");
  options->AddDefaultOption("DvpPriors.num_threads", &prior->num_threads,
                            "-1: all cores");
  options->AddDefaultOption("DvpPriors.overwrite", &prior->overwrite,
                            "0: skip images whose outputs exist (resume)");
  options->AddDefaultOption("DvpPriors.write_previews", &prior->write_previews);
}

}  // namespace

int RunDvpPriorExtractor(int argc, char** argv) {
  std::string workspace_path;
  mvs::dvp::DvpPriorOptions prior;

  OptionManager options;
  options.AddRequiredOption(
      "workspace_path", &workspace_path,
      "COLMAP dense workspace (images/, sparse/, stereo/)");
  AddDvpPriorOptions(&options, &prior);
  options.Parse(argc, argv);

  if (!prior.Check()) {
    LOG(ERROR) << "Invalid DvpPriors options.";
    return EXIT_FAILURE;
  }
  try {
    mvs::dvp::DvpPriorExtractor extractor(prior, workspace_path);
    const mvs::dvp::PriorExtractionSummary summary = extractor.Run();
    LOG(INFO) << "Depth-edge aligned priors: " << summary.num_written
              << " written, " << summary.num_skipped << " done earlier, "
              << summary.failed.size() << " failed, of "
              << summary.num_images << " images.";
    if (!summary.failed.empty()) {
      for (const std::string& failure : summary.failed) {
        LOG(ERROR) << "Failed: " << failure;
      }
      return EXIT_FAILURE;
    }
  } catch (const std::exception& error) {
    LOG(ERROR) << error.what();
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

}  // namespace colmap
