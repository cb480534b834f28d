// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/exe/dvp_prior_extractor_command.h"

#include <cstdlib>
#include <exception>
#include <string>

#include "colmap/controllers/option_manager.h"
#include "colmap/exe/dvp_dense_stereo.h"
#include "colmap/exe/dvp_options.h"
#include "colmap/mvs/dvp/util/interrupt.h"
#include "colmap/util/logging.h"

namespace colmap {

int RunDvpPriorExtractor(int argc, char** argv) {
  std::string workspace_path;
  mvs::dvp::DvpPriorOptions prior;

  OptionManager options;
  options.AddRequiredOption("workspace_path", &workspace_path,
                            "COLMAP dense workspace (images/, sparse/, stereo/)");
  AddDvpPriorOptions(&options, &prior);
  mvs::dvp::DvpSharedOptions shared;
  AddDvpSharedOptions(&options, &shared);
  if (HasProjectPath(argc, argv)) AddProjectFileSections(&options, kDvpPriorSection);
  options.Parse(argc, argv);
  mvs::dvp::ApplySharedOptions(shared, &prior);
  if (!CheckWorkspacePathGiven(workspace_path)) return EXIT_FAILURE;
  // Here, not in the library: Python's own SIGINT handling stays as it is.
  mvs::dvp::ExitQuietlyOnInterrupt("dvp_prior_extractor");

  try {
    ExtractDvpPriors(prior, workspace_path);
  } catch (const std::exception& error) {
    LOG(ERROR) << error.what();
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

}  // namespace colmap
