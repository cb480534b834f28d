// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Failure (b) of the suite issue, at small size on the CPU backend: a
// textured sphere resting on a textured table in front of a plain wall.
// Kept as a guard: see the test's comment for what was measured.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/kernel/test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

constexpr int kWidth = 128, kHeight = 96;

struct SphereOnTable {
  // Reference frame: camera at the origin looking along +z, y down.
  Vec3 centre = MakeVec3(0.0f, 0.15f, 2.2f);
  float radius = 0.35f;
  float table_y = 0.5f;   // the sphere rests on it
  float wall_z = 4.0f;

  // 0 sphere, 1 table, 2 wall, -1 nothing; t along the ray (z = 1).
  int Hit(Vec3 o, Vec3 d, float* t_out) const {
    float best = 1e9f;
    int what = -1;
    const Vec3 oc = o - centre;
    const float b = Dot(oc, d), c = Dot(oc, oc) - radius * radius, a = Dot(d, d);
    const float disc = b * b - a * c;
    if (disc >= 0) {
      const float t = (-b - std::sqrt(disc)) / a;
      if (t > 0 && t < best) best = t, what = 0;
    }
    if (std::fabs(d.y) > 1e-9f) {
      const float t = (table_y - o.y) / d.y;
      if (t > 0 && t < best && (o + t * d).z < wall_z) best = t, what = 1;
    }
    if (std::fabs(d.z) > 1e-9f) {
      const float t = (wall_z - o.z) / d.z;
      if (t > 0 && t < best) best = t, what = 2;
    }
    *t_out = best;
    return what;
  }

  float sphere_amplitude = 0.35f;
  float Texture(Vec3 X, int what) const {
    if (what == 2) return 0.5f;
    const float amplitude = what == 0 ? sphere_amplitude : 0.35f;
    return 0.5f + amplitude * (0.5f * std::sin(23.0f * X.x + 3.0f * X.y + 11.0f * X.z) +
                           0.3f * std::sin(31.0f * X.y - 7.0f * X.x + 1.0f) +
                           0.2f * std::sin(57.0f * (X.x + X.z)));
  }

  HostImage Render(const Rigid& T, const Intrinsics& K, HostImage* depth, HostImage* what) const {
    HostImage img;
    img.width = kWidth;
    img.height = kHeight;
    img.data.assign(kWidth * kHeight, 0.0f);
    if (depth) *depth = img;
    if (what) *what = img;
    Mat3 Rt;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) Rt.m[3 * i + k] = T.R.m[3 * k + i];
    const Vec3 o = -(Rt * T.t);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const Vec3 d = Rt * PixelRay(K, x, y);
        float t;
        const int w = Hit(o, d, &t);
        if (w < 0) continue;
        img.data[y * kWidth + x] = Texture(o + t * d, w);
        if (depth) depth->data[y * kWidth + x] = t;
        if (what) what->data[y * kWidth + x] = w;
      }
    return img;
  }

  explicit SphereOnTable(float amplitude = 0.35f) : sphere_amplitude(amplitude) {
    K = testing::TestIntrinsics(kWidth, kHeight);
    ref = Render(Rigid(), K, &ref_depth, &ref_what);
    sources = testing::RenderedSources(K,
                              {MakeVec3(-0.3f, 0, 0), MakeVec3(0.3f, 0.05f, 0),
                               MakeVec3(0, -0.25f, 0), MakeVec3(0.15f, 0.2f, 0)},
                              [&](const Rigid& T) { return Render(T, K, nullptr, nullptr); },
                              &srcs);
    labels = ref_what;
    problem = testing::LabelledProblem(&ref, K, sources, &labels, 1.0f, 6.0f);
  }

  // Share of the sphere's upper half within 2 % of the true depth.
  double UpperSphereAccuracy(const std::vector<Plane>& planes) const {
    int good = 0, total = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const int i = y * kWidth + x;
        if (ref_what.data[i] != 0) continue;
        const Vec3 X = ref_depth.data[i] * PixelRay(K, x, y);
        if (X.y > centre.y) continue;
        ++total;
        good += std::fabs(planes[i].depth - ref_depth.data[i]) < 0.02f * ref_depth.data[i];
      }
    return static_cast<double>(good) / total;
  }

  Intrinsics K;
  HostImage ref, ref_depth, ref_what, labels;
  std::vector<HostImage> srcs;
  std::vector<PassSource> sources;
  PassProblem problem;
};

// The guess for failure (b) was that anchors on the table pull the
// sphere's planes flat. With the sphere in the table's homogeneous area (the
// prior failed to separate them) and weak sphere texture, so that some of
// its pixels are unreliable and take anchors, DVP stays as accurate as the
// configuration without anchors and geometry prior. Measured: 94.0 % against
// 92.8 %; with no labels, separate labels and strong texture the same
// (91.9-94.4 % for every component switched off alone). The failure did not
// reproduce in one pass at this size; benchmark/RESULTS.md says so.
TEST(SphereOnTable, AnchorsDoNotFlattenASphereInTheTablesArea) {
  auto backend = CreateCpuBackend(-1);
  SphereOnTable dvp(0.08f);
  for (float& label : dvp.labels.data) label = label == 0 ? 1 : label;
  const PassResult with_priors = backend->RunPass(dvp.problem);
  SphereOnTable plain(0.08f);
  plain.problem.params.use_anchors = false;
  plain.problem.params.normal_aggregation_propagation = false;
  plain.problem.params.normal_aggregation_refinement = false;
  plain.problem.params.epipolar_depth_intervals = false;
  const PassResult without = backend->RunPass(plain.problem);
  int deformable = 0;
  for (size_t i = 0; i < with_priors.reliable.size(); ++i) {
    deformable += dvp.ref_what.data[i] == 0 && !with_priors.reliable[i];
  }
  const double dvp_accuracy = dvp.UpperSphereAccuracy(with_priors.planes);
  const double plain_accuracy = plain.UpperSphereAccuracy(without.planes);
  std::cout << "upper half of the sphere within 2 %: " << 100 * dvp_accuracy << " % with DVP, "
            << 100 * plain_accuracy << " % without anchors and geometry prior; " << deformable
            << " unreliable sphere pixels" << std::endl;
  EXPECT_GT(deformable, 20);  // the anchors had pixels to act on
  EXPECT_GT(dvp_accuracy, 0.85);
  EXPECT_GT(dvp_accuracy, plain_accuracy - 0.03);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
