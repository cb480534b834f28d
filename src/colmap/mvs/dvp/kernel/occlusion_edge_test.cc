// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Failure (c) of the suite issue, at small size on the CPU backend: a
// textured board in front of a plain wall. A wall pixel beside the board's
// edge has no texture of its own, so its patch matches best at the board's
// depth (foreground fattening). With area-aware patches the wall pixel's
// patch leaves the board's samples out: it is textureless, unreliable, and
// no longer borrows the board's depth.
#include <cmath>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

using testing::Occlude;
using testing::RenderPlane;
using testing::TestIntrinsics;
using testing::TexturedPlane;
using testing::TranslatedCamera;

constexpr int kWidth = 128, kHeight = 96;

struct BoardBeforeWall {
  BoardBeforeWall() {
    wall.c = 3.0f;  // z = 3
    wall.amplitude = 0.0f;
    board.c = 1.8f;  // z = 1.8, the left half of the view
    board.poster_only = true;
    board.poster_min_x = -2.0f;
    board.poster_max_x = -0.05f;
    board.poster_min_y = -2.0f;
    board.poster_max_y = 2.0f;
    K = TestIntrinsics(kWidth, kHeight);
    ref = Render(Rigid(), &ref_depth);
    for (Vec3 c : {MakeVec3(-0.25f, 0, 0), MakeVec3(0.25f, 0.03f, 0), MakeVec3(0, -0.2f, 0)}) {
      PassSource s;
      s.K = K;
      s.src_from_ref = TranslatedCamera(c);
      s.ref_from_src = TranslatedCamera(-c);
      HostImage unused;
      srcs.push_back(Render(s.src_from_ref, &unused));
      sources.push_back(s);
    }
    for (size_t j = 0; j < sources.size(); ++j) sources[j].image = &srcs[j];
    // The prior's areas from the true depth edge: board 1, wall 0.
    labels = ref_depth;
    for (float& l : labels.data) l = l < 2.5f ? 1.0f : 0.0f;
    problem = testing::LabelledProblem(&ref, K, sources, &labels, 1.0f, 5.0f);
  }

  HostImage Render(const Rigid& T, HostImage* depth) const {
    HostImage wall_depth, board_depth;
    const HostImage w = RenderPlane(wall, K, T, kWidth, kHeight, &wall_depth);
    const HostImage b = RenderPlane(board, K, T, kWidth, kHeight, &board_depth);
    return Occlude(b, board_depth, w, wall_depth, depth);
  }

  // Share of wall pixels within 8 px right of the board's edge that took
  // the board's depth (within 5 %).
  double Fattening(const std::vector<Plane>& planes) const {
    int fat = 0, total = 0;
    for (int y = 8; y < kHeight - 8; ++y) {
      int edge = 0;
      while (edge < kWidth && ref_depth.data[y * kWidth + edge] < 2.5f) ++edge;
      for (int x = edge; x < edge + 8 && x < kWidth; ++x) {
        fat += std::fabs(planes[y * kWidth + x].depth - 1.8f) < 0.05f * 1.8f;
        ++total;
      }
    }
    return static_cast<double>(fat) / total;
  }

  TexturedPlane wall, board;
  Intrinsics K;
  HostImage ref, ref_depth, labels;
  std::vector<HostImage> srcs;
  std::vector<PassSource> sources;
  PassProblem problem;
};

TEST(AreaAwarePatches, StopForegroundFatteningAtAnOcclusionEdge) {
  auto backend = CreateCpuBackend(-1);
  // The paper's anchors: the anchor fallback (ours, off by default) hands
  // the plain wall's pixels anchors on the board, which undoes what
  // area-aware patches do here (100 % fattening with both on).
  BoardBeforeWall before;
  before.problem.params.anchor_area_fallback = false;
  before.problem.params.planar_prior_weight = 0.0f;
  const double fat_before = before.Fattening(backend->RunPass(before.problem).planes);
  BoardBeforeWall after;
  after.problem.params = before.problem.params;
  after.problem.params.area_aware_patches = true;
  const double fat_after = after.Fattening(backend->RunPass(after.problem).planes);
  std::cout << "wall pixels beside the edge at the board's depth: " << 100 * fat_before
            << " % with regular patches, " << 100 * fat_after << " % area-aware" << std::endl;
  EXPECT_GT(fat_before, 0.3);
  EXPECT_LT(fat_after, 0.25);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
