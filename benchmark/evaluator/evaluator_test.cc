// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// End to end: a two-view scene written to disk the way dvp_make_scene and
// patch_match_stereo write theirs, evaluated through Evaluate() and
// ComposeSideBySide().

#include "compose.h"
#include "evaluation.h"
#include "point_cloud.h"
#include "test_scene.h"
#include "workspace_paths.h"

#include "colmap/mvs/dvp/util/test_support.h"
#include "colmap/scene/reconstruction.h"
#include "colmap/sensor/bitmap.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_eval {
namespace {

using namespace testing_scene;
namespace fs = std::filesystem;

const std::vector<std::pair<std::string, double>> kViews = {
    {"view_000.png", 0.0}, {"view_001.png", 0.2}};

void WriteSparse(const std::string& path) {
  Reconstruction reconstruction;
  reconstruction.AddCamera(MakeCamera());
  image_t image_id = 1;
  for (const auto& [name, x] : kViews) {
    Image image;
    image.SetImageId(image_id);
    image.SetCameraId(1);
    image.SetName(name);
    image.CamFromWorld() = CamFromWorldAt(x);
    reconstruction.AddImage(image);
    reconstruction.RegisterImage(image_id);
    ++image_id;
  }
  fs::create_directories(path);
  reconstruction.Write(path);
}

// The GT surface: the plane z = 2 over x in [-1, 1), y in [-0.7, 0.7),
// textureless where x < 0.
std::vector<Eigen::Vector3f> GtPoints() {
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 200; ++i) {
    for (int j = 0; j < 140; ++j) {
      points.emplace_back(-1.0f + 0.01f * i + 0.0025f,
                          -0.7f + 0.01f * j + 0.0025f, kPlaneZ);
    }
  }
  return points;
}

void WriteMap(const FloatMap& map, const std::string& path) {
  fs::create_directories(fs::path(path).parent_path());
  map.Write(path);
}

void WriteScene(const std::string& scene) {
  WriteSparse(JoinPaths(scene, "sparse"));
  for (const auto& [name, x] : kViews) {
    WriteMap(PlaneDepth(), GtDepthPath(scene, name));
    Bitmap mask;
    mask.Allocate(kWidth, kHeight, /*as_rgb=*/false);
    for (int row = 0; row < kHeight; ++row) {
      for (int col = 0; col < kWidth; ++col) {
        const double world_x = (col - kWidth / 2) / (kFocal / kPlaneZ) + x;
        mask.SetPixel(col, row, BitmapColor<uint8_t>(world_x < 0 ? 255 : 0));
      }
    }
    fs::create_directories(fs::path(GtTexturelessPath(scene, name)).parent_path());
    ASSERT_TRUE(mask.Write(GtTexturelessPath(scene, name)));
  }
  PointCloud gt;
  gt.points = GtPoints();
  WritePly(GtPointsPath(scene), gt);
}

// A method's workspace: depth maps for `views` and a fused cloud of the GT
// points that pass `keep`.
template <typename Keep>
void WriteWorkspace(const std::string& workspace,
                    const std::vector<std::string>& views,
                    const Keep& keep) {
  WriteSparse(JoinPaths(workspace, "sparse"));
  for (const std::string& name : views) {
    WriteMap(PlaneDepth(), EstimatedDepthPath(workspace, name, "geometric"));
  }
  PointCloud fused;
  for (const Eigen::Vector3f& point : GtPoints()) {
    if (keep(point)) fused.points.push_back(point);
  }
  WritePly(JoinPaths(workspace, "fused.ply"), fused);
}

class EvaluatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: ctest runs the tests of this file in parallel.
    root_ = mvs::dvp::testing::NewTestDir(
                std::string("evaluator_") +
                ::testing::UnitTest::GetInstance()->current_test_info()->name())
                .string();
    scene_ = JoinPaths(root_, "scene");
    WriteScene(scene_);
  }

  EvaluationOptions Options(const std::string& workspace) const {
    EvaluationOptions options;
    options.scene_path = scene_;
    options.workspace_path = workspace;
    options.num_threads = 2;
    return options;
  }

  std::string root_;
  std::string scene_;
};

