// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/exe/dvp_dense_stereo.h"

#include <filesystem>
#include <stdexcept>

#include "colmap/mvs/dvp/priors/prior_extractor.h"
#include "colmap/mvs/dvp/stereo/patch_match_controller.h"
#include "colmap/util/logging.h"

namespace colmap {

void ExtractDvpPriors(const mvs::dvp::DvpPriorOptions& options, const std::string& workspace_path) {
  if (!options.Check()) throw std::invalid_argument("Invalid DvpPriors options.");
  mvs::dvp::DvpPriorExtractor extractor(options, workspace_path);
  const mvs::dvp::PriorExtractionSummary summary = extractor.Run();
  LOG(INFO) << "Depth-edge aligned priors: " << summary.num_written << " written, "
            << summary.num_skipped << " done earlier, " << summary.failed.size()
            << " failed, of " << summary.num_images << " images.";
  if (summary.failed.empty()) return;
  std::string failures;
  for (const std::string& failure : summary.failed) failures += "\n  " + failure;
  throw std::runtime_error("Priors failed for " + std::to_string(summary.failed.size()) +
                           " images:" + failures);
}

std::string RunDvpDenseStereo(const DvpDenseOptions& options, const std::string& workspace_path) {
  DvpDenseOptions run = options;
  mvs::dvp::ApplySharedOptions(run.shared, &run.priors);
  mvs::dvp::ApplySharedOptions(run.shared, &run.patch_match);
  if (!std::filesystem::is_directory(options.priors.MonoDepthDir(workspace_path))) {
    LOG(INFO) << "No monocular depth for " << workspace_path
              << ": the priors take their coarse depth from a photometric DVP pass.";
    mvs::dvp::DvpPatchMatchOptions bootstrap = run.patch_match;
    bootstrap.geom_consistency = false;
    // There are no priors yet: what needs their depth waits for the second pass.
    bootstrap.kernel.planar_prior_weight = 0.0f;
    bootstrap.init_from_prior_depth = false;
    mvs::dvp::RunDvpPatchMatch(bootstrap, workspace_path);
    run.priors.coarse_depth_source = "depth_maps";
    run.patch_match.overwrite = true;
  }
  ExtractDvpPriors(run.priors, workspace_path);
  mvs::dvp::RunDvpPatchMatch(run.patch_match, workspace_path);
  return DvpFusionInputType(run.patch_match);
}

void SetAutomaticDenseStereo(const std::string& method, const std::string& quality,
                             DvpDenseOptions dvp,
                             AutomaticReconstructionController::Options* options) {
  if (method == "patch_match") return;
  if (method != "dvp") {
    throw std::invalid_argument("Invalid --dense_stereo '" + method +
                                "': expected patch_match or dvp.");
  }
  ApplyDvpQuality(quality, &dvp);
  options->dense_stereo = [dvp](const std::string& dense_path) -> std::string {
    try {
      return RunDvpDenseStereo(dvp, dense_path);
    } catch (const std::exception& error) {
      LOG(ERROR) << "DVP dense stereo failed for " << dense_path << ": " << error.what();
      return "";
    }
  };
}

bool CheckWorkspacePathGiven(const std::string& workspace_path) {
  if (!workspace_path.empty()) return true;
  LOG(ERROR) << "No workspace_path: pass --workspace_path, or set workspace_path in the "
                "project file (project_generator --workspace_path).";
  return false;
}

}  // namespace colmap
