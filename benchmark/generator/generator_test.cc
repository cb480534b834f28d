// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// End-to-end checks of dvp_make_scene on the tiny preset: the files are
// read back with COLMAP's own readers and compared with the analytic scene.
#include "benchmark/generator/room_layout.h"
#include "benchmark/generator/scene_generator.h"
#include "benchmark/generator/workspace_io.h"
#include "colmap/mvs/dvp/util/npy_file.h"
#include "colmap/mvs/dvp/util/test_support.h"
#include "colmap/mvs/mat.h"
#include "colmap/scene/reconstruction.h"
#include "colmap/sensor/bitmap.h"
#include "colmap/util/ply.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_bench {
namespace {

namespace fs = std::filesystem;

constexpr uint64_t kSeed = 3;

std::string TempDir(const std::string& name) {
  return mvs::dvp::testing::NewTestDir("generator_" + name).string();
}

SceneOptions TinyOptions(const uint64_t seed, const std::string& dir) {
  SceneOptions options;
  options.preset = "tiny";
  options.seed = seed;
  options.output_path = dir;
  options.num_threads = 2;
  return options;
}

std::string ReadAll(const std::string& path) {
  return mvs::dvp::testing::FileBytes(path);
}

// Relative path -> contents of every file below `root`.
std::map<std::string, std::string> ReadTree(const std::string& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) {
      files[fs::relative(entry.path(), root).string()] =
          ReadAll(entry.path().string());
    }
  }
  return files;
}

struct ImageFrame {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
};

ImageFrame FrameOf(const Image& image) {
  return {image.CamFromWorld().rotation.toRotationMatrix(),
          image.CamFromWorld().translation};
}

// Number after `"key": ` following `anchor` in a JSON text.
double JsonNumberAfter(const std::string& json,
                       const std::string& anchor,
                       const std::string& key) {
  const size_t start = json.find(anchor);
  EXPECT_NE(start, std::string::npos) << anchor;
  const size_t at = json.find("\"" + key + "\": ", start);
  EXPECT_NE(at, std::string::npos) << key;
  return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

class TinyScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(TempDir("a"));
    options_ = new SceneOptions(TinyOptions(kSeed, *dir_));
    summary_ = new GenerationSummary(GenerateScene(*options_));
    sparse_ = new Reconstruction();
    sparse_->ReadBinary(*dir_ + "/sparse");
    scene_ = new Scene(BuildRoomScene(options_->Resolved()));
  }

  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete scene_;
    delete sparse_;
    delete summary_;
    delete options_;
    delete dir_;
  }

  static std::vector<image_t> ImageIds() {
    std::vector<image_t> ids;
    for (const auto& [id, image] : sparse_->Images()) {
      ids.push_back(id);
    }
    std::sort(ids.begin(), ids.end());
    return ids;
  }

  // The ground-truth map gt/<kind>/<image>.bin.
  static mvs::Mat<float> ReadGt(const std::string& kind, const std::string& image_name) {
    mvs::Mat<float> mat;
    mat.Read(*dir_ + "/gt/" + kind + "/" + image_name + ".bin");
    return mat;
  }

  static std::string* dir_;
  static SceneOptions* options_;
  static GenerationSummary* summary_;
  static Reconstruction* sparse_;
  static Scene* scene_;
};

std::string* TinyScene::dir_ = nullptr;
SceneOptions* TinyScene::options_ = nullptr;
GenerationSummary* TinyScene::summary_ = nullptr;
Reconstruction* TinyScene::sparse_ = nullptr;
Scene* TinyScene::scene_ = nullptr;

