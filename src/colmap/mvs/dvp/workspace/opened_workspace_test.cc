// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/workspace/opened_workspace.h"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/util/sparse_model_test_scene.h"
#include "colmap/mvs/dvp/util/test_support.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

// A workspace of three images' model, without the images themselves.
WorkspacePaths MakeWorkspace(const std::string& name) {
  const fs::path root = testing::NewTestDir("opened_workspace_" + name);
  fs::create_directories(root / "images");
  fs::copy(testing::WriteSparseModel(name, /*text=*/false), root / "sparse");
  return WorkspacePaths(root.string());
}

OpenedWorkspace Open(const WorkspacePaths& paths, const ShardSelection& shard = {},
                     const std::function<void()>& checks = nullptr) {
  return OpenedWorkspace(paths, WorkspaceLayout::kColmap, "dvp_test", shard, checks,
                         {paths.DepthMapsDir()});
}

TEST(OpenedWorkspace, NamesWhatIsNoWorkspace) {
  const fs::path root = testing::NewTestDir("opened_workspace_none");
  testing::ExpectThrowNaming([&] { Open(WorkspacePaths((root / "x").string())); },
                             "Workspace " + (root / "x").string() + " does not exist");
  testing::ExpectThrowNaming([&] { Open(WorkspacePaths(root.string())); },
                             root.string() + " is not a COLMAP dense workspace");
  fs::create_directories(root / "images");
  fs::create_directories(root / "sparse");
  testing::ExpectThrowNaming([&] { Open(WorkspacePaths(root.string())); },
                             "No sparse model in " + (root / "sparse").string());
  // Nothing was locked or written.
  EXPECT_FALSE(fs::exists(root / "stereo"));
  // A PMVS workspace needs only its folder.
  EXPECT_NO_THROW(CheckWorkspace(WorkspacePaths(root.string()), WorkspaceLayout::kPmvs));
}

TEST(OpenedWorkspace, RunsTheCommandsChecksBeforeItLocksOrWrites) {
  const WorkspacePaths paths = MakeWorkspace("checks");
  testing::ExpectThrowNaming(
      [&] { Open(paths, {}, [] { throw std::invalid_argument("bad option"); }); }, "bad option");
  EXPECT_FALSE(fs::exists(paths.StereoDir()));
  const OpenedWorkspace opened = Open(paths);
  EXPECT_TRUE(fs::is_directory(paths.DepthMapsDir()));
  EXPECT_TRUE(fs::exists(paths.LockPrefix("dvp_test") + ".lock"));
  EXPECT_EQ(opened.ReadModel().views.size(), 3u);
  EXPECT_EQ(opened.ReadModel(SparseModelParts::kWithObservations).view_observations.size(), 3u);
}

// A killed run's temporary: its process is gone.
fs::path WriteDeadTemporary(const std::string& dir) {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  const fs::path path = fs::path(dir) / ("a.bin." + std::to_string(child) + "-0123abcd-0.tmp");
  std::ofstream(path) << "half";
  return path;
}

TEST(OpenedWorkspace, ARunOfEverythingRemovesWhatDeadRunsLeftAndAShardDoesNot) {
  const WorkspacePaths paths = MakeWorkspace("temporaries");
  fs::create_directories(paths.DepthMapsDir());
  const fs::path left = WriteDeadTemporary(paths.DepthMapsDir());
  { const OpenedWorkspace shard = Open(paths, ShardSelection::Parse("0/2", "", "--Test.")); }
  EXPECT_TRUE(fs::exists(left));
  { const OpenedWorkspace all = Open(paths); }
  EXPECT_FALSE(fs::exists(left));
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
