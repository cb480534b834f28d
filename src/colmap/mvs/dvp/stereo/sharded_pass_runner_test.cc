// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// One pass of one shard at a time on the three-view workspace, each a
// process of its own, with a pass that writes what the controller's would
// (constant maps and states) instead of running the kernel.
#include "colmap/mvs/dvp/stereo/sharded_pass_runner.h"

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/stereo/test_workspace.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

using Ran = std::vector<std::pair<int, size_t>>;  // (pass, problem) in the order they ran

// One scale, one geometric pass: pass 0 writes the photometric maps, pass 1
// (the final one) the geometric maps.
class ShardedPassRunnerTest : public testing::ThreeViewWorkspaceTest {
 protected:
  ShardedPassRunnerTest() : ThreeViewWorkspaceTest(/*num_scales=*/1) {}

  // Runs `pass` of `shard` (or of the listed images); returns the error
  // message, "" on success.
  std::string RunShard(int pass, const std::string& shard, const std::string& image_names = "") {
    DvpPatchMatchOptions options = options_;
    options.pass = pass;
    options.shard = shard;
    options.image_names = image_names;
    try {
      testing::TestRunParts parts(root_, options);
      summary_ = DvpRunSummary();
      ShardedPassRunner::Steps steps;
      steps.start_workers = [&] { ++num_starts_; };
      steps.run_pass = [&](const SchedulePass& p, const std::vector<bool>& selected) {
        for (size_t i = 0; i < selected.size(); ++i) {
          if (selected[i] && !parts.resume->DoneBefore(i)) RunProblem(parts, p, i);
        }
      };
      ShardedPassRunner(options, *parts.workspace, parts.run, parts.resume.get(), &summary_,
                        std::move(steps))
          .Run(std::chrono::steady_clock::now());
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
  void RunProblem(const testing::TestRunParts& parts, const SchedulePass& pass, size_t i) {
    ran_.emplace_back(pass.index, i);
    if (!writes_outputs_) return;
    if (pass.write_maps) {
      testing::WriteConstantMaps(*parts.workspace, parts.Ref(i), MapTypeOf(pass), 2.0f);
    }
    parts.SaveState(i, pass.index, 2.0f);
  }
  // The manifest: the first shard of pass 0 writes it, the last of the final pass removes it.
  bool RunInProgress() const {
    return std::filesystem::exists(root_ / "stereo" / "dvp_resume" / "run.txt");
  }

  DvpRunSummary summary_;
  Ran ran_;
  int num_starts_ = 0;
  bool writes_outputs_ = true;
};

TEST_F(ShardedPassRunnerTest, TheShardsOfEachPassRunEveryProblemOnceAndTheLastOneEndsTheRun) {
  for (int pass = 0; pass < 2; ++pass) {
    ASSERT_EQ(RunShard(pass, "1/2"), "");
    EXPECT_TRUE(RunInProgress()) << pass;
    ASSERT_EQ(RunShard(pass, "0/2"), "");
  }
  EXPECT_EQ(ran_, (Ran{{0, 1}, {0, 0}, {0, 2}, {1, 1}, {1, 0}, {1, 2}}));
  EXPECT_EQ(num_starts_, 4);
  EXPECT_FALSE(RunInProgress());
  // The run has ended: its final pass again has nothing to do.
  EXPECT_EQ(RunShard(1, "0/2"), "");
  EXPECT_EQ(ran_.size(), 6u);
}

TEST_F(ShardedPassRunnerTest, AProblemThatMovedOnToALaterPassHasFinishedThisOne) {
  ASSERT_EQ(RunShard(0, ""), "");
  ASSERT_EQ(RunShard(1, "", "view1.png"), "");
  EXPECT_EQ(summary_.num_problems, 1);
  EXPECT_EQ(summary_.resumed_from_pass, 1);
  ran_.clear();
  ASSERT_EQ(RunShard(0, ""), "");
  EXPECT_EQ(summary_.num_problems, 3);
  EXPECT_EQ(summary_.num_skipped, 1);
  EXPECT_EQ(ran_, (Ran{{0, 0}, {0, 2}}));
}

// Shard 0/2 of pass 1 reads view1 as a source: its state after pass 0 is
// shard 1/2's.
TEST_F(ShardedPassRunnerTest, APassWaitsForEveryShardOfThePassBefore) {
  ASSERT_EQ(RunShard(0, "0/2"), "");
  const std::string error = RunShard(1, "0/2");
  EXPECT_NE(error.find("The state of view1.png after pass 0 ("), std::string::npos) << error;
  EXPECT_NE(error.find(") is missing: run every shard of pass 0 first."), std::string::npos)
      << error;
  EXPECT_EQ(ran_.size(), 2u);
}

TEST_F(ShardedPassRunnerTest, ALaterPassWithoutARunIsRefusedAndAFinishedPassZeroDoesNothing) {
  const std::string error = RunShard(1, "");
  EXPECT_NE(error.find("holds no run. Run the passes from 0 with the same options."),
            std::string::npos)
      << error;
  ASSERT_EQ(RunShard(0, ""), "");
  ASSERT_EQ(RunShard(1, ""), "");
  ran_.clear();
  EXPECT_EQ(RunShard(0, ""), "");  // every final map exists
  EXPECT_EQ(summary_.num_skipped, 3);
  EXPECT_TRUE(ran_.empty());
  EXPECT_FALSE(RunInProgress());
}

TEST_F(ShardedPassRunnerTest, OptionsThatNoPassCanRunWithAreRefusedByName) {
  options_.overwrite = true;
  EXPECT_NE(RunShard(0, "0/2").find("overwrite cannot be combined with pass"), std::string::npos);
  options_.overwrite = false;
  EXPECT_NE(RunShard(2, "").find("the schedule has passes 0 to 1"), std::string::npos);
  EXPECT_NE(RunShard(0, "", "nope.png").find("nope.png is no problem's reference image"),
            std::string::npos);
  EXPECT_TRUE(ran_.empty());
}

TEST_F(ShardedPassRunnerTest, APassWhoseStatesDidNotReachTheDiskFails) {
  writes_outputs_ = false;
  const std::string error = RunShard(0, "");
  EXPECT_NE(error.find("An output of this run did not reach the disk intact: "),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("view0.png.pass0.bin is missing"), std::string::npos) << error;
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