TEST_F(TinyScene, WritesAColmapDenseWorkspace) {
  const int num_views = options_->Resolved().num_views;
  ASSERT_EQ(sparse_->NumRegImages(), static_cast<size_t>(num_views));
  ASSERT_EQ(sparse_->NumCameras(), 1u);
  const Camera& camera = sparse_->Camera(1);
  EXPECT_EQ(camera.ModelName(), "PINHOLE");
  EXPECT_EQ(camera.width, 200u);
  EXPECT_EQ(camera.height, 150u);

  std::string expected_patch_match;
  std::string expected_fusion;
  for (const image_t id : ImageIds()) {
    const std::string& name = sparse_->Image(id).Name();
    EXPECT_TRUE(fs::is_regular_file(*dir_ + "/images/" + name)) << name;
    for (const char* gt : {"depth_maps", "normal_maps", "segments"}) {
      EXPECT_TRUE(fs::is_regular_file(*dir_ + "/gt/" + gt + "/" + name +
                                      ".bin"))
          << gt << " " << name;
    }
    EXPECT_TRUE(fs::is_regular_file(*dir_ + "/gt/textureless/" + name + ".png"));
    expected_patch_match += name + "\n__auto__, " +
                            std::to_string(std::min(20, num_views - 1)) + "\n";
    expected_fusion += name + "\n";
  }
  EXPECT_EQ(ReadAll(*dir_ + "/stereo/patch-match.cfg"), expected_patch_match);
  EXPECT_EQ(ReadAll(*dir_ + "/stereo/fusion.cfg"), expected_fusion);
  for (const char* dir : {"depth_maps", "normal_maps", "consistency_graphs"}) {
    const std::string path = *dir_ + "/stereo/" + dir;
    ASSERT_TRUE(fs::is_directory(path)) << path;
    EXPECT_TRUE(fs::is_empty(path)) << path;
  }
  EXPECT_TRUE(fs::is_regular_file(*dir_ + "/gt/scene.json"));
  for (const auto& entry : fs::recursive_directory_iterator(*dir_)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos)
        << entry.path();
  }
}

// (1) Back-projecting the GT depth lands on the analytic surface that the
// segment map names, and the GT normal is that surface's normal.
TEST_F(TinyScene, GtDepthAndNormalsMatchTheAnalyticSurfaces) {
  const Camera& camera = sparse_->Camera(1);
  const double fx = camera.FocalLengthX(), fy = camera.FocalLengthY();
  const double cx = camera.PrincipalPointX(), cy = camera.PrincipalPointY();
  size_t num_checked = 0;
  for (const image_t id : ImageIds()) {
    const Image& image = sparse_->Image(id);
    const ImageFrame frame = FrameOf(image);
    const mvs::Mat<float> depth = ReadGt("depth_maps", image.Name());
    const mvs::Mat<float> normals = ReadGt("normal_maps", image.Name());
    const mvs::Mat<float> segments = ReadGt("segments", image.Name());
    ASSERT_EQ(depth.GetWidth(), camera.width);
    ASSERT_EQ(depth.GetHeight(), camera.height);
    ASSERT_EQ(depth.GetDepth(), 1u);
    ASSERT_EQ(normals.GetDepth(), 3u);
    ASSERT_EQ(segments.GetDepth(), 1u);
    for (size_t row = 0; row < camera.height; ++row) {
      for (size_t col = 0; col < camera.width; ++col) {
        const double z = depth.Get(row, col);
        // A closed room: every ray meets a surface.
        ASSERT_GT(z, 0.1) << image.Name() << " " << row << " " << col;
        const Eigen::Vector3d p_cam(z * (col + 0.5 - cx) / fx,
                                    z * (row + 0.5 - cy) / fy, z);
        const Eigen::Vector3d p =
            frame.rotation.transpose() * (p_cam - frame.translation);
        int face = -1;
        const SceneObject& object = scene_->ObjectOfSegment(
            static_cast<int>(segments.Get(row, col)), &face);
        ASSERT_LT(DistanceToFace(object.shape, face, p), 1e-4)
            << image.Name() << " (" << col << ", " << row << ") on "
            << object.name << " face " << face;

        const Eigen::Vector3d n_cam(normals.Get(row, col, 0),
                                    normals.Get(row, col, 1),
                                    normals.Get(row, col, 2));
        ASSERT_NEAR(n_cam.norm(), 1.0, 1e-5);
        ASSERT_LT(n_cam.dot(p_cam), 0.0) << "normal faces away";
        Eigen::Vector3d expected = FaceNormal(object.shape, face, p);
        const Eigen::Vector3d center =
            -frame.rotation.transpose() * frame.translation;
        if (object.shape.type == ShapeType::kQuad &&
            expected.dot(center - p) < 0.0) {
          expected = -expected;
        }
        ASSERT_GT((frame.rotation.transpose() * n_cam).dot(expected),
                  1.0 - 1e-5)
            << image.Name() << " (" << col << ", " << row << ") on "
            << object.name;
        ++num_checked;
      }
    }
  }
  EXPECT_EQ(num_checked, sparse_->NumRegImages() * 200 * 150);
}

