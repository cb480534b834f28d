// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// StereoModel against COLMAP's mvs::Model on generated sparse models: the
// same images, depth ranges, overlaps and __auto__ problems, to the bit.
#include "colmap/mvs/dvp/stereo/stereo_model.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <utility>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/stereo/problem_config.h"
#include "colmap/mvs/dvp/util/test_support.h"
#include "colmap/mvs/model.h"
#include "colmap/scene/reconstruction.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

constexpr int kNumImages = 12;
constexpr int kBlindImage = 11;  // img11.png sees no point
constexpr int kPoints2D = 400;   // keypoints per image, more than any track needs

// Images on a ring around a cloud of points, each point seen by a random
// subset of images; images 3 and 4 always see the same points (ties in the
// shared-point counts of every other image), some tracks list an image twice
// (COLMAP's counts then count both observations), image kBlindImage sees no
// point. Written to <root>/sparse as binary or text, with patch-match.cfg.
fs::path WriteWorkspace(const std::string& name, bool text) {
  const fs::path root = testing::NewTestDir("stereo_model_" + name);
  fs::create_directories(root / "sparse");
  fs::create_directories(root / "stereo");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Reconstruction rec;
  rec.AddCamera(Camera::CreateFromModelName(1, "PINHOLE", 80, 120, 90));
  rec.AddCamera(Camera::CreateFromModelName(2, "SIMPLE_RADIAL", 60, 100, 80));
  for (int i = 0; i < kNumImages; ++i) {
    colmap::Image image;
    image.SetImageId(100 + 3 * i);  // ids are not indices
    image.SetCameraId(1 + i % 2);
    image.SetName("img" + std::to_string(i) + ".png");
    const double a = 2 * M_PI * i / kNumImages;
    const Eigen::Vector3d center(4 * std::cos(a), 0.3 * unit(rng), 4 * std::sin(a));
    // Looking at the origin: the camera's z towards -center.
    const Eigen::Vector3d z = -center.normalized();
    const Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z).normalized();
    Eigen::Matrix3d R;
    R << x.transpose(), z.cross(x).transpose(), z.transpose();
    image.CamFromWorld().rotation = Eigen::Quaterniond(R);
    image.CamFromWorld().translation = -R * center;
    image.SetPoints2D(std::vector<Eigen::Vector2d>(kPoints2D, Eigen::Vector2d(1, 1)));
    rec.AddImage(image);
    rec.RegisterImage(image.ImageId());
  }
  std::vector<int> next_point2D(kNumImages, 0);
  for (int k = 0; k < 150; ++k) {
    Track track;
    const auto observe = [&](int i) {
      track.AddElement(100 + 3 * i, next_point2D[i]++);
    };
    for (int i = 0; i < kNumImages; ++i) {
      if (i == kBlindImage || i == 4 || rng() % 3 != 0) continue;
      observe(i);
      if (i == 3) observe(4);
      if (k % 7 == 0) observe(i);  // seen twice
    }
    if (track.Length() < 2) {
      observe(k % 3);
      observe(5 + k % 3);
    }
    rec.AddPoint3D(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)), track);
  }
  if (text) {
    rec.WriteText((root / "sparse").string());
  } else {
    rec.WriteBinary((root / "sparse").string());
  }
  std::ofstream cfg(root / "stereo" / "patch-match.cfg");
  for (int i = 0; i < kNumImages; ++i) cfg << "img" << i << ".png\n__auto__, 4\n";
  return root;
}

class StereoModelTest : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    root_ = WriteWorkspace(GetParam() ? "text" : "binary", GetParam());
    colmap_model_.Read(root_.string(), "COLMAP");
    model_ = StereoModel::Read(root_.string(), "COLMAP");
  }
  void TearDown() override { fs::remove_all(root_); }

  // Indices are positions in the images file, not the order of the names.
  int Idx(int i) const { return model_.FindImage("img" + std::to_string(i) + ".png"); }

  fs::path root_;
  Model colmap_model_;
  StereoModel model_;
};

TEST_P(StereoModelTest, HasTheImagesOfMvsModel) {
  ASSERT_EQ(model_.NumImages(), colmap_model_.images.size());
  ASSERT_EQ(model_.NumImages(), static_cast<size_t>(kNumImages));
  for (int i = 0; i < kNumImages; ++i) {
    const Image& ours = model_.GetImage(i);
    const Image& theirs = colmap_model_.images[i];
    EXPECT_EQ(model_.ImageName(i), colmap_model_.GetImageName(i));
    EXPECT_EQ(model_.FindImage(model_.ImageName(i)), i);
    EXPECT_EQ(ours.GetPath(), theirs.GetPath());
    EXPECT_EQ(ours.GetWidth(), theirs.GetWidth());
    EXPECT_EQ(ours.GetHeight(), theirs.GetHeight());
    EXPECT_EQ(std::memcmp(ours.GetK(), theirs.GetK(), 9 * sizeof(float)), 0) << i;
    EXPECT_EQ(std::memcmp(ours.GetR(), theirs.GetR(), 9 * sizeof(float)), 0) << i;
    EXPECT_EQ(std::memcmp(ours.GetT(), theirs.GetT(), 3 * sizeof(float)), 0) << i;
  }
  EXPECT_EQ(model_.FindImage("absent.png"), -1);
}

