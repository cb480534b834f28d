// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/exe/dvp_options.h"

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "colmap/exe/dvp_option_fields.h"

namespace colmap {
namespace {

namespace fs = std::filesystem;

std::vector<char*> Argv(std::vector<std::string>* args) {
  std::vector<char*> argv;
  for (std::string& arg : *args) argv.push_back(arg.data());
  return argv;
}

TEST(DvpOptions, CommandLineReachesNestedKernelFields) {
  DvpDenseOptions dvp;
  OptionManager manager;
  AddDvpDenseOptions(&manager, &dvp);
  std::vector<std::string> args = {"colmap", "--DvpPatchMatchStereo.seed", "7",
                                   "--DvpPatchMatchStereo.window_radius", "3",
                                   "--DvpPriors.sigma", "0.25"};
  std::vector<char*> argv = Argv(&args);
  manager.Parse(static_cast<int>(argv.size()), argv.data());
  EXPECT_EQ(dvp.patch_match.kernel.seed, 7u);
  EXPECT_EQ(dvp.patch_match.kernel.patch_radius, 3);
  EXPECT_DOUBLE_EQ(dvp.priors.sigma, 0.25);
}

template <typename Visit>
std::set<std::string> FieldNames(Visit visit_fields, size_t* count) {
  std::set<std::string> names;
  *count = 0;
  visit_fields([&](const char* name, auto, const char*) {
    names.insert(name);
    ++*count;
  });
  return names;
}

TEST(DvpOptions, EveryFieldHasOneName) {
  size_t count = 0;
  EXPECT_EQ(FieldNames([](auto&& v) { VisitDvpPatchMatchOptionFields(v); }, &count).size(),
            count);
  EXPECT_GT(count, 40u);
  EXPECT_EQ(FieldNames([](auto&& v) { VisitDvpPriorOptionFields(v); }, &count).size(), count);
  EXPECT_GT(count, 20u);
}

TEST(DvpOptions, QualityPresetKeepsWhatTheUserSet) {
  DvpDenseOptions low;
  ApplyDvpQuality("low", &low);
  EXPECT_EQ(low.patch_match.max_image_size, 1000);
  EXPECT_EQ(low.patch_match.num_geom_passes, 1);

  DvpDenseOptions user;
  user.patch_match.max_image_size = 320;
  ApplyDvpQuality("medium", &user);
  EXPECT_EQ(user.patch_match.max_image_size, 320);

  DvpDenseOptions extreme;
  ApplyDvpQuality("extreme", &extreme);
  EXPECT_EQ(extreme.patch_match.max_image_size, -1);
  EXPECT_EQ(extreme.patch_match.num_geom_passes, mvs::dvp::DvpPatchMatchOptions().num_geom_passes);
  EXPECT_THROW(ApplyDvpQuality("ultra", &extreme), std::invalid_argument);
}

TEST(DvpOptions, FusionReadsWhatTheLastPassWrote) {
  mvs::dvp::DvpPatchMatchOptions options;
  EXPECT_EQ(DvpFusionInputType(options), "geometric");
  options.geom_consistency = false;
  EXPECT_EQ(DvpFusionInputType(options), "photometric");
}

// Reads `project` as the command of `section` does: its own section, and
// the others only known. Returns the workspace path.
std::string ReadProjectAs(const std::string& project, const std::string& section,
                          DvpDenseOptions* read) {
  std::string workspace_path;
  OptionManager manager;
  manager.AddRequiredOption("workspace_path", &workspace_path);
  if (section == kDvpPatchMatchSection) {
    AddDvpPatchMatchOptions(&manager, &read->patch_match);
  } else {
    AddDvpPriorOptions(&manager, &read->priors);
  }
  AddProjectFileSections(&manager, section);
  EXPECT_TRUE(manager.Read(project)) << section;
  return workspace_path;
}

// project_generator's file (every COLMAP section plus ours) parses in a
// command that knows only its own options, and carries our values.
TEST(DvpOptions, ProjectFileRoundTrip) {
  const fs::path dir = fs::path(::testing::TempDir()) / "dvp_options_test_project";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string project = (dir / "project.ini").string();
  OptionManager stock;
  stock.AddAllOptions();
  stock.Write(project);
  DvpDenseOptions written;
  ApplyDvpQuality("low", &written);
  written.patch_match.kernel.lambda = 0.125f;
  written.patch_match.gpu_index = "0,1";
  written.priors.erosion = false;
  AddDvpSectionsToProjectFile(project, "/data/dense", written);
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }

  DvpDenseOptions read;
  EXPECT_EQ(ReadProjectAs(project, kDvpPatchMatchSection, &read), "/data/dense");
  EXPECT_EQ(read.patch_match.max_image_size, 1000);
  EXPECT_FLOAT_EQ(read.patch_match.kernel.lambda, 0.125f);
  EXPECT_EQ(read.patch_match.gpu_index, "0,1");
  EXPECT_TRUE(read.priors.erosion);  // not this command's section
  EXPECT_EQ(ReadProjectAs(project, kDvpPriorSection, &read), "/data/dense");
  EXPECT_FALSE(read.priors.erosion);
}

TEST(DvpOptions, FindsProjectPathInArgv) {
  std::vector<std::string> args = {"colmap", "--project_path", "p.ini"};
  std::vector<char*> argv = Argv(&args);
  EXPECT_TRUE(HasProjectPath(static_cast<int>(argv.size()), argv.data()));
  EXPECT_FALSE(HasProjectPath(1, argv.data()));
}

}  // namespace
}  // namespace colmap
