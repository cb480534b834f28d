// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/prior_extractor.h"

#include "colmap/mvs/dvp/priors/mono_depth.h"
#include "colmap/mvs/dvp/priors/prior_io.h"
#include "colmap/mvs/dvp/priors/test_scenes.h"
#include "colmap/mvs/dvp/util/test_support.h"
#include "colmap/mvs/dvp/util/npy_file.h"
#include "colmap/mvs/dvp/util/process_lock.h"
#include "colmap/scene/reconstruction.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

DvpPriorOptions TestOptions() {
  DvpPriorOptions options;
  options.num_threads = 2;
  return options;
}

bool AnyOutput(const std::string& priors_dir, const std::string& name) {
  return fs::exists(LabelMapPath(priors_dir, name)) ||
         fs::exists(EdgeMapPath(priors_dir, name)) ||
         fs::exists(PriorDepthPath(priors_dir, name));
}

bool Mentions(const std::vector<std::string>& failed,
              const std::string& image,
              const std::string& needle) {
  for (const std::string& line : failed) {
    if (line.rfind(image + ":", 0) == 0 &&
        line.find(needle) != std::string::npos) {
      return true;
    }
  }
  return false;
}

TEST(PriorExtractor, WritesAlignedPriorsForAMonocularWorkspace) {
  const std::string dir = testing::NewTestDir("extract_mono");
  testing::WriteCornerWorkspace(dir, 2, 60, /*mono_scale=*/0.2,
                                /*mono_shift=*/0.3);
  DvpPriorOptions options = TestOptions();
  options.write_previews = true;
  const PriorExtractionSummary summary =
      DvpPriorExtractor(options, dir).Run();
  EXPECT_EQ(summary.num_images, 2);
  EXPECT_EQ(summary.num_written, 2);
  EXPECT_TRUE(summary.failed.empty());

  const std::string priors = PriorsDirectory(dir);
  const testing::CornerScene scene = testing::MakeCornerScene();
  for (const std::string name : {"view_0.png", "view_1.png"}) {
    ASSERT_TRUE(PriorOutputsExist(priors, name));
    const LabelMap labels = ReadLabelMap(LabelMapPath(priors, name));
    ASSERT_EQ(labels.width, scene.width);
    ASSERT_EQ(labels.height, scene.height);
    // The crease is found from the monocular map alone.
    EXPECT_GE(labels(10, 40), 0);
    EXPECT_GE(labels(110, 40), 0);
    EXPECT_NE(labels(10, 40), labels(110, 40));
    // Depth is metric again: scale and shift were undone.
    const Grid<float> depth = ReadFloatMat(PriorDepthPath(priors, name));
    for (const auto& [x, y] : std::vector<std::pair<int, int>>{
             {10, 10}, {30, 70}, {100, 20}}) {
      const float truth = 1.0f / scene.inverse_depth(x, y);
      EXPECT_NEAR(depth(x, y), truth, 0.01 * truth);
    }
    const Grid<uint8_t> edges = ReadGrayPng(EdgeMapPath(priors, name));
    EXPECT_EQ(edges.width, scene.width);
    for (const char* what :
         {"regions", "eroded", "dilated", "labels", "inverse_depth"}) {
      EXPECT_TRUE(fs::exists(PreviewPath(priors, name, what))) << what;
    }
  }
  for (const auto& entry : fs::recursive_directory_iterator(priors)) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }
}