TEST_F(EvaluatorTest, GroundTruthAgainstItselfScoresFull) {
  const std::string workspace = JoinPaths(root_, "exact");
  WriteWorkspace(workspace, {"view_000.png", "view_001.png"},
                 [](const Eigen::Vector3f&) { return true; });
  EvaluationOptions options = Options(workspace);
  options.preview_dir = JoinPaths(root_, "previews");
  const EvaluationReport report = Evaluate(options);

  ASSERT_TRUE(report.has_gt);
  ASSERT_TRUE(report.cloud.has_value());
  EXPECT_EQ(report.num_fused_points, 200u * 140u);
  const CloudMetrics& cloud = *report.cloud;
  for (size_t t = 0; t < cloud.tolerances.size(); ++t) {
    EXPECT_DOUBLE_EQ(cloud.f1[t], 100.0);
    EXPECT_DOUBLE_EQ(cloud.textureless_completeness[t], 100.0);
  }
  // About the x < 0 half is textureless (less a column lost to rounding).
  EXPECT_NEAR(static_cast<double>(cloud.num_textureless_gt_points) /
                  cloud.num_gt_points,
              0.49, 0.02);
  EXPECT_EQ(report.num_depth_maps_found, 2u);
  EXPECT_DOUBLE_EQ(report.depth_mean.completeness[0], 100.0);
  EXPECT_DOUBLE_EQ(report.depth_mean.textureless_completeness[0], 100.0);
  EXPECT_NEAR(report.consistency_mean.agreement, 100.0 * 59 / 64, 1e-9);
  EXPECT_EQ(report.previews_written.size(), 4u);
  for (const std::string& path : report.previews_written) {
    EXPECT_TRUE(fs::exists(path)) << path;
  }

  const std::string json = ReportToJson(report, options).Dump();
  for (const char* key :
       {"\"mode\": \"gt\"", "\"headline\"", "\"textureless_completeness\"",
        "\"depth_maps\"", "\"consistency\"", "\"num_fused_points\": 28000"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  EXPECT_NE(ReportSummary(report, options).find("100.00"), std::string::npos);
}

TEST_F(EvaluatorTest, TexturedHalfOnly) {
  const std::string workspace = JoinPaths(root_, "half");
  WriteWorkspace(workspace, {"view_000.png"},
                 [](const Eigen::Vector3f& p) { return p.x() >= 0.0f; });
  const EvaluationReport report = Evaluate(Options(workspace));
  const CloudMetrics& cloud = *report.cloud;
  const int h = cloud.ToleranceIndex(0.02);
  EXPECT_DOUBLE_EQ(cloud.accuracy[h], 100.0);
  EXPECT_NEAR(cloud.completeness[h], 51.0, 1.5);
  EXPECT_LT(cloud.textureless_completeness[h], 1.0);
  EXPECT_EQ(report.num_depth_maps_found, 1u);
  EXPECT_DOUBLE_EQ(report.depth_mean.completeness[0], 50.0);
  EXPECT_FALSE(report.depth_views[1].has_estimate);
}

TEST_F(EvaluatorTest, MissingFusedCloud) {
  const std::string workspace = JoinPaths(root_, "no_fusion");
  WriteWorkspace(workspace, {"view_000.png", "view_001.png"},
                 [](const Eigen::Vector3f&) { return true; });
  fs::remove(JoinPaths(workspace, "fused.ply"));
  const EvaluationReport report = Evaluate(Options(workspace));
  EXPECT_FALSE(report.fused_found);
  for (const double f1 : report.cloud->f1) EXPECT_DOUBLE_EQ(f1, 0.0);
  // The depth maps are still scored.
  EXPECT_DOUBLE_EQ(report.depth_mean.completeness[0], 100.0);

  EvaluationOptions explicit_path = Options(workspace);
  explicit_path.fused_path = JoinPaths(workspace, "fused.ply");
  EXPECT_THROW(Evaluate(explicit_path), std::exception);
}

TEST_F(EvaluatorTest, RealSceneMode) {
  const std::string workspace = JoinPaths(root_, "real");
  WriteWorkspace(workspace, {"view_000.png", "view_001.png"},
                 [](const Eigen::Vector3f&) { return true; });
  EvaluationOptions options = Options(workspace);
  options.scene_path = workspace;  // no gt/ here
  const EvaluationReport report = Evaluate(options);
  EXPECT_FALSE(report.has_gt);
  EXPECT_FALSE(report.cloud.has_value());
  EXPECT_EQ(report.num_fused_points, 28000u);
  EXPECT_DOUBLE_EQ(report.consistency_mean.coverage, 100.0);
  EXPECT_NEAR(report.consistency_mean.agreement, 100.0 * 59 / 64, 1e-9);
  const std::string json = ReportToJson(report, options).Dump();
  EXPECT_NE(json.find("\"mode\": \"real\""), std::string::npos);
  EXPECT_NE(json.find("\"cloud\": null"), std::string::npos);
}

TEST_F(EvaluatorTest, PhotometricMapsAreSeparate) {
  const std::string workspace = JoinPaths(root_, "geometric_only");
  WriteWorkspace(workspace, {"view_000.png", "view_001.png"},
                 [](const Eigen::Vector3f&) { return true; });
  EvaluationOptions options = Options(workspace);
  options.input_type = "photometric";
  const EvaluationReport report = Evaluate(options);
  EXPECT_EQ(report.num_depth_maps_found, 0u);
  EXPECT_DOUBLE_EQ(report.depth_mean.completeness[0], 0.0);
}

TEST_F(EvaluatorTest, ComposesMethodsSideBySide) {
  const std::string a = JoinPaths(root_, "a");
  const std::string b = JoinPaths(root_, "b");
  WriteWorkspace(a, {"view_000.png", "view_001.png"},
                 [](const Eigen::Vector3f&) { return true; });
  WriteWorkspace(b, {"view_000.png"},
                 [](const Eigen::Vector3f&) { return true; });
  ComposeOptions options;
  options.scene_path = scene_;
  options.methods = {{"a", a, ""}, {"b", b, "geometric"}};
  options.output_path = JoinPaths(root_, "sheet", "side_by_side.png");
  options.tile_width = 32;
  const std::vector<std::string> views = ComposeSideBySide(options);
  EXPECT_EQ(views, (std::vector<std::string>{"view_000.png", "view_001.png"}));
  Bitmap sheet;
  ASSERT_TRUE(sheet.Read(options.output_path));
  // 3 columns of 32 (GT, a, b) and 4 rows of 24 (depth and error per view).
  EXPECT_EQ(sheet.Width(), 4 + 3 * (32 + 4));
  EXPECT_EQ(sheet.Height(), 4 + 4 * (24 + 4));
  options.views = {"no_such_view.png"};
  EXPECT_THROW(ComposeSideBySide(options), std::exception);
}

// A method's map cut short (a full disk, a killed writer) is named, not
// evaluated on what COLMAP's Mat::Read would make of it.
TEST_F(EvaluatorTest, ATruncatedOrPaddedMapIsNamed) {
  const std::string path = EstimatedDepthPath(JoinPaths(root_, "ws"), "view.png", "geometric");
  WriteMap(PlaneDepth(), path);
  ASSERT_TRUE(ReadFloatMapIfExists(path).has_value());
  fs::resize_file(path, fs::file_size(path) - 4);
  mvs::dvp::testing::ExpectThrowNaming([&] { ReadFloatMapIfExists(path); }, path);
  fs::resize_file(path, fs::file_size(path) + 8);
  mvs::dvp::testing::ExpectThrowNaming([&] { ReadFloatMapIfExists(path); },
                                       "truncated or padded");
}

}  // namespace
}  // namespace dvp_eval
}  // namespace colmap
