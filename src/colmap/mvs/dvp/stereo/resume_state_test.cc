// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The resume state on the three-view workspace, its states and maps
// written here as a run would leave them (no kernel runs).
#include "colmap/mvs/dvp/stereo/resume_state.h"

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/stereo/test_workspace.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Two scales, one geometric pass: pass 0 photometric and 1 geometric at the
// coarse scale (48x36), 2 and 3 at the fine one (96x72), writing maps.
class ResumeStateTest : public testing::ThreeViewWorkspaceTest {
 protected:
  ResumeStateTest() : ThreeViewWorkspaceTest(/*num_scales=*/2) {}
  void SetUp() override {
    ThreeViewWorkspaceTest::SetUp();
    Open();
  }
  void TearDown() override {
    parts_.reset();
    ThreeViewWorkspaceTest::TearDown();
  }

  // A new process of a run with options_.
  void Open() {
    parts_.reset();
    parts_ = std::make_unique<testing::TestRunParts>(root_, options_);
  }
  ResumeState& State() { return *parts_->resume; }
  const SchedulePass& Pass(int index) const { return parts_->run.schedule[index]; }
  void WriteFinalMaps(size_t problem_idx, MapType type = MapType::kGeometric) {
    testing::WriteConstantMaps(*parts_->workspace, parts_->Ref(problem_idx), type, 2.0f);
  }
  // A run that began now, with nothing killed before it.
  void StartRun() {
    State().FindFinishedProblems();
    ASSERT_EQ(State().PlanResume(parts_->views), -1);
  }

  std::unique_ptr<testing::TestRunParts> parts_;
};

TEST_F(ResumeStateTest, AProblemIsFinishedWhenItsFinalMapsPassTheCheck) {
  EXPECT_EQ(State().FindFinishedProblems(), 0);
  WriteFinalMaps(1);
  WriteFinalMaps(0, MapType::kPhotometric);  // not the run's output
  std::ofstream(parts_->workspace->DepthMapPath(parts_->Ref(2), MapType::kGeometric))
      << "96&72&1&short";
  EXPECT_EQ(State().FindFinishedProblems(), 1);
  EXPECT_EQ(State().NumFinished(), 1);
  options_.overwrite = true;
  Open();
  EXPECT_EQ(State().FindFinishedProblems(), 0);
}

TEST_F(ResumeStateTest, ANewRunRecordsItsFingerprintAndWhatWasDoneBeforeIt) {
  WriteFinalMaps(1);
  EXPECT_EQ(State().FindFinishedProblems(), 1);
  EXPECT_FALSE(State().InProgress());
  EXPECT_EQ(State().PlanResume(parts_->views), -1);
  EXPECT_TRUE(State().InProgress());
  EXPECT_EQ(State().FirstPass(), 0);
  EXPECT_FALSE(State().DoneBefore(0));
  EXPECT_TRUE(State().DoneBefore(1));
  const std::string manifest = State().Checkpoints().ReadManifest();
  EXPECT_NE(manifest.find("\ndone before: view1.png\n"), std::string::npos) << manifest;
  EXPECT_EQ(manifest.find("done before: view0.png"), std::string::npos) << manifest;
  // Another process of the run (a shard) reads it from the manifest.
  Open();
  EXPECT_TRUE(State().IsThisRun(manifest));
  EXPECT_FALSE(State().DoneBefore(1));
  State().ReadDoneBeforeFrom(manifest);
  EXPECT_TRUE(State().DoneBefore(1));
}