// Three views from one pose see the same points. view_1's monocular map has
// 3 % noise, and its points cover one 20 px patch of the left wall, over
// which the depth varies little: the noise sets the points-only fit's scale,
// which is then off across the image (failure (a) of issue #13). The other
// two views' coarse depth covers the image and corrects it.
double CrossViewAlignedBias(double weight) {
  const std::string dir = testing::NewTestDir("extract_cross_view_" + std::to_string(weight));
  testing::WriteCornerWorkspace(dir, 3, 400, /*mono_scale=*/0.2, /*mono_shift=*/0.3,
                                /*shared_tracks=*/true);
  const std::string mono_path = (fs::path(dir) / "mono_depth" / "view_1.npy").string();
  Grid<float> mono = ReadScalarMap(mono_path);
  testing::AddRelativeNoise(&mono, 0.03, 7);
  WriteNpy(mono_path, mono);
  Reconstruction reconstruction;
  reconstruction.Read((fs::path(dir) / "sparse").string());
  const colmap::Image& view_1 = reconstruction.Image(2);
  for (point2D_t idx = 0; idx < view_1.NumPoints2D(); ++idx) {
    const Eigen::Vector2d xy = view_1.Point2D(idx).xy;
    if (xy.x() < 20 || xy.x() > 40 || xy.y() < 30 || xy.y() > 50) {
      reconstruction.DeleteObservation(2, idx);  // the track keeps views 0 and 2
    }
  }
  reconstruction.Write((fs::path(dir) / "sparse").string());

  DvpPriorOptions options = TestOptions();
  options.cross_view_weight = weight;
  const PriorExtractionSummary summary = DvpPriorExtractor(options, dir).Run();
  EXPECT_EQ(summary.num_written, 3);
  const Grid<float> depth = ReadFloatMat(PriorDepthPath(PriorsDirectory(dir), "view_1.png"));
  const testing::CornerScene scene = testing::MakeCornerScene();
  // The mean signed error on the right wall, far from the patch: the
  // noise averages out there, a wrong scale does not.
  double sum = 0;
  int count = 0;
  for (int y = 0; y < depth.height; ++y) {
    for (int x = 70; x < depth.width; ++x) {
      const double truth = 1.0 / scene.inverse_depth(x, y);
      sum += (depth(x, y) - truth) / truth;
      ++count;
    }
  }
  return sum / count;
}

TEST(PriorExtractor, CrossViewAlignmentCorrectsAViewWhosePointsCoverOnePatch) {
  const double points_only = CrossViewAlignedBias(0.0);
  const double cross_view = CrossViewAlignedBias(1.0);
  EXPECT_GT(std::abs(points_only), 0.005);
  // Measured: 0.8 % and 0.4 % (the two exact views are pulled a little by view_1).
  EXPECT_LT(std::abs(cross_view), 0.6 * std::abs(points_only));
}

TEST(PriorExtractor, ResumesBySkippingFinishedImages) {
  const std::string dir = testing::NewTestDir("extract_resume");
  testing::WriteCornerWorkspace(dir, 2, 60, 0.2, 0.3);
  const std::string priors = PriorsDirectory(dir);
  EXPECT_EQ(DvpPriorExtractor(TestOptions(), dir).Run().num_written, 2);
  // A finished image is skipped; one with a missing output is redone.
  fs::remove(EdgeMapPath(priors, "view_1.png"));
  const auto before = fs::last_write_time(LabelMapPath(priors, "view_0.png"));
  const PriorExtractionSummary again = DvpPriorExtractor(TestOptions(), dir).Run();
  EXPECT_EQ(again.num_skipped, 1);
  EXPECT_EQ(again.num_written, 1);
  EXPECT_EQ(fs::last_write_time(LabelMapPath(priors, "view_0.png")), before);
  EXPECT_TRUE(PriorOutputsExist(priors, "view_1.png"));

  DvpPriorOptions overwrite = TestOptions();
  overwrite.overwrite = true;
  EXPECT_EQ(DvpPriorExtractor(overwrite, dir).Run().num_written, 2);
}

// A finished image is skipped only once its outputs pass the check; a
// truncated label map, a depth of another size or a corrupt edge map is
// recomputed, to the bytes of the first run.
TEST(PriorExtractor, ResumeRecomputesOutputsThatFailTheCheck) {
  const std::string dir = testing::NewTestDir("extract_resume_check");
  testing::WriteCornerWorkspace(dir, 3, 60, 0.2, 0.3);
  const std::string priors = PriorsDirectory(dir);
  ASSERT_EQ(DvpPriorExtractor(TestOptions(), dir).Run().num_written, 3);
  const std::string labels0 = testing::FileBytes(LabelMapPath(priors, "view_0.png"));
  const std::string depth1 = testing::FileBytes(PriorDepthPath(priors, "view_1.png"));
  std::ofstream(LabelMapPath(priors, "view_0.png"), std::ios::binary | std::ios::trunc)
      << labels0.substr(0, labels0.size() / 2);
  WriteFloatMat(PriorDepthPath(priors, "view_1.png"), Grid<float>(30, 20, 1.0f));
  std::ofstream(EdgeMapPath(priors, "view_2.png"), std::ios::trunc) << "not a png";
  EXPECT_NE(CheckPriorOutputs(priors, "view_1.png", 120, 80).find("30x20"), std::string::npos);
  const PriorExtractionSummary again = DvpPriorExtractor(TestOptions(), dir).Run();
  EXPECT_EQ(again.num_skipped, 0);
  EXPECT_EQ(again.num_written, 3);
  EXPECT_TRUE(testing::FileBytes(LabelMapPath(priors, "view_0.png")) == labels0);
  EXPECT_TRUE(testing::FileBytes(PriorDepthPath(priors, "view_1.png")) == depth1);
  EXPECT_EQ(CheckPriorOutputs(priors, "view_2.png", 120, 80), "");
}

