// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// One pass of each backend on an analytic scene: a slanted textured plane
// seen by a reference and two source cameras.
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/kernel/device_memory.h"
#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

constexpr int kWidth = 120, kHeight = 90;

struct Scene {
  Scene() {
    plane.n = Normalized(MakeVec3(0.25f, 0.1f, -1.0f));
    plane.c = 2.0f * -plane.n.z;  // passes through (0, 0, 2)
    K = testing::TestIntrinsics(kWidth, kHeight);
    ref = testing::RenderPlane(plane, K, Rigid(), kWidth, kHeight, &ref_depth);
    sources = testing::RenderedSources(
        K, {MakeVec3(-0.3f, 0, 0), MakeVec3(0.3f, 0.05f, 0)},
        [&](const Rigid& T) { return testing::RenderPlane(plane, K, T, kWidth, kHeight); }, &srcs);
    problem.ref_image = &ref;
    problem.K = K;
    problem.sources = sources;
    problem.params.depth_min = 1.0f;
    problem.params.depth_max = 4.0f;
    problem.params.anchor_max_radius = 40;
    problem.params.num_iterations = 4;
  }
  // Fraction of pixels (10 px from the border) within 1% of the truth.
  double FractionCorrect(const std::vector<Plane>& planes) const {
    int good = 0, total = 0;
    for (int y = 10; y < kHeight - 10; ++y)
      for (int x = 10; x < kWidth - 10; ++x) {
        const float truth = ref_depth.data[y * kWidth + x];
        good += std::fabs(planes[y * kWidth + x].depth - truth) < 0.01f * truth;
        ++total;
      }
    return static_cast<double>(good) / total;
  }
  testing::TexturedPlane plane;
  Intrinsics K;
  HostImage ref, ref_depth;
  std::vector<HostImage> srcs;
  std::vector<PassSource> sources;
  PassProblem problem;
};

TEST(CpuBackend, RecoversASlantedPlaneFromRandomInit) {
  Scene scene;
  auto backend = CreateCpuBackend(-1);
  const PassResult result = backend->RunPass(scene.problem);
  ASSERT_EQ(result.planes.size(), static_cast<size_t>(kWidth * kHeight));
  EXPECT_GT(scene.FractionCorrect(result.planes), 0.9);
  // Normals follow the plane.
  const Plane& centre = result.planes[(kHeight / 2) * kWidth + kWidth / 2];
  EXPECT_GT(Dot(centre.n, scene.plane.n), 0.98f);
}

TEST(CpuBackend, SameSeedSameResultDifferentSeedDifferentStart) {
  Scene scene;
  scene.problem.params.num_iterations = 1;
  auto backend = CreateCpuBackend(2);
  const PassResult a = backend->RunPass(scene.problem);
  const PassResult b = backend->RunPass(scene.problem);
  scene.problem.params.seed = 99;
  const PassResult c = backend->RunPass(scene.problem);
  int same_ab = 0, same_ac = 0;
  for (size_t i = 0; i < a.planes.size(); ++i) {
    same_ab += a.planes[i].depth == b.planes[i].depth;
    same_ac += a.planes[i].depth == c.planes[i].depth;
  }
  EXPECT_EQ(same_ab, static_cast<int>(a.planes.size()));
  EXPECT_LT(same_ac, static_cast<int>(a.planes.size()) / 2);
}

// Pixels whose plane, normal, cost, filtered depth or anchors differ by
// any bit between two results of the same problem.
int PixelsThatDiffer(const PassResult& a, const PassResult& b) {
  EXPECT_EQ(a.planes.size(), b.planes.size());
  int differ = 0;
  for (size_t i = 0; i < a.planes.size() && i < b.planes.size(); ++i) {
    differ += a.planes[i].depth != b.planes[i].depth || a.planes[i].n.x != b.planes[i].n.x ||
              a.planes[i].n.y != b.planes[i].n.y || a.costs[i] != b.costs[i] ||
              a.filtered_depth[i] != b.filtered_depth[i] ||
              a.num_anchors[i] != b.num_anchors[i] ||
              a.anchor_planes[i].depth != b.anchor_planes[i].depth;
  }
  return differ;
}

int PixelsWithAnchors(const PassResult& r) {
  int n = 0;
  for (uint8_t a : r.num_anchors) n += a > 0;
  return n;
}

// Every step writes only its own pixel (Update only one checkerboard colour)
// and draws from a per-pixel random stream, so the thread count must not
// change a single bit. A step that read a pixel written in the same step
// would make the result depend on the thread interleaving. With anchor
// blocks, the followers' step reads the leaders' anchors, written in the
// step before.
TEST(CpuBackend, ResultDoesNotDependOnTheThreadCount) {
  Scene scene;
  std::vector<PassResult> by_block;
  for (int block : {1, 2}) {
    scene.problem.params.anchor_share_block = block;
    const PassResult one = CreateCpuBackend(1)->RunPass(scene.problem);
    const PassResult four = CreateCpuBackend(4)->RunPass(scene.problem);
    EXPECT_EQ(PixelsThatDiffer(one, four), 0) << block;
    // The anchor steps ran, so they are covered too.
    EXPECT_GT(PixelsWithAnchors(one), 0) << block;
    by_block.push_back(one);
  }
  // The blocks reached the pass: shared anchors change the result.
  EXPECT_GT(PixelsThatDiffer(by_block[0], by_block[1]), 0);
}

