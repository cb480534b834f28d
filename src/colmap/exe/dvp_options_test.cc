// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/exe/dvp_options.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "colmap/exe/dvp_option_docs.h"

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
  EXPECT_EQ(dvp.patch_match.kernel.window_radius, 3);
  EXPECT_DOUBLE_EQ(dvp.priors.sigma, 0.25);
}

template <typename Visit>
std::set<std::string> FieldNames(Visit visit_fields, size_t* count) {
  std::set<std::string> names;
  *count = 0;
  visit_fields([&](const auto& spec, auto) {
    names.insert(spec.name);
    ++*count;
  });
  return names;
}

TEST(DvpOptions, EveryFieldHasOneName) {
  size_t count = 0;
  EXPECT_EQ(
      FieldNames([](auto&& v) { mvs::dvp::VisitDvpPatchMatchOptions(v); }, &count).size(),
      count);
  EXPECT_GT(count, 60u);
  EXPECT_EQ(FieldNames([](auto&& v) { mvs::dvp::VisitDvpPriorOptions(v); }, &count).size(),
            count);
  EXPECT_GT(count, 20u);
}

// One switch for both commands; each command's older spelling still sets
// its own.
TEST(DvpOptions, SharedOptionsReachBothCommands) {
  DvpDenseOptions dvp;
  OptionManager manager;
  AddDvpDenseOptions(&manager, &dvp);
  std::vector<std::string> args = {"colmap", "--Dvp.paper_configuration", "1"};
  std::vector<char*> argv = Argv(&args);
  manager.Parse(static_cast<int>(argv.size()), argv.data());
  ASSERT_TRUE(dvp.shared.paper_configuration);
  EXPECT_FALSE(dvp.priors.paper_configuration || dvp.patch_match.paper_configuration);
  mvs::dvp::ApplySharedOptions(dvp.shared, &dvp.priors);
  mvs::dvp::ApplySharedOptions(dvp.shared, &dvp.patch_match);
  EXPECT_TRUE(dvp.priors.paper_configuration && dvp.patch_match.paper_configuration);
  EXPECT_EQ(dvp.priors.CrossViewWeight(), 0.0);

  mvs::dvp::DvpPatchMatchOptions alone;
  mvs::dvp::DvpSharedOptions shared;
  OptionManager old_spelling;
  AddDvpPatchMatchOptions(&old_spelling, &alone);
  AddDvpSharedOptions(&old_spelling, &shared);
  args = {"colmap", "--DvpPatchMatchStereo.paper_configuration", "1"};
  argv = Argv(&args);
  old_spelling.Parse(static_cast<int>(argv.size()), argv.data());
  mvs::dvp::ApplySharedOptions(shared, &alone);  // --Dvp.* left alone: keeps the command's
  EXPECT_TRUE(alone.paper_configuration);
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
  AddDvpSharedOptions(&manager, &read->shared);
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
  written.shared.paper_configuration = true;
  AddDvpSectionsToProjectFile(project, "/data/dense", written);
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }

  // A shared option is written once, in its own section.
  std::ifstream in(project);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("[Dvp]\npaper_configuration=true\n"), std::string::npos);
  EXPECT_EQ(text.find("paper_configuration="), text.rfind("paper_configuration="));

  DvpDenseOptions read;
  EXPECT_EQ(ReadProjectAs(project, kDvpPatchMatchSection, &read), "/data/dense");
  EXPECT_TRUE(read.shared.paper_configuration);
  EXPECT_EQ(read.patch_match.max_image_size, 1000);
  EXPECT_FLOAT_EQ(read.patch_match.kernel.lambda, 0.125f);
  EXPECT_EQ(read.patch_match.gpu_index, "0,1");
  EXPECT_TRUE(read.priors.erosion);  // not this command's section
  EXPECT_EQ(ReadProjectAs(project, kDvpPriorSection, &read), "/data/dense");
  EXPECT_FALSE(read.priors.erosion);
}