// (2) Tracks: exact reprojection, visible where observed, enough per image.
TEST_F(TinyScene, SparseTracksReprojectAndAreVisible) {
  const Camera& camera = sparse_->Camera(1);
  std::map<image_t, mvs::Mat<float>> depths;
  for (const image_t id : ImageIds()) {
    depths[id] = ReadGt("depth_maps", sparse_->Image(id).Name());
  }
  size_t num_observations = 0;
  size_t num_depth_agree = 0;
  for (const auto& [point3D_id, point3D] : sparse_->Points3D()) {
    ASSERT_GE(point3D.track.Length(), 3u);
    for (const TrackElement& el : point3D.track.Elements()) {
      const Image& image = sparse_->Image(el.image_id);
      const Point2D& point2D = image.Point2D(el.point2D_idx);
      ASSERT_EQ(point2D.point3D_id, point3D_id);
      const Eigen::Vector3d p_cam = image.CamFromWorld() * point3D.xyz;
      ASSERT_GT(p_cam.z(), 0.0);
      const Eigen::Vector2d projected = camera.ImgFromCam(p_cam.hnormalized());
      ASSERT_LT((projected - point2D.xy).norm(), 0.5)
          << "point " << point3D_id << " in " << image.Name();
      const int col = static_cast<int>(point2D.xy.x());
      const int row = static_cast<int>(point2D.xy.y());
      ASSERT_TRUE(col >= 0 && row >= 0 && col < static_cast<int>(camera.width) &&
                  row < static_cast<int>(camera.height));
      const double gt = depths[el.image_id].Get(row, col);
      if (std::abs(gt - p_cam.z()) < 0.02 * p_cam.z()) {
        ++num_depth_agree;
      }
      ++num_observations;
    }
  }
  ASSERT_GT(num_observations, 0u);
  // Only observations at depth edges may see another surface in their pixel.
  EXPECT_GT(num_depth_agree, 0.95 * num_observations);

  for (const image_t id : ImageIds()) {
    EXPECT_GE(sparse_->Image(id).NumPoints3D(), 30u)
        << sparse_->Image(id).Name();
  }
  EXPECT_EQ(summary_->num_points3D, sparse_->NumPoints3D());
}

// The walls are textureless in the image, the furniture is not.
TEST_F(TinyScene, TexturelessMaskCoversTheRoomSurfacesAndTheyAreFlat) {
  double flat_gradient = 0.0, textured_gradient = 0.0;
  size_t flat_count = 0, textured_count = 0;
  for (const image_t id : ImageIds()) {
    const std::string& name = sparse_->Image(id).Name();
    Bitmap mask, rgb;
    ASSERT_TRUE(mask.Read(*dir_ + "/gt/textureless/" + name + ".png", false));
    ASSERT_TRUE(rgb.Read(*dir_ + "/images/" + name, true));
    const mvs::Mat<float> segments = ReadGt("segments", name);
    size_t num_textureless = 0;
    for (int row = 0; row < mask.Height(); ++row) {
      for (int col = 0; col < mask.Width(); ++col) {
        BitmapColor<uint8_t> m;
        mask.GetPixel(col, row, &m);
        int face = -1;
        const SceneObject& object = scene_->ObjectOfSegment(
            static_cast<int>(segments.Get(row, col)), &face);
        ASSERT_EQ(m.r == 255, object.role == "room") << name;
        ASSERT_TRUE(m.r == 0 || m.r == 255);
        num_textureless += m.r == 255;
        if (col + 1 < mask.Width() &&
            segments.Get(row, col) == segments.Get(row, col + 1)) {
          BitmapColor<uint8_t> a, b;
          rgb.GetPixel(col, row, &a);
          rgb.GetPixel(col + 1, row, &b);
          const double g = std::abs((a.r + a.g + a.b) - (b.r + b.g + b.b)) / 3.0;
          if (m.r == 255) {
            flat_gradient += g;
            ++flat_count;
          } else {
            textured_gradient += g;
            ++textured_count;
          }
        }
      }
    }
    const double fraction =
        static_cast<double>(num_textureless) / (mask.Width() * mask.Height());
    EXPECT_GT(fraction, 0.2) << name;
    EXPECT_LT(fraction, 0.97) << name;
  }
  ASSERT_GT(flat_count, 0u);
  ASSERT_GT(textured_count, 0u);
  flat_gradient /= flat_count;
  textured_gradient /= textured_count;
  // Sensor noise (sigma 1.5) alone gives about 1 grey level.
  EXPECT_LT(flat_gradient, 2.0);
  EXPECT_GT(textured_gradient, 4.0 * flat_gradient);
}

