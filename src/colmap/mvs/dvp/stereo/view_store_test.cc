// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The image cache on the three-view workspace: what each image keeps, what
// is read on demand, and the depths a pass reads of its sources.
#include "colmap/mvs/dvp/stereo/view_store.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/stereo/test_workspace.h"
#include "colmap/mvs/mat.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Two scales, one geometric pass: passes 0 and 1 at 48x36, 2 and 3 at 96x72.
class ViewStoreTest : public testing::ThreeViewWorkspaceTest {
 protected:
  ViewStoreTest() : ThreeViewWorkspaceTest(/*num_scales=*/2) {}
  void TearDown() override {
    store_.reset();
    parts_.reset();
    ThreeViewWorkspaceTest::TearDown();
  }

  // The store of a run that began now.
  ViewStore& Open() {
    parts_ = std::make_unique<testing::TestRunParts>(root_, options_);
    parts_->resume->FindFinishedProblems();
    parts_->resume->PlanResume(parts_->views);
    store_ = std::make_unique<ViewStore>(*parts_->workspace, parts_->run, *parts_->resume,
                                         /*cache_size_gb=*/1.0);
    return *store_;
  }
  std::shared_ptr<const HostImage> SourceDepth(int pass, size_t problem_idx) {
    return store_->SourceDepths()->Get({pass, parts_->Ref(problem_idx)});
  }
  static bool AllEqual(const HostImage& image, float value) {
    return std::all_of(image.data.begin(), image.data.end(), [&](float v) { return v == value; });
  }

  std::unique_ptr<testing::TestRunParts> parts_;
  std::unique_ptr<ViewStore> store_;
};

TEST_F(ViewStoreTest, KeepsEveryImagesGeometryAndReadsItsPixelsOnceOnDemand) {
  ViewStore& store = Open();
  ASSERT_EQ(store.Geometries().size(), 3u);
  const ViewInfo& geometry = store.Geometry(1);
  EXPECT_EQ(geometry.name, "view1.png");
  ASSERT_EQ(geometry.scales.size(), 2u);
  EXPECT_EQ(geometry.scales[1].gray.width, 48);
  EXPECT_EQ(geometry.scales[1].gray.height, 36);
  EXPECT_TRUE(geometry.scales[0].gray.data.empty());
  EXPECT_EQ(store.NumImageLoads(), 0);
  const std::shared_ptr<const ViewInfo> pixels = store.Pixels()->Get(1);
  EXPECT_EQ(pixels->scales[0].gray.data.size(), 96u * 72u);
  EXPECT_EQ(pixels->scales[1].gray.data.size(), 48u * 36u);
  EXPECT_TRUE(pixels->labels.data.empty());  // a workspace without priors
  store.Pixels()->Get(1);
  EXPECT_EQ(store.NumImageLoads(), 1);
}

// Only a reference's labels are read: view1 and view2 have none, and are
// only sources here.
TEST_F(ViewStoreTest, ReadsThePriorsMapsOfReferencesOnly) {
  std::ofstream(root_ / "stereo" / "patch-match.cfg", std::ios::trunc)
      << "view0.png\nview1.png, view2.png\n";
  std::filesystem::create_directories(root_ / "stereo" / "dvp_priors");
  Mat<float> labels(testing::kViewWidth, testing::kViewHeight, 1);
  labels.Fill(3.0f);
  labels.Write((root_ / "stereo" / "dvp_priors" / "view0.png.labels.bin").string());
  options_.init_from_prior_depth = false;
  options_.kernel.planar_prior_weight = 0.0f;
  options_.kernel.depth_range_from_prior = false;
  ViewStore& store = Open();
  const std::shared_ptr<const ViewInfo> ref = store.Pixels()->Get(parts_->Ref(0));
  ASSERT_EQ(ref->labels.data.size(), 96u * 72u);
  EXPECT_TRUE(AllEqual(ref->labels, 3.0f));
  EXPECT_TRUE(store.Pixels()->Get(1)->labels.data.empty());
}

TEST_F(ViewStoreTest, ASourceDepthIsTheStateOfThePassBeforeAtThisPassesScale) {
  Open();
  EXPECT_TRUE(SourceDepth(0, 1)->data.empty());  // the first pass reads none
  parts_->SaveState(1, 0, 4.0f);
  const std::shared_ptr<const HostImage> coarse = SourceDepth(1, 1);
  EXPECT_EQ(coarse->width, 48);
  EXPECT_EQ(coarse->height, 36);
  EXPECT_TRUE(AllEqual(*coarse, 4.0f));
  parts_->SaveState(1, 1, 5.0f);
  const std::shared_ptr<const HostImage> fine = SourceDepth(2, 1);  // from 48x36
  EXPECT_EQ(fine->width, 96);
  ASSERT_EQ(fine->data.size(), 96u * 72u);
  EXPECT_TRUE(AllEqual(*fine, 5.0f));
}

TEST_F(ViewStoreTest, AProblemDoneBeforeTheRunLendsItsFinalDepthToEveryPass) {
  parts_ = std::make_unique<testing::TestRunParts>(root_, options_);
  testing::WriteConstantMaps(*parts_->workspace, parts_->Ref(1), MapType::kGeometric, 3.0f);
  parts_.reset();
  Open();
  ASSERT_TRUE(parts_->resume->DoneBefore(1));
  for (const int pass : {0, 2}) {
    const std::shared_ptr<const HostImage> depth = SourceDepth(pass, 1);
    EXPECT_EQ(depth->width, pass == 0 ? 48 : 96);
    ASSERT_FALSE(depth->data.empty());
    EXPECT_TRUE(AllEqual(*depth, 3.0f)) << pass;
  }
}

TEST_F(ViewStoreTest, ForgetsTheSourceDepthsOfTheFinishedPasses) {
  ViewStore& store = Open();
  parts_->SaveState(1, 0, 4.0f);
  SourceDepth(1, 1);
  SourceDepth(1, 1);
  EXPECT_EQ(store.SourceDepths()->NumLoads(), 1);
  store.ForgetSourceDepthsUpTo(0);
  SourceDepth(1, 1);
  EXPECT_EQ(store.SourceDepths()->NumLoads(), 1);
  store.ForgetSourceDepthsUpTo(1);
  SourceDepth(1, 1);
  EXPECT_EQ(store.SourceDepths()->NumLoads(), 2);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