// Project files written before [Dvp] existed keep working: they carry
// paper_configuration in each command's section.
TEST(DvpOptions, OldProjectFilesStillRead) {
  const fs::path dir = fs::path(::testing::TempDir()) / "dvp_options_test_old_project";
  fs::create_directories(dir);
  const std::string project = (dir / "project.ini").string();
  std::ofstream(project) << "workspace_path=/data/dense\n[DvpPriors]\npaper_configuration=true\n"
                            "[DvpPatchMatchStereo]\npaper_configuration=false\n";
  DvpDenseOptions read;
  EXPECT_EQ(ReadProjectAs(project, kDvpPriorSection, &read), "/data/dense");
  EXPECT_TRUE(read.priors.paper_configuration);
  EXPECT_FALSE(read.shared.paper_configuration);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << path;
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The first line where `a` and `b` differ, both sides, or "" when none.
std::string FirstDifference(const std::string& a, const std::string& b) {
  std::istringstream in_a(a), in_b(b);
  std::string line_a, line_b;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(in_a, line_a));
    const bool more_b = static_cast<bool>(std::getline(in_b, line_b));
    if (!more_a && !more_b) return "";
    if (more_a != more_b || line_a != line_b) {
      return "line " + std::to_string(line) + " of the block:\n  README:    " +
             (more_a ? line_a : "(end)") + "\n  generated: " + (more_b ? line_b : "(end)");
    }
  }
}

// The README's table is the tables': a row added, renamed or given another
// default must reach it.
TEST(DvpOptions, ReadmeTableIsTheGeneratedOne) {
  const std::string readme = ReadFile(DVP_README_PATH);
  EXPECT_EQ(FirstDifference(MarkedOptionsTable(readme), DvpPatchMatchOptionsTable()), "")
      << "The README's options table is out of date: run build/bin/dvp_options_table "
         "--update README.md";
}

TEST(DvpOptions, ReadmeTableHasARowPerOptionWithItsDefault) {
  const std::string table = DvpPatchMatchOptionsTable();
  size_t rows = 0;
  mvs::dvp::VisitDvpPatchMatchOptions([&](const auto& spec, auto) {
    ++rows;
    EXPECT_NE(table.find("| `" + std::string(spec.name) + "` |"), std::string::npos)
        << spec.name;
  });
  EXPECT_NE(table.find("| `window_radius` | 5 | [1, 10] | px |"), std::string::npos);
  EXPECT_NE(table.find("| `normal_perturbation_deg` | 15 | [0, 90] | deg |"), std::string::npos);
  EXPECT_NE(table.find("| `cache_size` | 32 | > 0 | GB |"), std::string::npos);
  EXPECT_NE(table.find("| `prior_path` | empty |"), std::string::npos);
  EXPECT_EQ(table.find("anchor_tries"), std::string::npos);
  size_t lines = 0;
  for (char c : table) lines += c == '\n';
  EXPECT_EQ(table.find("| option |"), table.find("|"));
  EXPECT_GT(lines, rows + 2);
}

TEST(DvpOptions, ReplacesOnlyTheMarkedBlock) {
  const std::string readme = std::string("intro\n") + kDvpOptionsBegin + "\nold\n" +
                             kDvpOptionsEnd + "\noutro\n";
  const std::string updated = ReplaceMarkedOptionsTable(readme, "\nnew\n");
  EXPECT_EQ(updated, std::string("intro\n") + kDvpOptionsBegin + "\nnew\n" + kDvpOptionsEnd +
                         "\noutro\n");
  EXPECT_EQ(MarkedOptionsTable(updated), "\nnew\n");
  EXPECT_THROW(MarkedOptionsTable("no markers"), std::invalid_argument);
  EXPECT_THROW(ReplaceMarkedOptionsTable(std::string(kDvpOptionsEnd) + kDvpOptionsBegin, ""),
               std::invalid_argument);
}

TEST(DvpOptions, FindsProjectPathInArgv) {
  std::vector<std::string> args = {"colmap", "--project_path", "p.ini"};
  std::vector<char*> argv = Argv(&args);
  EXPECT_TRUE(HasProjectPath(static_cast<int>(argv.size()), argv.data()));
  EXPECT_FALSE(HasProjectPath(1, argv.data()));
}

}  // namespace
}  // namespace colmap