TEST_F(ResumeStateTest, AKilledRunResumesAfterTheLastPassThatEveryProblemFinished) {
  StartRun();
  for (size_t i = 0; i < 3; ++i) parts_->SaveState(i, 0, 1.0f + i);
  parts_->SaveState(0, 1, 5.0f);  // killed in pass 1
  Open();
  State().FindFinishedProblems();
  EXPECT_EQ(State().PlanResume(parts_->views), 1);
  EXPECT_EQ(State().FirstPass(), 1);
  EXPECT_TRUE(State().FinishedBeforeInterruption(0, parts_->RefView(0), Pass(1)));
  EXPECT_FALSE(State().FinishedBeforeInterruption(1, parts_->RefView(1), Pass(1)));
  const std::vector<Plane> planes = State().PlanesBefore(parts_->RefView(2), Pass(1));
  ASSERT_EQ(planes.size(), 48u * 36u);
  EXPECT_EQ(planes[0].depth, 3.0f);
}

// Past a pass that writes maps, a resume needs them too.
TEST_F(ResumeStateTest, APassThatWroteMapsResumesOnlyWithItsMaps) {
  StartRun();
  for (int pass = 0; pass <= 2; ++pass) {
    for (size_t i = 0; i < 3; ++i) parts_->SaveState(i, pass, 2.0f);
  }
  for (size_t i = 0; i < 3; ++i) WriteFinalMaps(i, MapType::kPhotometric);
  Open();
  State().FindFinishedProblems();
  EXPECT_EQ(State().PlanResume(parts_->views), 3);
  std::filesystem::remove(parts_->workspace->NormalMapPath(parts_->Ref(1), MapType::kPhotometric));
  Open();
  State().FindFinishedProblems();
  EXPECT_EQ(State().PlanResume(parts_->views), -1);
}

TEST_F(ResumeStateTest, DamagedStatesStartTheRunOverWithoutThem) {
  StartRun();
  parts_->SaveState(0, 0, 2.0f);
  parts_->SaveState(1, 0, 2.0f);
  parts_->SaveState(2, 0, 2.0f, /*width=*/96, /*height=*/72);  // not the size of pass 0
  Open();
  State().FindFinishedProblems();
  EXPECT_EQ(State().PlanResume(parts_->views), -1);
  EXPECT_EQ(State().FirstPass(), 0);
  EXPECT_FALSE(parts_->HasState(0, 0));
  EXPECT_TRUE(State().InProgress());
}

// The maps that a killed run with other options finished are of its
// options; those it found done before it began stay.
TEST_F(ResumeStateTest, ARunWithOtherOptionsKeepsOnlyWhatThatRunFoundDone) {
  WriteFinalMaps(1);
  StartRun();
  WriteFinalMaps(0);  // finished by that run before it was killed
  options_.kernel.seed = 7;
  Open();
  EXPECT_FALSE(State().InProgress());
  EXPECT_EQ(State().FindFinishedProblems(), 2);
  EXPECT_EQ(State().PlanResume(parts_->views), -1);
  EXPECT_EQ(State().NumFinished(), 1);
  EXPECT_FALSE(State().DoneBefore(0));
  EXPECT_TRUE(State().DoneBefore(1));
  EXPECT_TRUE(State().InProgress());
}

TEST_F(ResumeStateTest, AMissingStateOfThePassBeforeIsNamed) {
  StartRun();
  try {
    State().PlanesBefore(parts_->RefView(0), Pass(1));
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string error = e.what();
    EXPECT_NE(error.find(State().Checkpoints().StatePath("view0.png", 0) +
                         " of the previous pass is missing or damaged"),
              std::string::npos)
        << error;
  }
}

TEST_F(ResumeStateTest, RemovesTheStatesOfTheMarkedProblemsAfterOnePass) {
  for (int pass = 0; pass <= 1; ++pass) {
    for (size_t i = 0; i < 3; ++i) parts_->SaveState(i, pass, 2.0f);
  }
  State().RemoveStates(-1, {true, true, true});
  State().RemoveStates(0, {true, false, true});
  EXPECT_FALSE(parts_->HasState(0, 0));
  EXPECT_TRUE(parts_->HasState(1, 0));
  EXPECT_FALSE(parts_->HasState(2, 0));
  for (size_t i = 0; i < 3; ++i) EXPECT_TRUE(parts_->HasState(i, 1)) << i;
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
