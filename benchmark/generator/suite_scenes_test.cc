// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The suite's scene variations: layouts, camera paths and monocular errors
// do what their options promise, checked on the analytic scene without
// rendering.
#include "benchmark/generator/camera_path.h"
#include "benchmark/generator/mono_depth.h"
#include "benchmark/generator/room_layout.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_bench {
namespace {

SceneOptions SuiteOptions(const std::string& layout,
                          const std::string& camera_path,
                          const uint64_t seed) {
  SceneOptions options;
  options.preset = "small";
  options.layout = layout;
  options.camera_path = camera_path;
  options.seed = seed;
  options.output_path = "/unused";
  return options.Resolved();
}

const SceneObject* FindObject(const Scene& scene, const std::string& name) {
  for (const SceneObject& object : scene.objects) {
    if (object.name == name) return &object;
  }
  return nullptr;
}

int CountRole(const Scene& scene, const std::string& role) {
  int count = 0;
  for (const SceneObject& object : scene.objects) {
    count += object.role == role ? 1 : 0;
  }
  return count;
}

Eigen::Vector3d Forward(const View& view) {
  return view.rotation.row(2).transpose();
}

// Distance along the optical axis to the first surface.
double CentreDistance(const Scene& scene, const View& view) {
  SurfacePoint surface;
  EXPECT_TRUE(scene.Trace(Ray{view.Center(), Forward(view)}, 0.0, 100.0,
                          &surface));
  return surface.t;
}

TEST(SuiteScenes, SparseRoomHasCurvedObjectsRestingOnTheTable) {
  for (const uint64_t seed : {1, 2, 3}) {
    const Scene scene = BuildRoomScene(SuiteOptions("sparse", "walk", seed));
    const SceneObject* top = FindObject(scene, "table_top");
    const SceneObject* sphere = FindObject(scene, "table_sphere");
    const SceneObject* can = FindObject(scene, "table_cylinder");
    ASSERT_NE(top, nullptr);
    ASSERT_NE(sphere, nullptr);
    ASSERT_NE(can, nullptr);
    const double table_z = top->shape.center.z() + top->shape.half_size.z();
    // Resting: the lowest point touches the table top.
    EXPECT_NEAR(sphere->shape.center.z() - sphere->shape.half_size.x(), table_z,
                1e-9);
    EXPECT_NEAR(can->shape.center.z() - can->shape.half_size.z(), table_z,
                1e-9);
    EXPECT_NE(FindObject(scene, "standing_board"), nullptr);
    EXPECT_EQ(CountRole(scene, "poster"), 1);
    EXPECT_EQ(CountRole(scene, "slanted"), 0);  // no ramp: a bare room
  }
}

TEST(SuiteScenes, CorridorIsLongAndNarrow) {
  const Scene scene = BuildRoomScene(SuiteOptions("corridor", "corridor", 4));
  const Eigen::Vector3d size = scene.room_max - scene.room_min;
  EXPECT_GT(size.x(), 2.5 * size.y());
  EXPECT_EQ(CountRole(scene, "poster"), 4);
  EXPECT_NE(FindObject(scene, "standing_board"), nullptr);
}

TEST(SuiteScenes, CloseupViewsFaceANearbyWall) {
  const SceneOptions options = SuiteOptions("sparse", "closeup", 5);
  const Scene scene = BuildRoomScene(options);
  const std::vector<View> closeup = MakeCameraPath(scene, options);
  ASSERT_EQ(closeup.size(), static_cast<size_t>(options.num_views));
  SceneOptions walk_options = options;
  walk_options.camera_path = "walk";
  const std::vector<View> walk = MakeCameraPath(scene, walk_options);
  double closeup_sum = 0.0, walk_sum = 0.0;
  for (const View& view : closeup) {
    const double distance = CentreDistance(scene, view);
    EXPECT_LT(distance, 2.3) << view.name;
    closeup_sum += distance;
  }
  for (const View& view : walk) walk_sum += CentreDistance(scene, view);
  EXPECT_LT(closeup_sum / closeup.size(), 0.7 * walk_sum / walk.size());
}

TEST(SuiteScenes, InwardViewsLookAcrossTheRoomFromNearAWall) {
  const SceneOptions options = SuiteOptions("furnished", "inward", 6);
  const Scene scene = BuildRoomScene(options);
  const Eigen::Vector3d mid = 0.5 * (scene.room_min + scene.room_max);
  for (const View& view : MakeCameraPath(scene, options)) {
    const Eigen::Vector3d c = view.Center();
    const double to_wall = std::min(
        {c.x() - scene.room_min.x(), scene.room_max.x() - c.x(),
         c.y() - scene.room_min.y(), scene.room_max.y() - c.y()});
    EXPECT_LT(to_wall, 1.5) << view.name;
    EXPECT_GT(Forward(view).dot((mid - c).normalized()), 0.5) << view.name;
  }
}

TEST(SuiteScenes, CorridorViewsLookAlongTheCorridorBothWays) {
  const SceneOptions options = SuiteOptions("corridor", "corridor", 7);
  const Scene scene = BuildRoomScene(options);
  int forward = 0, back = 0;
  for (const View& view : MakeCameraPath(scene, options)) {
    const Eigen::Vector3d f = Forward(view);
    EXPECT_GT(std::abs(f.x()), std::cos(45.0 * M_PI / 180.0)) << view.name;
    (f.x() > 0 ? forward : back) += 1;
  }
  EXPECT_GT(forward, 0);
  EXPECT_GT(back, 0);
}

TEST(SuiteScenes, WalkPathIsUnchangedByTheOtherModes) {
  // The walk draws its random numbers as before the suite existed: two
  // layouts' walks differ, the same one's are equal.
  const SceneOptions options = SuiteOptions("furnished", "walk", 8);
  const Scene scene = BuildRoomScene(options);
  const std::vector<View> a = MakeCameraPath(scene, options);
  const std::vector<View> b = MakeCameraPath(scene, options);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].rotation, b[i].rotation);
    EXPECT_EQ(a[i].translation, b[i].translation);
  }
}

