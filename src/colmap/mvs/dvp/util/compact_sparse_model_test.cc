// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/compact_sparse_model.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/util/sparse_model.h"
#include "colmap/mvs/dvp/util/sparse_model_test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;
using testing::WriteSparseModel;

std::string ErrorOf(const fs::path& dir) {
  return testing::InvalidArgumentOf([&] { ReadCompactSparseModel(dir.string()); });
}

void Truncate(const fs::path& path, size_t bytes_off) {
  fs::resize_file(path, fs::file_size(path) - bytes_off);
}

#define EXPECT_NAMES(error, text) \
  EXPECT_NE((error).find(text), std::string::npos) << (error)

TEST(CompactSparseModel, ReadsTextAndBinaryAsReconstructionHasThem) {
  for (const bool text : {true, false}) {
    const fs::path dir = WriteSparseModel(text ? "compact_text" : "compact_binary", text, 3, 2);
    const CompactSparseModel model = ReadCompactSparseModel(dir.string());
    const CompactSparseModel expected = CompactFromReconstruction(ReadSparseModel(dir.string()));
    ASSERT_EQ(model.views.size(), 3u);
    ASSERT_EQ(model.NumPoints(), 2u);
    for (size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(model.views[i].name, expected.views[i].name);
      EXPECT_EQ(model.views[i].width, 64u);
      EXPECT_EQ(model.views[i].K[0], 50.0f);
      EXPECT_EQ(model.views[i].R[8], 1.0f);
    }
    EXPECT_EQ(model.track_views, expected.track_views);
    EXPECT_EQ(model.track_views.size(), 6u);
    EXPECT_EQ(model.track_begin, (std::vector<size_t>{0, 3, 6}));
    // Points2: z = 2 and 3 (in some order in the text reader's map).
    EXPECT_EQ(model.xyz[2] + model.xyz[5], 5.0f);
  }
}

// Image 2's first keypoint observes no point, image 3 is turned and moved.
fs::path WriteObservedModel(const std::string& name, bool text) {
  const fs::path dir = WriteSparseModel(name, text, 3, 2);
  Reconstruction rec;
  rec.Read(dir.string());
  rec.DeleteObservation(2, 0);
  rec.Image(3).CamFromWorld() =
      Rigid3d(Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized(), Eigen::Vector3d(0.1, -2, 3));
  if (text) {
    rec.WriteText(dir.string());
  } else {
    rec.WriteBinary(dir.string());
  }
  return dir;
}

// The priors' outputs are those of Reconstruction's values: the kept
// observations must be them to the bit, in keypoint order, without the
// keypoints that observe no point.
TEST(CompactSparseModel, KeepsTheObservationsOfReconstructionWhenAsked) {
  for (const bool text : {true, false}) {
    const fs::path dir = WriteObservedModel(text ? "compact_obs_text" : "compact_obs_bin", text);
    EXPECT_TRUE(ReadCompactSparseModel(dir.string()).view_observations.empty());
    const CompactSparseModel model =
        ReadCompactSparseModel(dir.string(), SparseModelParts::kWithObservations);
    const Reconstruction rec = ReadSparseModel(dir.string());
    ASSERT_EQ(model.view_observations.size(), 3u);
    ASSERT_EQ(model.point_xyz.size(), 2u);
    for (size_t v = 0; v < 3; ++v) {
      const CompactSparseModel::ViewObservations& view = model.view_observations[v];
      const colmap::Image& image = rec.Image(view.image_id);
      EXPECT_EQ(image.Name(), model.views[v].name);
      EXPECT_EQ(view.focal_x, 50.0);
      EXPECT_EQ(view.principal_y, 24.0);
      EXPECT_EQ(view.cam_from_world.rotation.coeffs(), image.CamFromWorld().rotation.coeffs());
      EXPECT_EQ(view.cam_from_world.translation, image.CamFromWorld().translation);
      ASSERT_EQ(view.observations.size(), view.image_id == 2 ? 1u : 2u);
      size_t k = 0;
      for (const Point2D& point2D : image.Points2D()) {
        if (!point2D.HasPoint3D()) continue;
        EXPECT_EQ(view.observations[k].x, point2D.xy.x());
        EXPECT_EQ(model.point_xyz[view.observations[k].point],
                  rec.Point3D(point2D.point3D_id).xyz);
        ++k;
      }
    }
  }
}