// Cast shadows on the plain surfaces: intensity edges that are no depth edges.
TEST_F(TinyScene, ShadowsDarkenPartsOfTheTexturelessSurfaces) {
  const Camera& camera = sparse_->Camera(1);
  double lit_sum = 0.0, shadow_sum = 0.0;
  size_t lit = 0, shadowed = 0;
  for (const image_t id : ImageIds()) {
    const Image& image = sparse_->Image(id);
    const ImageFrame frame = FrameOf(image);
    const mvs::Mat<float> depth = ReadGt("depth_maps", image.Name());
    const mvs::Mat<float> normals = ReadGt("normal_maps", image.Name());
    Bitmap mask, rgb;
    ASSERT_TRUE(mask.Read(*dir_ + "/gt/textureless/" + image.Name() + ".png",
                          false));
    ASSERT_TRUE(rgb.Read(*dir_ + "/images/" + image.Name(), true));
    for (size_t row = 0; row < camera.height; row += 2) {
      for (size_t col = 0; col < camera.width; col += 2) {
        BitmapColor<uint8_t> m, c;
        mask.GetPixel(col, row, &m);
        if (m.r != 255) {
          continue;
        }
        const double z = depth.Get(row, col);
        const Eigen::Vector3d p_cam(
            z * (col + 0.5 - camera.PrincipalPointX()) / camera.FocalLengthX(),
            z * (row + 0.5 - camera.PrincipalPointY()) / camera.FocalLengthY(),
            z);
        const Eigen::Vector3d n_cam(normals.Get(row, col, 0),
                                    normals.Get(row, col, 1),
                                    normals.Get(row, col, 2));
        const Eigen::Vector3d p =
            frame.rotation.transpose() * (p_cam - frame.translation);
        const Eigen::Vector3d n = frame.rotation.transpose() * n_cam;
        if (n.dot(scene_->light.position - p) <= 0.0) {
          continue;
        }
        rgb.GetPixel(col, row, &c);
        const double grey = (c.r + c.g + c.b) / 3.0;
        if (scene_->Blocked(p + 1e-6 * n, scene_->light.position)) {
          shadow_sum += grey;
          ++shadowed;
        } else {
          lit_sum += grey;
          ++lit;
        }
      }
    }
  }
  ASSERT_GT(lit, 0u);
  EXPECT_GT(shadowed, 0.01 * (lit + shadowed));
  EXPECT_LT(shadow_sum / shadowed, 0.75 * lit_sum / lit);
}