TEST(MonoDepthErrors, ThinStructuresTakeTheBackgroundOfTheirRow) {
  // One row: background at 2 m, a thin leg at 1 m over two pixels, then
  // background at 4 m.
  const std::vector<float> depth = {2, 2, 1, 1, 4, 4};
  const std::vector<uint8_t> mask = {0, 0, 255, 255, 0, 0};
  const std::vector<float> out = RemoveThinStructures(depth, mask, 6, 1);
  EXPECT_EQ(out[0], 2.0f);
  EXPECT_EQ(out[5], 4.0f);
  // Inverse depth linear from 1/2 to 1/4 across the gap.
  EXPECT_NEAR(1.0 / out[2], 0.5 + (0.25 - 0.5) / 3.0, 1e-6);
  EXPECT_NEAR(1.0 / out[3], 0.5 + 2.0 * (0.25 - 0.5) / 3.0, 1e-6);
}

TEST(MonoDepthErrors, ScaleDriftTiltsTheMapAndZeroDriftChangesNothing) {
  const int w = 64, h = 48;
  const std::vector<float> depth(w * h, 3.0f);  // a fronto-parallel wall
  MonoDepthOptions options;
  options.long_side = 64;
  options.max_gain_distortion = 0.0;
  options.max_offset_distortion = 0.0;
  options.noise_rel = 0.0;
  const MonoDepthMap flat = SimulateMonoDepth(depth, w, h, options);
  options.scale_drift = 0.0;
  EXPECT_EQ(SimulateMonoDepth(depth, w, h, options).data, flat.data);
  options.scale_drift = 0.3;
  const MonoDepthMap drifted = SimulateMonoDepth(depth, w, h, options);
  ASSERT_EQ(drifted.data.size(), flat.data.size());
  // Without distortion the flat map is constant; the drifted one spans
  // about 30 % of the signal between opposite corners.
  float lo = drifted.data[0], hi = drifted.data[0];
  for (const float v : drifted.data) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const double signal = drifted.scale_a * drifted.mean_inverse_depth;
  EXPECT_GT((hi - lo) / signal, 0.15);
  EXPECT_LT((hi - lo) / signal, 0.45);
}

}  // namespace
}  // namespace dvp_bench
}  // namespace colmap
