// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/exe/dvp_patch_match_command.h"

#include <cstdlib>
#include <exception>
#include <string>

#include "colmap/controllers/option_manager.h"
#include "colmap/exe/dvp_dense_stereo.h"
#include "colmap/exe/dvp_options.h"
#include "colmap/mvs/dvp/stereo/patch_match_controller.h"
#include "colmap/mvs/dvp/util/interrupt.h"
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
  AddDvpPatchMatchOptions(&options, &o);
  mvs::dvp::DvpSharedOptions shared;
  AddDvpSharedOptions(&options, &shared);
  if (HasProjectPath(argc, argv)) AddProjectFileSections(&options, kDvpPatchMatchSection);
  options.Parse(argc, argv);
  mvs::dvp::ApplySharedOptions(shared, &o);
  if (!CheckWorkspacePathGiven(workspace_path)) return EXIT_FAILURE;
  // Here, not in the library: Python's own SIGINT handling stays as it is.
  mvs::dvp::ExitQuietlyOnInterrupt("dvp_patch_match_stereo");

  try {
    mvs::dvp::RunDvpPatchMatch(o, workspace_path, workspace_format, config_path);
  } catch (const std::exception& e) {
    LOG(ERROR) << e.what();
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

}  // namespace colmap