TEST(PriorExtractor, AMissingMonoDepthPathIsNamed) {
  const std::string dir = testing::NewTestDir("extract_mono_path");
  testing::WriteCornerWorkspace(dir, 1, 60, 0.2, 0.3);
  DvpPriorOptions options = TestOptions();
  options.mono_depth_path = dir + "/no_such_folder";
  try {
    DvpPriorExtractor(options, dir).Run();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("--DvpPriors.mono_depth_path " + dir +
                                             "/no_such_folder does not exist"),
              std::string::npos) << error.what();
  }
}

TEST(PriorExtractor, AConstantMonocularMapIsReportedWithoutContradiction) {
  ImagePriorInput input;
  input.gray = Grid<float>(40, 30, 100.0f);
  input.inverse_depth = Grid<float>(40, 30, 0.0f);
  for (int i = 0; i < 50; ++i) input.points.push_back({1.0 + i % 10 * 3, 1.0 + i / 10 * 5, 2.0});
  const ImagePrior prior = ComputeImagePrior(input, TestOptions());
  EXPECT_FALSE(prior.aligned);
  EXPECT_NE(prior.warning.find("no positive scale maps its monocular map onto its 50 SfM points"),
            std::string::npos) << prior.warning;
  EXPECT_EQ(prior.warning.find("need"), std::string::npos) << prior.warning;
}

