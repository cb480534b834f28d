// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/test_workspace.h"

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/test_scene.h"
#include "colmap/mvs/dvp/stereo/problem_order.h"
#include "colmap/mvs/dvp/util/test_support.h"
#include "colmap/sensor/bitmap.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace testing {

namespace fs = std::filesystem;

void WriteThreeViewWorkspace(const fs::path& root, Reconstruction* model) {
  fs::create_directories(root / "images");
  fs::create_directories(root / "sparse");
  fs::create_directories(root / "stereo");
  const Intrinsics K = TestIntrinsics(kViewWidth, kViewHeight);
  TexturedPlane plane;  // z = 2 in the first camera's frame
  Reconstruction rec;
  Camera camera = Camera::CreateFromModelName(1, "PINHOLE", K.fx, kViewWidth, kViewHeight);
  camera.params = {K.fx, K.fy, K.cx, K.cy};
  rec.AddCamera(camera);
  std::ofstream cfg(root / "stereo" / "patch-match.cfg");
  for (int i = 0; i < 3; ++i) {
    const Rigid cam = TranslatedCamera(MakeVec3(kViewCameraX[i], 0, 0));
    const HostImage img = RenderPlane(plane, K, cam, kViewWidth, kViewHeight);
    Bitmap bitmap;
    bitmap.Allocate(kViewWidth, kViewHeight, /*as_rgb=*/false);
    for (int y = 0; y < kViewHeight; ++y)
      for (int x = 0; x < kViewWidth; ++x) {
        const float v = 255.0f * img.data[y * kViewWidth + x];
        bitmap.SetPixel(x, y, BitmapColor<uint8_t>(static_cast<uint8_t>(std::lround(v))));
      }
    const std::string name = "view" + std::to_string(i) + ".png";
    ASSERT_TRUE(bitmap.Write((root / "images" / name).string()));
    colmap::Image image;  // the sparse model's, not mvs::Image
    image.SetImageId(i + 1);
    image.SetCameraId(1);
    image.SetName(name);
    image.CamFromWorld().translation = Eigen::Vector3d(cam.t.x, cam.t.y, cam.t.z);
    rec.AddImage(image);
    rec.RegisterImage(i + 1);
    cfg << name << "\n__all__\n";
  }
  *model = rec;
  WriteSparseModel(rec, 2.0, root);
}

fs::path NewThreeViewWorkspace(Reconstruction* model) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path root = NewTestDir(std::string(test->test_suite_name()) + "_" + test->name());
  Reconstruction written;
  WriteThreeViewWorkspace(root, model != nullptr ? model : &written);
  return root;
}

void WriteSparseModel(const Reconstruction& model, double points_z, const fs::path& root) {
  Reconstruction rec = model;
  const Intrinsics K = TestIntrinsics(kViewWidth, kViewHeight);
  std::vector<std::vector<Eigen::Vector2d>> points2D(3);
  std::vector<Eigen::Vector3d> xyz;
  for (float px : {-0.3f, 0.0f, 0.3f}) {
    for (float py : {-0.2f, 0.2f}) xyz.emplace_back(px, py, points_z);
  }
  for (int i = 0; i < 3; ++i) {
    for (const auto& X : xyz) {
      points2D[i].emplace_back(K.fx * (X.x() - kViewCameraX[i]) / X.z() + K.cx,
                               K.fy * X.y() / X.z() + K.cy);
    }
    rec.Image(i + 1).SetPoints2D(points2D[i]);
  }
  for (size_t k = 0; k < xyz.size(); ++k) {
    Track track;
    for (int i = 0; i < 3; ++i) track.AddElement(i + 1, k);
    rec.AddPoint3D(xyz[k], track);
  }
  rec.WriteBinary((root / "sparse").string());
}

TestRunParts::TestRunParts(const fs::path& root, const DvpPatchMatchOptions& options)
    : workspace(std::make_unique<DvpWorkspace>(root.string(), "COLMAP", "", options.prior_path,
                                               options.max_image_size, options.Selection())) {
  run.settings = ResolveRunSettings(options, workspace->HasPriors());
  run.problems = workspace->ReadProblems(/*min_triangulation_angle_deg=*/1.0);
  run.order = CacheFriendlyOrder(run.problems);
  run.images = ImagesOf(run.problems);
  run.num_scales = options.num_scales;
  run.schedule = MakeSchedule(run.num_scales, options.geom_consistency, options.num_geom_passes);
  run.output_type = options.geom_consistency ? MapType::kGeometric : MapType::kPhotometric;
  views.resize(workspace->GetModel().NumImages());
  for (int idx : run.images) views[idx] = ReadViewGeometry(*workspace, idx, run.num_scales);
  resume = std::make_unique<ResumeState>(*workspace, run, options);
}

void TestRunParts::SaveState(size_t problem_idx, int pass, float depth, int width,
                             int height) const {
  const HostImage& size = RefView(problem_idx).scales[run.schedule[pass].scale].gray;
  if (width == 0) width = size.width;
  if (height == 0) height = size.height;
  Plane plane;
  plane.depth = depth;
  plane.n = MakeVec3(0, 0, -1);
  resume->Checkpoints().Save(RefView(problem_idx).name, pass, width, height,
                             std::vector<Plane>(static_cast<size_t>(width) * height, plane));
}

bool TestRunParts::HasState(size_t problem_idx, int pass) const {
  return fs::exists(resume->Checkpoints().StatePath(RefView(problem_idx).name, pass));
}

void WriteConstantMaps(const DvpWorkspace& workspace, int image_idx, MapType type, float depth) {
  const Image& image = workspace.GetModel().GetImage(image_idx);
  const int width = static_cast<int>(image.GetWidth()), height = static_cast<int>(image.GetHeight());
  const size_t n = static_cast<size_t>(width) * height;
  workspace.WriteMaps(image_idx, type, width, height, std::vector<float>(n, depth),
                      std::vector<Vec3>(n, MakeVec3(0, 0, -1)));
}

}  // namespace testing
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
