// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Failure (c) of the suite issue, at small size on the CPU backend: a
// textured board in front of a plain wall. A wall pixel beside the board's
// edge has no texture of its own, so its patch matches best at the board's
// depth (foreground fattening). With area-aware patches the wall pixel's
// patch leaves the board's samples out: it is textureless, unreliable, and
// no longer borrows the board's depth. A real prior leaves the pixels along
// the edge without an area, where prior-depth patches do the same from the
// coarse depth itself.
#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/kernel/matching_cost.h"
#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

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
    K = testing::TestIntrinsics(kWidth, kHeight);
    ref = Render(Rigid(), &ref_depth);
    sources = testing::RenderedSources(
        K, {MakeVec3(-0.25f, 0, 0), MakeVec3(0.25f, 0.03f, 0), MakeVec3(0, -0.2f, 0)},
        [&](const Rigid& T) {
          HostImage unused;
          return Render(T, &unused);
        },
        &srcs);
    // The prior's areas from the true depth edge: board 1, wall 0.
    labels = ref_depth;
    for (float& l : labels.data) l = l < 2.5f ? 1.0f : 0.0f;
    problem = testing::LabelledProblem(&ref, K, sources, &labels, 1.0f, 5.0f);
  }

  HostImage Render(const Rigid& T, HostImage* depth) const {
    HostImage wall_depth, board_depth;
    const HostImage w = testing::RenderPlane(wall, K, T, kWidth, kHeight, &wall_depth);
    const HostImage b = testing::RenderPlane(board, K, T, kWidth, kHeight, &board_depth);
    return testing::Occlude(b, board_depth, w, wall_depth, depth);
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

  testing::TexturedPlane wall, board;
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

// The labels a real prior gives: the pixels within `band` px of the depth
// edge are boundary (-1), since the monocular depth's gradient is steep there.
HostImage LabelsWithBoundaryBand(const BoardBeforeWall& scene, int band) {
  HostImage labels = scene.labels;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      for (int dx = -band; dx <= band; ++dx) {
        const int nx = x + dx;
        if (nx < 0 || nx >= kWidth) continue;
        if (scene.labels.data[y * kWidth + nx] != scene.labels.data[y * kWidth + x]) {
          labels.data[y * kWidth + x] = -1.0f;
        }
      }
    }
  }
  return labels;
}

// 1 / depth, blurred across the edge (a 5 px box along the rows) as a
// monocular network blurs its depth edges.
HostImage BlurredInverseDepth(const HostImage& depth) {
  HostImage w = depth;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      float sum = 0;
      int n = 0;
      for (int dx = -2; dx <= 2; ++dx) {
        const int nx = x + dx;
        if (nx < 0 || nx >= kWidth) continue;
        sum += 1.0f / depth.data[y * kWidth + nx];
        ++n;
      }
      w.data[y * kWidth + x] = sum / n;
    }
  }
  return w;
}

TEST(PriorDepthPatches, StopForegroundFatteningWhereTheLabelsLeaveTheEdgeWithoutAnArea) {
  auto backend = CreateCpuBackend(-1);
  BoardBeforeWall before;
  before.labels = LabelsWithBoundaryBand(before, 4);
  before.problem.params.anchor_area_fallback = false;
  before.problem.params.planar_prior_weight = 0.0f;
  before.problem.params.area_aware_patches = true;
  const HostImage prior = BlurredInverseDepth(before.ref_depth);
  before.problem.prior_inverse_depth = &prior;  // present, but the switch is off
  const double fat_before = before.Fattening(backend->RunPass(before.problem).planes);
  BoardBeforeWall after;
  after.labels = before.labels;
  after.problem.params = before.problem.params;
  after.problem.params.prior_depth_patches = true;
  after.problem.prior_inverse_depth = &prior;
  const double fat_after = after.Fattening(backend->RunPass(after.problem).planes);
  std::cout << "wall pixels beside the edge at the board's depth, edge pixels without an area: "
            << 100 * fat_before << " % area-aware, " << 100 * fat_after
            << " % with prior-depth patches" << std::endl;
  EXPECT_GT(fat_before, 0.3);
  EXPECT_LT(fat_after, 0.15);
}

// On a slanted plane the patch keeps its samples: the slope of the coarse
// depth is part of what a sample is compared with. Across a step it loses
// the other side's, and a ramp steeper than any surface is no slope.
TEST(PriorDepthPatches, KeepTheSamplesOfASlantedSurfaceAndDropTheOtherSideOfAStep) {
  HostImage image, w;
  image.width = w.width = 32;
  image.height = w.height = 32;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      image.data.push_back(static_cast<float>((x * 7 + y * 13) % 17) / 17.0f);
      w.data.push_back(0.5f + 0.04f * x);  // 3.5 % of w per pixel at the centre
    }
  }
  const ImageView view{image.data.data(), image.width, image.height};
  const float fx = 100.0f;  // surfaces up to 5.67 % per pixel
  auto gather = [&](bool with_prior) {
    PatchSampling s = MakePatchSampling(view, 0.2f, 5.0f);
    if (with_prior) KeepPatchToPriorSurface(&s, w.data.data(), 0.1f, fx, 16, 16);
    RefPatch patch;
    GatherRefPatch(s, 16, 16, 4, 2, &patch);
    EXPECT_TRUE(patch.valid);
    return std::make_pair(patch, s.prior);
  };
  const RefPatch flat = gather(false).first;
  const auto [slanted, surface] = gather(true);
  // Without the slope the outer columns (dx = +-4, 14 % off) would go.
  EXPECT_TRUE(slanted.on_prior_surface);
  EXPECT_NEAR(slanted.sum_w, flat.sum_w, 1e-4f * flat.sum_w);
  EXPECT_NEAR(surface.gx, 0.04f, 1e-5f);
  for (int i = 0; i < 32 * 32; ++i) w.data[i] = i % 32 < 16 ? 0.8f : 1.2f;  // a step at x = 16
  EXPECT_LT(gather(true).first.sum_w, 0.75f * flat.sum_w);  // the left of the step is gone
  for (int i = 0; i < 32 * 32; ++i) w.data[i] = 1.0f + 0.2f * (i % 32 - 16);  // 20 % per px
  EXPECT_EQ(gather(true).second.gx, 0.0f);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