// Mono depth is a smooth affine function of inverse depth, at its own size.
TEST_F(TinyScene, MonoDepthIsAffineInInverseGtDepth) {
  const Camera& camera = sparse_->Camera(1);
  const std::string json = ReadAll(*dir_ + "/gt/scene.json");
  for (const image_t id : ImageIds()) {
    const std::string& name = sparse_->Image(id).Name();
    const std::string stem = name.substr(0, name.rfind('.'));
    const std::string npy = ReadAll(*dir_ + "/mono_depth/" + stem + ".npy");
    const int w = 518;
    const int h = 389;  // 150 * 518 / 200, rounded
    const std::string header = mvs::dvp::NpyFloat32Header(h, w);
    ASSERT_EQ(npy.substr(0, header.size()), header) << stem;
    ASSERT_EQ(npy.size(), header.size() + sizeof(float) * w * h);
    const mvs::Mat<float> depth = ReadGt("depth_maps", name);

    // Least-squares fit mono = alpha / z + beta away from depth edges.
    double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    size_t n = 0;
    for (int v = 0; v < h; v += 3) {
      for (int u = 0; u < w; u += 3) {
        const int col = static_cast<int>((u + 0.5) * camera.width / w);
        const int row = static_cast<int>((v + 0.5) * camera.height / h);
        float value;
        std::memcpy(&value, &npy[header.size() + sizeof(float) * (v * w + u)],
                    sizeof(float));
        const double x = 1.0 / depth.Get(row, col);
        sx += x;
        sy += value;
        sxx += x * x;
        sxy += x * value;
        syy += static_cast<double>(value) * value;
        ++n;
      }
    }
    const double cov = sxy / n - (sx / n) * (sy / n);
    const double var_x = sxx / n - (sx / n) * (sx / n);
    const double var_y = syy / n - (sy / n) * (sy / n);
    const double alpha = cov / var_x;
    const double r2 = cov * cov / (var_x * var_y);
    EXPECT_GT(r2, 0.85) << stem;
    const double a = JsonNumberAfter(json, "mono_depth/" + stem + ".npy", "a");
    EXPECT_GT(alpha / a, 0.8) << stem;
    EXPECT_LT(alpha / a, 1.25) << stem;
  }
}

TEST_F(TinyScene, GtPointCloudLiesOnTheSurfacesOnePointPerVoxel) {
  const std::vector<PlyPoint> points = ReadPly(*dir_ + "/gt/points.ply");
  ASSERT_EQ(points.size(), summary_->num_gt_points);
  ASSERT_GT(points.size(), 10000u);
  std::set<std::tuple<int, int, int>> voxels;
  size_t duplicates = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const PlyPoint& q = points[i];
    const Eigen::Vector3d p(q.x, q.y, q.z);
    if (!voxels.emplace(static_cast<int>(std::floor(p.x() / 0.005)),
                        static_cast<int>(std::floor(p.y() / 0.005)),
                        static_cast<int>(std::floor(p.z() / 0.005)))
             .second) {
      ++duplicates;  // float rounding may move a point across a voxel face
    }
    if (i % 25 != 0) {
      continue;
    }
    ASSERT_NEAR(Eigen::Vector3d(q.nx, q.ny, q.nz).norm(), 1.0, 1e-5);
    double nearest = 1e9;
    for (const SceneObject& object : scene_->objects) {
      for (int f = 0; f < object.shape.NumFaces(); ++f) {
        nearest = std::min(nearest, DistanceToFace(object.shape, f, p));
      }
    }
    ASSERT_LT(nearest, 1e-4) << i;
  }
  EXPECT_LT(duplicates, points.size() / 1000 + 1);
}

// (3) Same seed, same bytes; another seed, another scene.
TEST_F(TinyScene, SameSeedGivesIdenticalFilesOtherSeedDiffers) {
  const std::string again = TempDir("b");
  SceneOptions options = TinyOptions(kSeed, again);
  options.num_threads = 1;  // the thread count must not matter
  GenerateScene(options);
  const auto first = ReadTree(*dir_);
  const auto second = ReadTree(again);
  ASSERT_EQ(first.size(), second.size());
  for (const auto& [path, contents] : first) {
    ASSERT_TRUE(second.count(path)) << path;
    EXPECT_TRUE(second.at(path) == contents) << path << " differs";
  }
  fs::remove_all(again);

  const std::string other = TempDir("c");
  GenerateScene(TinyOptions(kSeed + 1, other));
  const auto third = ReadTree(other);
  for (const char* path : {"images/view_000.png", "sparse/points3D.bin",
                           "mono_depth/view_000.npy", "gt/scene.json"}) {
    ASSERT_TRUE(third.count(path)) << path;
    EXPECT_FALSE(third.at(path) == first.at(path)) << path << " is the same";
  }
  fs::remove_all(other);
}

}  // namespace
}  // namespace dvp_bench
}  // namespace colmap