// The pixels' order must not change a bit either (each step writes only
// its own pixels and reads none it writes): one-pixel tiles, tiles that do
// not divide the image (120 x 90), and whole rows (also as tiles wider
// than any image) against the default's.
TEST(CpuBackend, TilesDoNotChangeABit) {
  Scene scene;
  const PassResult tiled = CreateCpuBackend(3, DetectCpuIsa())->RunPass(scene.problem);
  for (const CpuTiles tiles : {CpuTiles{1, 1}, CpuTiles{7, 5}, CpuTiles{kWidth, 1},
                               CpuTiles{std::numeric_limits<int>::max(), 1}}) {
    const PassResult other = CreateCpuBackend(3, DetectCpuIsa(), tiles)->RunPass(scene.problem);
    EXPECT_EQ(PixelsThatDiffer(tiled, other), 0) << tiles.width << " x " << tiles.height;
  }
  EXPECT_GT(PixelsWithAnchors(tiled), 0);
  EXPECT_THROW(CreateCpuBackend(1, DetectCpuIsa(), CpuTiles{0, 4}), std::invalid_argument);
}

// The AVX2 loops are the baseline's code with wider vectors and nothing
// contracted into FMA (cpu_isa.h), so a CPU with AVX2 computes what one
// without it does, to the bit.
TEST(CpuBackend, IsaDoesNotChangeABit) {
  if (!CpuIsaSupported(CpuIsa::kAvx2)) {
    GTEST_SKIP() << "this CPU (or this build) has no AVX2: only the baseline loops can run";
  }
  EXPECT_EQ(DetectCpuIsa(), CpuIsa::kAvx2);
  auto avx2 = CreateCpuBackend(2, CpuIsa::kAvx2);
  EXPECT_NE(avx2->Describe().find("AVX2"), std::string::npos) << avx2->Describe();
  Scene scene;
  const PassResult baseline = CreateCpuBackend(2, CpuIsa::kBaseline)->RunPass(scene.problem);
  const PassResult wide = avx2->RunPass(scene.problem);
  EXPECT_EQ(PixelsThatDiffer(baseline, wide), 0);
  EXPECT_GT(PixelsWithAnchors(baseline), 0);
}

TEST(CpuBackend, RefusesAnIsaTheCpuLacks) {
  if (CpuIsaSupported(CpuIsa::kAvx2)) {
    GTEST_SKIP() << "this CPU has AVX2: no instruction set of the backend is missing here";
  }
  EXPECT_THROW(CreateCpuBackend(1, CpuIsa::kAvx2), std::invalid_argument);
  EXPECT_EQ(DetectCpuIsa(), CpuIsa::kBaseline);
}

TEST(CudaBackend, AgreesWithTheCpuBackend) {
  if (NumCudaDevices() == 0) {
    GTEST_SKIP() << "no CUDA device on this machine (the CUDA backend runs on GPU nodes: "
                    "see README, 'Deploying to GPU nodes')";
  }
  Scene scene;
  const PassResult cpu = CreateCpuBackend(-1)->RunPass(scene.problem);
  const PassResult gpu = CreateCudaBackend(0)->RunPass(scene.problem);
  ASSERT_EQ(cpu.planes.size(), gpu.planes.size());
  int agree = 0;
  for (size_t i = 0; i < cpu.planes.size(); ++i) {
    agree += std::fabs(cpu.planes[i].depth - gpu.planes[i].depth) <= 0.01f * cpu.planes[i].depth;
  }
  const double fraction = static_cast<double>(agree) / cpu.planes.size();
  std::printf("CPU/GPU depth agreement within 1%%: %.2f%% of pixels\n", 100 * fraction);
  EXPECT_GT(fraction, 0.9);
  EXPECT_GT(scene.FractionCorrect(gpu.planes), 0.9);
  // The memory accounting: every per-pixel buffer is counted (a plane alone
  // is 16 bytes a pixel), and the CPU backend uses none.
  EXPECT_GT(gpu.device_bytes, 16 * gpu.planes.size());
  // The estimate the backend checks against free memory is what it took.
  EXPECT_EQ(gpu.device_bytes, PassDeviceBytes(scene.problem));
  EXPECT_EQ(cpu.device_bytes, 0u);
  // Anchor blocks: the CUDA backend's two anchor steps are the CPU's.
  scene.problem.params.anchor_share_block = 2;
  const PassResult cpu_blocks = CreateCpuBackend(-1)->RunPass(scene.problem);
  const PassResult gpu_blocks = CreateCudaBackend(0)->RunPass(scene.problem);
  int agree_blocks = 0;
  for (size_t i = 0; i < cpu_blocks.planes.size(); ++i) {
    agree_blocks += std::fabs(cpu_blocks.planes[i].depth - gpu_blocks.planes[i].depth) <=
                    0.01f * cpu_blocks.planes[i].depth;
  }
  EXPECT_GT(static_cast<double>(agree_blocks) / cpu_blocks.planes.size(), 0.9);
  EXPECT_GT(scene.FractionCorrect(gpu_blocks.planes), 0.9);
  const std::string description = CreateCudaBackend(0)->Describe();
  std::printf("%s\n", description.c_str());
  EXPECT_NE(description.find("stack frame"), std::string::npos);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