TEST(CompactSparseModel, TruncatedBinaryFilesAreNamed) {
  for (const char* name : {"cameras.bin", "images.bin", "points3D.bin"}) {
    for (const size_t cut : {1, 9}) {
      const fs::path dir = WriteSparseModel(std::string("compact_cut_") + name, false);
      Truncate(dir / name, cut);
      EXPECT_NAMES(ErrorOf(dir), "Cannot read " + (dir / name).string());
      EXPECT_NAMES(ErrorOf(dir), "truncated or corrupt");
    }
  }
}

TEST(CompactSparseModel, TrailingBytesAndAnEmptyFileAreNamed) {
  const fs::path dir = WriteSparseModel("compact_trailing", false);
  std::ofstream(dir / "images.bin", std::ios::app | std::ios::binary) << "xyz";
  EXPECT_NAMES(ErrorOf(dir), (dir / "images.bin").string() + " (it has bytes after its last entry)");
  const fs::path empty = WriteSparseModel("compact_empty", false);
  std::ofstream(empty / "points3D.bin", std::ios::trunc).close();
  EXPECT_NAMES(ErrorOf(empty), "Cannot read " + (empty / "points3D.bin").string());
}

TEST(CompactSparseModel, ACountLargerThanTheFileIsNamedBeforeItAllocates) {
  const fs::path dir = WriteSparseModel("compact_count", false);
  std::fstream file(dir / "points3D.bin", std::ios::in | std::ios::out | std::ios::binary);
  const uint64_t huge = uint64_t{1} << 60;
  file.write(reinterpret_cast<const char*>(&huge), sizeof(huge));
  file.close();
  EXPECT_NAMES(ErrorOf(dir), "it says 1152921504606846976 points follow");
}

// Files of another model: the references of the ones left dangle.
TEST(CompactSparseModel, DanglingReferencesNameTheFiles) {
  for (const bool text : {false, true}) {
    const std::string ext = text ? ".txt" : ".bin";
    const fs::path dir = WriteSparseModel("compact_dangling", text, 3, 2);
    const fs::path fewer_images = WriteSparseModel("compact_fewer_images", text, 2, 2);
    const fs::path fewer_points = WriteSparseModel("compact_fewer_points", text, 3, 1);
    const fs::path other_camera = WriteSparseModel("compact_other_camera", text, 3, 2, 7);

    fs::copy_file(other_camera / ("cameras" + ext), dir / ("cameras" + ext),
                  fs::copy_options::overwrite_existing);
    EXPECT_NAMES(ErrorOf(dir), (dir / ("images" + ext)).string() + ": image view");
    EXPECT_NAMES(ErrorOf(dir), "refers to camera 1, which " +
                                   (dir / ("cameras" + ext)).string() + " lacks");

    const fs::path points_dir = WriteSparseModel("compact_dangling_points", text, 3, 2);
    fs::copy_file(fewer_points / ("points3D" + ext), points_dir / ("points3D" + ext),
                  fs::copy_options::overwrite_existing);
    EXPECT_NAMES(ErrorOf(points_dir), "observes point 2, which " +
                                          (points_dir / ("points3D" + ext)).string() + " lacks");

    const fs::path images_dir = WriteSparseModel("compact_dangling_images", text, 3, 2);
    fs::copy_file(fewer_images / ("images" + ext), images_dir / ("images" + ext),
                  fs::copy_options::overwrite_existing);
    EXPECT_NAMES(ErrorOf(images_dir), (images_dir / ("points3D" + ext)).string() + ": point ");
    EXPECT_NAMES(ErrorOf(images_dir), "is seen by image 3, which " +
                                          (images_dir / ("images" + ext)).string() + " lacks");
  }
}

TEST(CompactSparseModel, AModelWithoutImagesIsNamed) {
  const fs::path dir = WriteSparseModel("compact_no_images", false, 0, 0);
  EXPECT_NAMES(ErrorOf(dir), (dir / "images.bin").string() + " holds no images");
}

TEST(TrackViews, KeepsEveryIndexBelowAndAbove65536) {
  const std::vector<int> values = {0, 7, 65535, 3, 65536, 12, 1 << 20, 65535, 0};
  TrackViews views;
  TrackViews small;
  for (size_t e = 0; e < values.size(); ++e) {
    views.push_back(values[e]);
    if (e < 4) small.push_back(values[e]);
  }
  ASSERT_EQ(views.size(), values.size());
  for (size_t e = 0; e < values.size(); ++e) EXPECT_EQ(views[e], values[e]) << e;
  for (size_t e = 0; e < 4; ++e) EXPECT_EQ(small[e], values[e]) << e;
  EXPECT_FALSE(views == small);
  EXPECT_THROW(views.push_back(-1), std::exception);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
