// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Test-only: the small dense workspace of the stereo tests, three views of
// the textured plane z = 2 (kernel/test_scene.h), each a problem with the
// other two as sources; and the parts of a run on it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/stereo/patch_match_options.h"
#include "colmap/mvs/dvp/stereo/resume_state.h"
#include "colmap/mvs/dvp/stereo/stereo_run.h"
#include "colmap/mvs/dvp/stereo/views.h"
#include "colmap/mvs/dvp/stereo/workspace.h"
#include "colmap/scene/reconstruction.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace testing {

constexpr int kViewWidth = 96, kViewHeight = 72;
// The three views' camera centres (x; y = z = 0) in the first one's frame.
constexpr float kViewCameraX[3] = {0.0f, 0.2f, -0.2f};

// Writes root/images/view<i>.png, root/stereo/patch-match.cfg (`__all__`
// for each) and root/sparse (the sparse points on the plane). *model: the
// model without its points, for tests that change it and write it again.
void WriteThreeViewWorkspace(const std::filesystem::path& root, Reconstruction* model);

// A fresh folder for the running test (NewTestDir, named by its suite and
// name) holding the three-view workspace; *model as above.
std::filesystem::path NewThreeViewWorkspace(Reconstruction* model = nullptr);

// The fixture of the tests of a run's parts: a fresh three-view workspace
// per test, and options for a run on it at `num_scales` scales with one
// geometric pass.
class ThreeViewWorkspaceTest : public ::testing::Test {
 protected:
  explicit ThreeViewWorkspaceTest(int num_scales) {
    options_.num_scales = num_scales;
    options_.num_geom_passes = 1;
  }
  void SetUp() override { root_ = NewThreeViewWorkspace(); }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::filesystem::path root_;
  DvpPatchMatchOptions options_;
};

// `model` with six points at depth points_z, seen by all three views:
// COLMAP's depth ranges come from them.
void WriteSparseModel(const Reconstruction& model, double points_z,
                      const std::filesystem::path& root);

// A run's parts on a workspace as the controller holds them: the
// workspace opened with `options` (num_scales > 0: the scales are given),
// the run, every image's geometry and the resume state. One at a time: it
// holds the workspace's lock.
struct TestRunParts {
  TestRunParts(const std::filesystem::path& root, const DvpPatchMatchOptions& options);
  TestRunParts(const TestRunParts&) = delete;
  TestRunParts& operator=(const TestRunParts&) = delete;

  int Ref(size_t problem_idx) const { return run.problems[problem_idx].ref_image_idx; }
  const ViewInfo& RefView(size_t problem_idx) const { return views[Ref(problem_idx)]; }
  // Saves planes of constant `depth` as the state of a problem after
  // `pass`, at its reference's size in that pass (or `width` x `height`).
  void SaveState(size_t problem_idx, int pass, float depth, int width = 0, int height = 0) const;
  bool HasState(size_t problem_idx, int pass) const;

  std::unique_ptr<DvpWorkspace> workspace;
  StereoRun run;
  std::vector<ViewInfo> views;  // per image: the geometry
  std::unique_ptr<ResumeState> resume;
};

// Writes valid maps of constant `depth` (normals facing the camera) for an
// image, at its working size: a finished output.
void WriteConstantMaps(const DvpWorkspace& workspace, int image_idx, MapType type, float depth);

}  // namespace testing
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