TEST_P(StereoModelTest, DepthRangesAreMvsModels) {
  const std::vector<std::pair<float, float>> expected = colmap_model_.ComputeDepthRanges();
  ASSERT_EQ(model_.DepthRanges().size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(model_.DepthRanges()[i].first, expected[i].first) << i;
    EXPECT_EQ(model_.DepthRanges()[i].second, expected[i].second) << i;
  }
  EXPECT_EQ(model_.DepthRanges()[Idx(kBlindImage)], std::make_pair(-1.0f, -1.0f));
  EXPECT_GT(model_.DepthRanges()[Idx(0)].first, 0.0f);
}

TEST_P(StereoModelTest, OverlapsAreMvsModelsSharedPointsAndAngles) {
  const auto shared = colmap_model_.ComputeSharedPoints();
  const auto angles = colmap_model_.ComputeTriangulationAngles(75.0f);
  bool tie = false;
  for (int i = 0; i < kNumImages; ++i) {
    const std::vector<ImageOverlap>& overlaps = model_.Overlaps(i);
    ASSERT_EQ(overlaps.size(), shared[i].size()) << i;
    auto expected = shared[i].begin();
    for (const ImageOverlap& overlap : overlaps) {
      EXPECT_EQ(overlap.image_idx, expected->first);
      EXPECT_EQ(overlap.num_shared_points, expected->second);
      EXPECT_EQ(overlap.triangulation_angle, angles[i].at(expected->first));
      ++expected;
    }
    for (size_t a = 0; a < overlaps.size(); ++a) {
      for (size_t b = 0; b < a; ++b) {
        tie |= overlaps[a].num_shared_points == overlaps[b].num_shared_points;
      }
    }
  }
  EXPECT_TRUE(tie) << "the scene must have ties in shared-point counts";
  EXPECT_TRUE(model_.Overlaps(Idx(kBlindImage)).empty());
}

// What ReadStereoProblems made of mvs::Model before StereoModel: per
// reference, the images of a sufficient angle, most shared points first,
// ties by index (MostSharedFirst: the test is of the overlaps and angles).
std::vector<int> AutoSourcesFromMvsModel(const Model& model, int ref, size_t num,
                                         double min_angle_deg) {
  const auto shared = model.ComputeSharedPoints();
  const auto angles = model.ComputeTriangulationAngles(75.0f);
  std::vector<std::pair<int, int>> candidates;
  for (const auto& [idx, count] : shared[ref]) {
    if (angles[ref].at(idx) >= static_cast<float>(DegToRad(min_angle_deg))) {
      candidates.emplace_back(idx, count);
    }
  }
  return MostSharedFirst(std::move(candidates), num);
}

TEST_P(StereoModelTest, AutoProblemsAreThoseOfMvsModel) {
  for (const double angle : {1.0, 20.0}) {
    const std::vector<StereoProblem> problems =
        ReadStereoProblems(model_, (root_ / "stereo" / "patch-match.cfg").string(), angle);
    ASSERT_EQ(problems.size(), static_cast<size_t>(kNumImages));
    for (int i = 0; i < kNumImages; ++i) {
      EXPECT_EQ(problems[i].ref_image_idx, Idx(i));
      EXPECT_EQ(problems[i].src_image_idxs,
                AutoSourcesFromMvsModel(colmap_model_, Idx(i), 4, angle))
          << i << " at " << angle << " degrees";
    }
    EXPECT_TRUE(problems[kBlindImage].src_image_idxs.empty());
    EXPECT_EQ(problems[0].src_image_idxs.size(), 4u);
  }
}

TEST_P(StereoModelTest, DownsizeIsMvsImages) {
  model_.Downsize(50);
  for (int i = 0; i < kNumImages; ++i) {
    Image theirs = colmap_model_.images[i];
    theirs.Downsize(50, 50);
    EXPECT_EQ(model_.GetImage(i).GetWidth(), theirs.GetWidth());
    EXPECT_EQ(std::memcmp(model_.GetImage(i).GetK(), theirs.GetK(), 9 * sizeof(float)), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Format, StereoModelTest, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Text" : "Binary"; });

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
