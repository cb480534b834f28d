// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Test-only: the small dense workspace of the stereo tests, three views of
// the textured plane z = 2 (kernel/test_scene.h), each a problem with the
// other two as sources.
#pragma once

#include <filesystem>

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

// `model` with six points at depth points_z, seen by all three views:
// COLMAP's depth ranges come from them.
void WriteSparseModel(const Reconstruction& model, double points_z,
                      const std::filesystem::path& root);

}  // namespace testing
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
