// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/exe/dvp_options.h"

#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "colmap/mvs/dvp/util/atomic_file.h"

namespace colmap {
namespace {

// What COLMAP's presets do for PatchMatch's image size, and fewer
// geometric passes below "high" (they cost as much as the photometric one).
struct DvpQualityPreset {
  const char* quality;
  int max_image_size;
  std::optional<int> num_geom_passes;  // none: the option's default
};
const DvpQualityPreset kDvpQualityPresets[] = {
    {"low", 1000, 1},
    {"medium", 1600, 1},
    {"high", 2400, std::nullopt},
    {"extreme", -1, std::nullopt},
};

// One option per row of the section's tables, bound to *options. A shared
// option's row takes its older, per-command spelling here.
template <typename Options, typename Visit>
void AddSection(OptionManager* manager, const char* section, Options* options, Visit visit) {
  const std::string prefix = std::string(section) + ".";
  visit([&](const auto& spec, auto field) {
    const std::string help =
        spec.shared ? "older spelling of --" + std::string(kDvpSharedSection) + "." + spec.name +
                          ", for this command alone"
                    : std::string(spec.help);
    manager->AddDefaultOption(prefix + spec.name, &field(*options), help);
  });
}

// "name=value" lines of one section, as boost's ini parser reads them; the
// shared options go to their own section, once.
template <typename Options, typename Visit>
std::string SectionText(const char* section, const Options& options, Visit visit,
                        bool shared_section = false) {
  std::ostringstream text;
  text << std::boolalpha << "[" << section << "]\n";
  visit([&](const auto& spec, auto field) {
    if (spec.shared == shared_section) text << spec.name << "=" << field(options) << "\n";
  });
  return text.str();
}

template <typename T>
void SetIfDefault(T* field, const T& default_value, const T& preset) {
  if (*field == default_value) *field = preset;
}

}  // namespace

void AddDvpPatchMatchOptions(OptionManager* manager, mvs::dvp::DvpPatchMatchOptions* options) {
  AddSection(manager, kDvpPatchMatchSection, options,
             [](auto&& visit) { mvs::dvp::VisitDvpPatchMatchOptions(visit); });
}

void AddDvpPriorOptions(OptionManager* manager, mvs::dvp::DvpPriorOptions* options) {
  AddSection(manager, kDvpPriorSection, options,
             [](auto&& visit) { mvs::dvp::VisitDvpPriorOptions(visit); });
}

void AddDvpSharedOptions(OptionManager* manager, mvs::dvp::DvpSharedOptions* options) {
  const std::string prefix = std::string(kDvpSharedSection) + ".";
  mvs::dvp::VisitDvpSharedOptions([&](const auto& spec, auto field) {
    manager->AddDefaultOption(prefix + spec.name, &field(*options),
                              std::string("both commands: ") + spec.help);
  });
}

void AddDvpDenseOptions(OptionManager* manager, DvpDenseOptions* options) {
  AddDvpSharedOptions(manager, &options->shared);
  AddDvpPriorOptions(manager, &options->priors);
  AddDvpPatchMatchOptions(manager, &options->patch_match);
}

bool HasProjectPath(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--project_path", std::strlen("--project_path")) == 0) return true;
  }
  return false;
}

void AddProjectFileSections(OptionManager* manager, const std::string& own_section) {
  // Alive as long as the process: the values are never used.
  static std::string ignored_database_path;
  static std::string ignored_image_path;
  static DvpDenseOptions ignored_dvp;
  if (own_section != kDvpPriorSection) AddDvpPriorOptions(manager, &ignored_dvp.priors);
  if (own_section != kDvpPatchMatchSection) {
    AddDvpPatchMatchOptions(manager, &ignored_dvp.patch_match);
  }
  manager->AddDefaultOption("database_path", &ignored_database_path);
  manager->AddDefaultOption("image_path", &ignored_image_path);
  manager->AddExtractionOptions();
  manager->AddMatchingOptions();
  manager->AddExhaustiveMatchingOptions();
  manager->AddSequentialMatchingOptions();
  manager->AddVocabTreeMatchingOptions();
  manager->AddSpatialMatchingOptions();
  manager->AddTransitiveMatchingOptions();
  manager->AddImagePairsMatchingOptions();
  manager->AddBundleAdjustmentOptions();
  manager->AddMapperOptions();
  manager->AddPatchMatchStereoOptions();
  manager->AddStereoFusionOptions();
  manager->AddPoissonMeshingOptions();
  manager->AddDelaunayMeshingOptions();
  manager->AddRenderOptions();
}

void ApplyDvpQuality(const std::string& quality, DvpDenseOptions* options) {
  const mvs::dvp::DvpPatchMatchOptions defaults;
  for (const DvpQualityPreset& preset : kDvpQualityPresets) {
    if (quality != preset.quality) continue;
    mvs::dvp::DvpPatchMatchOptions* o = &options->patch_match;
    SetIfDefault(&o->max_image_size, defaults.max_image_size, preset.max_image_size);
    SetIfDefault(&o->num_geom_passes, defaults.num_geom_passes,
                 preset.num_geom_passes.value_or(defaults.num_geom_passes));
    return;
  }
  throw std::invalid_argument("Invalid quality '" + quality +
                              "': expected one of low, medium, high, extreme.");
}

std::string DvpFusionInputType(const mvs::dvp::DvpPatchMatchOptions& options) {
  return options.geom_consistency && options.num_geom_passes > 0 ? "geometric" : "photometric";
}

void AddDvpSectionsToProjectFile(const std::string& project_path,
                                 const std::string& workspace_path,
                                 const DvpDenseOptions& options) {
  std::ifstream in(project_path);
  if (!in) throw std::runtime_error("Cannot read the project file " + project_path + ".");
  // Keys without a section must come before the first section.
  std::string top, sections, line;
  bool in_sections = false;
  while (std::getline(in, line)) {
    in_sections = in_sections || (!line.empty() && line[0] == '[');
    (in_sections ? sections : top) += line + "\n";
  }
  const std::string text =
      top + "workspace_path=" + workspace_path + "\n" + sections +
      SectionText(kDvpSharedSection, options.shared,
                  [](auto&& visit) { mvs::dvp::VisitDvpSharedOptions(visit); }, true) +
      SectionText(kDvpPriorSection, options.priors,
                  [](auto&& visit) { mvs::dvp::VisitDvpPriorOptions(visit); }) +
      SectionText(kDvpPatchMatchSection, options.patch_match,
                  [](auto&& visit) { mvs::dvp::VisitDvpPatchMatchOptions(visit); });
  mvs::dvp::WriteFileAtomically(project_path, text);
}

}  // namespace colmap
