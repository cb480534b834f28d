// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The DvpPriors, DvpPatchMatchStereo and Dvp option sections in COLMAP's
// OptionManager (command line and project files), made from the option
// tables (DvpPriorOptions, DvpPatchMatchOptions, DvpSharedOptions), and
// their quality presets.
#pragma once

#include <string>

#include "colmap/controllers/option_manager.h"
#include "colmap/mvs/dvp/priors/prior_options.h"
#include "colmap/mvs/dvp/stereo/patch_match_options.h"

namespace colmap {

using mvs::dvp::kDvpPatchMatchSection;
using mvs::dvp::kDvpPriorSection;
using mvs::dvp::kDvpSharedSection;

// Both commands' options, as automatic_reconstructor and project files
// carry them.
struct DvpDenseOptions {
  mvs::dvp::DvpPriorOptions priors;
  mvs::dvp::DvpPatchMatchOptions patch_match;
  // --Dvp.<name>: RunDvpDenseStereo sets them in both (ApplySharedOptions).
  mvs::dvp::DvpSharedOptions shared;
};

// --DvpPatchMatchStereo.<name> and --DvpPriors.<name>, bound to *options;
// the shared options among them under their older spelling, for that
// command alone.
void AddDvpPatchMatchOptions(OptionManager* manager, mvs::dvp::DvpPatchMatchOptions* options);
void AddDvpPriorOptions(OptionManager* manager, mvs::dvp::DvpPriorOptions* options);
// --Dvp.<name>, which both commands read: once per OptionManager. After
// parsing, ApplySharedOptions (util/shared_options.h) sets them in a
// command's options.
void AddDvpSharedOptions(OptionManager* manager, mvs::dvp::DvpSharedOptions* options);
// All three sections.
void AddDvpDenseOptions(OptionManager* manager, DvpDenseOptions* options);

// Whether argv names --project_path.
bool HasProjectPath(int argc, char** argv);

// A project file of project_generator holds every COLMAP section and both of
// ours. A command reads it only after all are known: the sections other than
// `own_section` (kDvpPriorSection or kDvpPatchMatchSection) are added here,
// their values ignored, and database_path and image_path are not checked.
void AddProjectFileSections(OptionManager* manager, const std::string& own_section);

// automatic_reconstructor's and project_generator's presets: {low, medium,
// high, extreme} set the image size and the number of geometric passes, as
// COLMAP's presets do for PatchMatch. A field the user set away from its
// default keeps the user's value. Throws std::invalid_argument for another
// quality.
void ApplyDvpQuality(const std::string& quality, DvpDenseOptions* options);

// The input type stock fusion reads after DVP with these options.
std::string DvpFusionInputType(const mvs::dvp::DvpPatchMatchOptions& options);

// Adds workspace_path and the DvpPriors, DvpPatchMatchStereo and Dvp
// sections, with the preset's values, to a project file COLMAP's
// OptionManager wrote; a shared option is written once, in [Dvp]. The file
// is rewritten atomically.
void AddDvpSectionsToProjectFile(const std::string& project_path,
                                 const std::string& workspace_path,
                                 const DvpDenseOptions& options);

}  // namespace colmap
