// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The options map onto KernelParams without a copy of their own: the
// ablation switches and the degree option are the only translations.
#include "colmap/mvs/dvp/stereo/patch_match_options.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "colmap/math/math.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

std::string CheckError(const DvpPatchMatchOptions& options) {
  try {
    options.Check();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DvpPatchMatchOptions, DefaultsPass) { EXPECT_EQ(CheckError(DvpPatchMatchOptions()), ""); }

TEST(DvpPatchMatchOptions, KernelParamsAreTheKernelFieldsWithTheSwitchesApplied) {
  DvpPatchMatchOptions options;
  options.kernel.lambda = 0.5f;
  options.kernel.patch_radius = 4;
  KernelParams p = options.ToKernelParams();
  EXPECT_EQ(p.lambda, 0.5f);
  EXPECT_EQ(p.patch_radius, 4);
  EXPECT_TRUE(p.visibility_restoration && p.visibility_aware_anchors);
  EXPECT_TRUE(p.normal_aggregation_propagation && p.normal_aggregation_refinement &&
              p.epipolar_depth_intervals);

  options.cross_view_prior = false;
  options.geometry_prior = false;
  p = options.ToKernelParams();
  EXPECT_FALSE(p.visibility_restoration || p.visibility_aware_anchors);
  EXPECT_FALSE(p.normal_aggregation_propagation || p.normal_aggregation_refinement ||
               p.epipolar_depth_intervals);
  // The switches leave the fields themselves alone.
  EXPECT_TRUE(options.kernel.visibility_restoration && options.kernel.epipolar_depth_intervals);
}

TEST(DvpPatchMatchOptions, NormalPerturbationIsGivenInDegrees) {
  DvpPatchMatchOptions options;
  EXPECT_EQ(options.ToKernelParams().normal_perturbation,
            static_cast<float>(DegToRad(15.0)));
  // KernelParams' own default (for the kernel's tests) is the same angle.
  EXPECT_NEAR(KernelParams().normal_perturbation, DegToRad(15.0), 1e-6);
  options.normal_perturbation_deg = 30;
  EXPECT_NEAR(options.ToKernelParams().normal_perturbation, DegToRad(30.0), 1e-6);
}

TEST(DvpPatchMatchOptions, DefaultsUseTheComponentsTheSuiteChose) {
  const DvpPatchMatchOptions options;
  const KernelParams p = options.ToKernelParams();
  EXPECT_TRUE(options.InitFromPriorDepth());
  EXPECT_FALSE(p.anchor_area_fallback);
  EXPECT_GT(p.planar_prior_weight, 0.0f);
  EXPECT_FALSE(p.area_aware_patches);
  EXPECT_EQ(p.filter_min_consistent_views, 1);
}

TEST(DvpPatchMatchOptions, WithoutPriorsReadsNoPriorMap) {
  DvpPatchMatchOptions options;
  options.kernel.area_aware_patches = true;
  options.kernel.anchor_area_fallback = true;
  options.kernel.prior_depth_patches = true;
  ASSERT_TRUE(options.NeedsLabels() && options.NeedsPriorDepth());
  const DvpPatchMatchOptions without = options.WithoutPriors();
  EXPECT_FALSE(without.NeedsLabels());
  EXPECT_FALSE(without.NeedsPriorDepth());
  // What needs no prior map stays as it was.
  EXPECT_EQ(without.ToKernelParams().anchor_area_fallback, options.kernel.anchor_area_fallback);
  EXPECT_TRUE(without.kernel.use_anchors);
}

TEST(DvpPatchMatchOptions, PaperConfigurationTurnsOurComponentsOff) {
  DvpPatchMatchOptions options;
  options.kernel.anchor_area_fallback = true;
  options.kernel.area_aware_patches = true;
  options.kernel.prior_depth_patches = true;
  options.kernel.planar_prior_weight = 0.2f;
  options.kernel.filter_min_consistent_views = 2;
  options.init_from_prior_depth = true;
  EXPECT_TRUE(options.InitFromPriorDepth());
  EXPECT_TRUE(options.NeedsLabels());
  EXPECT_TRUE(options.NeedsPriorDepth());
  KernelParams p = options.ToKernelParams();
  EXPECT_TRUE(p.anchor_area_fallback && p.area_aware_patches && p.depth_range_from_prior);
  EXPECT_EQ(p.planar_prior_weight, 0.2f);
  options.paper_configuration = true;
  p = options.ToKernelParams();
  EXPECT_FALSE(p.anchor_area_fallback || p.area_aware_patches || p.depth_range_from_prior ||
               p.prior_depth_patches);
  EXPECT_EQ(p.planar_prior_weight, 0.0f);
  EXPECT_EQ(p.filter_min_consistent_views, 1);
  EXPECT_EQ(p.filter_max_cost, kPaperFilterMaxCost);
  EXPECT_NE(options.kernel.filter_max_cost, kPaperFilterMaxCost);
  EXPECT_FALSE(options.InitFromPriorDepth());
  // The paper's own components stay as the options say.
  EXPECT_TRUE(p.edge_aligned_anchors && p.visibility_aware_anchors);
  EXPECT_FALSE(options.NeedsPriorDepth());
  options.kernel.edge_aligned_anchors = false;
  EXPECT_FALSE(options.NeedsLabels());
}

TEST(DvpPatchMatchOptions, ErrorsNameTheOptionNotTheField) {
  DvpPatchMatchOptions options;
  options.kernel.patch_radius = 0;
  EXPECT_NE(CheckError(options).find("--DvpPatchMatchStereo.window_radius"), std::string::npos);
  options = DvpPatchMatchOptions();
  options.kernel.geom_weight = -1;
  EXPECT_NE(CheckError(options).find("--DvpPatchMatchStereo.geom_consistency_regularizer"),
            std::string::npos);
  options = DvpPatchMatchOptions();
  options.kernel.depth_min = 5;
  options.kernel.depth_max = 2;
  EXPECT_NE(CheckError(options).find("depth_min"), std::string::npos);
  options = DvpPatchMatchOptions();
  options.normal_perturbation_deg = 100;
  EXPECT_NE(CheckError(options).find("normal_perturbation_deg"), std::string::npos);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