TEST(PriorExtractor, ASecondExtractorOnTheWorkspaceIsRefusedByName) {
  const std::string dir = testing::NewTestDir("extract_locked");
  testing::WriteCornerWorkspace(dir, 1, 60, 0.2, 0.3);
  const ProcessLock lock(dir + "/stereo/.dvp_prior_extractor.lock", "dvp_prior_extractor");
  try {
    DvpPriorExtractor(TestOptions(), dir).Run();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("Another dvp_prior_extractor"), std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(AnyOutput(PriorsDirectory(dir), "view_0.png"));
}

TEST(PriorExtractor, BadInputsFailTheirImageByNameAndWriteNothing) {
  const std::string dir = testing::NewTestDir("extract_bad");
  testing::WriteCornerWorkspace(dir, 6, 60, 0.2, 0.3);
  const std::string mono = dir + "/mono_depth";
  // view_0 stays good. view_1: missing; view_2: truncated; view_3: NaN;
  // view_4: another aspect ratio; view_5: the image itself is corrupt.
  std::ofstream(dir + "/images/view_5.png", std::ios::trunc) << "garbage";
  fs::remove(mono + "/view_1.npy");
  const std::string npy = testing::FileBytes(mono + "/view_2.npy");
  std::ofstream(mono + "/view_2.npy", std::ios::binary | std::ios::trunc)
      << npy.substr(0, npy.size() / 2);
  Grid<float> nan_map(60, 40, 1.0f);
  nan_map(5, 5) = std::numeric_limits<float>::quiet_NaN();
  WriteNpy(mono + "/view_3.npy", nan_map);
  WriteNpy(mono + "/view_4.npy", Grid<float>(60, 60, 1.0f));

  const PriorExtractionSummary summary =
      DvpPriorExtractor(TestOptions(), dir).Run();
  EXPECT_EQ(summary.num_written, 1);
  ASSERT_EQ(summary.failed.size(), 5u);
  EXPECT_TRUE(Mentions(summary.failed, "view_5.png", dir + "/images/view_5.png"));
  EXPECT_TRUE(Mentions(summary.failed, "view_1.png", "No monocular depth map"));
  EXPECT_TRUE(Mentions(summary.failed, "view_2.png", mono + "/view_2.npy"));
  EXPECT_TRUE(Mentions(summary.failed, "view_3.png", mono + "/view_3.npy"));
  EXPECT_TRUE(Mentions(summary.failed, "view_4.png", mono + "/view_4.npy"));
  EXPECT_TRUE(Mentions(summary.failed, "view_4.png", "aspect"));
  const std::string priors = PriorsDirectory(dir);
  EXPECT_TRUE(PriorOutputsExist(priors, "view_0.png"));
  for (const std::string name : {"view_1.png", "view_2.png", "view_3.png",
                                  "view_4.png", "view_5.png"}) {
    EXPECT_FALSE(AnyOutput(priors, name)) << name;
  }
}

TEST(PriorExtractor, ReadsMonocularDepthInsteadOfInverseDepth) {
  const std::string dir = testing::NewTestDir("extract_depth_type");
  testing::WriteCornerWorkspace(dir, 1, 60, 0, 0);
  const testing::CornerScene scene = testing::MakeCornerScene();
  // Depth up to an unknown scale, as a metric-less depth network gives it.
  Grid<float> mono = InverseToDepth(scene.inverse_depth);
  for (float& d : mono.data) d *= 3.5f;
  WriteNpy(dir + "/mono_depth/view_0.png.npy", mono);
  DvpPriorOptions options = TestOptions();
  options.mono_depth_type = "depth";
  ASSERT_EQ(DvpPriorExtractor(options, dir).Run().num_written, 1);
  const Grid<float> depth =
      ReadFloatMat(PriorDepthPath(PriorsDirectory(dir), "view_0.png"));
  const float truth = 1.0f / scene.inverse_depth(30, 40);
  EXPECT_NEAR(depth(30, 40), truth, 0.01 * truth);
}

TEST(PriorExtractor, TooFewSfmPointsStillGiveLabelsButNoDepth) {
  const std::string dir = testing::NewTestDir("extract_few");
  testing::WriteCornerWorkspace(dir, 1, 4, 0.2, 0.0);
  const PriorExtractionSummary summary =
      DvpPriorExtractor(TestOptions(), dir).Run();
  EXPECT_EQ(summary.num_written, 1);
  const std::string priors = PriorsDirectory(dir);
  const LabelMap labels = ReadLabelMap(LabelMapPath(priors, "view_0.png"));
  EXPECT_NE(labels(10, 40), labels(110, 40));  // zero shift was right here
  const Grid<float> depth = ReadFloatMat(PriorDepthPath(priors, "view_0.png"));
  for (const float d : depth.data) ASSERT_EQ(d, 0.0f);
}

TEST(PriorExtractor, UsesEarlierDepthMapsWithoutAMonocularFolder) {
  const std::string dir = testing::NewTestDir("extract_depth_maps");
  testing::WriteCornerWorkspace(dir, 1, 60, /*mono_scale=*/0, 0);
  const testing::CornerScene scene = testing::MakeCornerScene();
  Grid<float> depth = InverseToDepth(scene.inverse_depth);
  for (int y = 30; y < 40; ++y) {
    for (int x = 20; x < 30; ++x) depth(x, y) = 0.0f;  // a hole
  }
  WriteFloatMat(dir + "/stereo/depth_maps/view_0.png.photometric.bin", depth);
  const PriorExtractionSummary summary =
      DvpPriorExtractor(TestOptions(), dir).Run();
  ASSERT_EQ(summary.num_written, 1);
  const std::string priors = PriorsDirectory(dir);
  const Grid<float> out = ReadFloatMat(PriorDepthPath(priors, "view_0.png"));
  EXPECT_NEAR(out(5, 5), depth(5, 5), 1e-5);
  EXPECT_EQ(out(25, 35), 0.0f);
  const LabelMap labels = ReadLabelMap(LabelMapPath(priors, "view_0.png"));
  EXPECT_NE(labels(10, 40), labels(110, 40));
}

TEST(PriorExtractor, NamesWhatIsMissingFromTheWorkspace) {
  const std::string dir = testing::NewTestDir("extract_empty");
  try {
    DvpPriorExtractor(TestOptions(), dir).Run();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("sparse"), std::string::npos);
  }
  testing::WriteCornerWorkspace(dir, 1, 10, 0, 0);  // no mono, no depth maps
  try {
    DvpPriorExtractor(TestOptions(), dir).Run();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("depth_anything_v2.py"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
