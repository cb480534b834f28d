// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// ResolveRunSettings is the only translation from the options to a run:
// the angles, the ablation switches, the paper's configuration and a
// workspace without priors.
#include "colmap/mvs/dvp/stereo/run_settings.h"

#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "colmap/math/math.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Every parameter of a pass, by name.
std::string Describe(const KernelParams& params) {
  std::ostringstream text;
  text.precision(9);
  VisitKernelParams([&](const char* name, auto field) {
    text << name << "=" << field(params) << "\n";
  });
  return text.str();
}

// One home for each default: the kernel's own defaults (its tests use
// them) are what the options' defaults resolve to, angles included.
TEST(RunSettings, DefaultsResolveToTheKernelsDefaults) {
  const RunSettings s = ResolveRunSettings(DvpPatchMatchOptions(), true);
  EXPECT_EQ(Describe(s.kernel), Describe(KernelParams()));
  EXPECT_TRUE(s.init_from_prior_depth && s.reads_labels && s.reads_prior_depth);
  EXPECT_FALSE(s.runs_without_priors);
}

TEST(RunSettings, OptionsReachTheirFieldsAndAnglesAreRadians) {
  DvpPatchMatchOptions options;
  options.kernel.lambda = 0.5f;
  options.kernel.window_radius = 4;
  options.kernel.normal_perturbation_deg = 12.3;
  options.kernel.planar_prior_normal_sigma_deg = 20.7;
  const KernelParams p = ResolveRunSettings(options, true).kernel;
  EXPECT_EQ(p.lambda, 0.5f);
  EXPECT_EQ(p.window_radius, 4);
  // Exactly what the options gave before the table: COLMAP's DegToRad.
  EXPECT_EQ(p.normal_perturbation, static_cast<float>(DegToRad(12.3)));
  EXPECT_EQ(p.planar_prior_normal_sigma, static_cast<float>(DegToRad(20.7)));
  EXPECT_NE(p.normal_perturbation, KernelParams().normal_perturbation);
}

TEST(RunSettings, AblationSwitchesTurnTheirPartsOff) {
  DvpPatchMatchOptions options;
  KernelParams p = ResolveRunSettings(options, true).kernel;
  EXPECT_TRUE(p.visibility_restoration && p.visibility_aware_anchors);
  EXPECT_TRUE(p.normal_aggregation_propagation && p.normal_aggregation_refinement &&
              p.epipolar_depth_intervals);
  options.cross_view_prior = false;
  options.geometry_prior = false;
  p = ResolveRunSettings(options, true).kernel;
  EXPECT_FALSE(p.visibility_restoration || p.visibility_aware_anchors);
  EXPECT_FALSE(p.normal_aggregation_propagation || p.normal_aggregation_refinement ||
               p.epipolar_depth_intervals);
  // The switches leave the parts' own options alone.
  EXPECT_TRUE(options.kernel.visibility_restoration && options.kernel.epipolar_depth_intervals);
}

TEST(RunSettings, DefaultsUseTheComponentsTheSuiteChose) {
  const RunSettings s = ResolveRunSettings(DvpPatchMatchOptions(), true);
  EXPECT_TRUE(s.init_from_prior_depth);
  EXPECT_FALSE(s.kernel.anchor_area_fallback);
  EXPECT_GT(s.kernel.planar_prior_weight, 0.0f);
  EXPECT_FALSE(s.kernel.area_aware_patches);
  EXPECT_EQ(s.kernel.filter_min_num_consistent, 1);
}

TEST(RunSettings, WithoutPriorsNothingReadsAPriorMap) {
  DvpPatchMatchOptions options;
  options.kernel.area_aware_patches = true;
  options.kernel.anchor_area_fallback = true;
  options.kernel.prior_depth_patches = true;
  const RunSettings with = ResolveRunSettings(options, true);
  ASSERT_TRUE(with.reads_labels && with.reads_prior_depth && !with.runs_without_priors);
  const RunSettings without = ResolveRunSettings(options, false);
  EXPECT_TRUE(without.runs_without_priors);
  EXPECT_FALSE(without.reads_labels || without.reads_prior_depth);
  EXPECT_FALSE(without.init_from_prior_depth || without.kernel.edge_aligned_anchors ||
               without.kernel.depth_range_from_prior || without.kernel.planar_prior_weight > 0);
  // What needs no prior map stays as it was.
  EXPECT_TRUE(without.kernel.anchor_area_fallback && without.kernel.use_anchors);
}

// Options that read no prior map run as they say in a workspace without
// priors: nothing is dropped.
TEST(RunSettings, OptionsWithoutPriorMapsAreKeptAsTheyAre) {
  DvpPatchMatchOptions options;
  options.init_from_prior_depth = false;
  options.kernel.use_anchors = false;
  options.kernel.planar_prior_weight = 0;
  options.kernel.depth_range_from_prior = false;
  const RunSettings s = ResolveRunSettings(options, false);
  EXPECT_FALSE(s.runs_without_priors);
  EXPECT_TRUE(s.kernel.edge_aligned_anchors);
  EXPECT_EQ(Describe(s.kernel), Describe(ResolveRunSettings(options, true).kernel));
}

TEST(RunSettings, PaperConfigurationTurnsOurComponentsOff) {
  DvpPatchMatchOptions options;
  options.kernel.anchor_area_fallback = true;
  options.kernel.area_aware_patches = true;
  options.kernel.prior_depth_patches = true;
  options.kernel.filter_min_num_consistent = 2;
  options.kernel.anchor_share_block = 3;
  RunSettings s = ResolveRunSettings(options, true);
  EXPECT_TRUE(s.kernel.anchor_area_fallback && s.kernel.area_aware_patches &&
              s.kernel.depth_range_from_prior && s.kernel.depth_fitted_normals);
  options.paper_configuration = true;
  s = ResolveRunSettings(options, true);
  EXPECT_FALSE(s.kernel.anchor_area_fallback || s.kernel.area_aware_patches ||
               s.kernel.depth_range_from_prior || s.kernel.prior_depth_patches ||
               s.kernel.depth_fitted_normals);
  EXPECT_EQ(s.kernel.planar_prior_weight, 0.0f);
  EXPECT_EQ(s.kernel.filter_min_num_consistent, kPaperFilterMinConsistentViews);
  EXPECT_EQ(s.kernel.filter_max_cost, kPaperFilterMaxCost);
  EXPECT_NE(options.kernel.filter_max_cost, kPaperFilterMaxCost);
  EXPECT_EQ(s.kernel.cost_anchors, kNumAnchors);  // every anchor, as the paper
  EXPECT_NE(options.kernel.cost_anchors, kNumAnchors);
  EXPECT_EQ(s.kernel.anchor_share_block, 1);  // every pixel searches, as the paper
  EXPECT_FALSE(s.init_from_prior_depth || s.reads_prior_depth);
  // The paper's own components stay as the options say.
  EXPECT_TRUE(s.kernel.edge_aligned_anchors && s.kernel.visibility_aware_anchors);
  EXPECT_TRUE(s.reads_labels);
  options.kernel.edge_aligned_anchors = false;
  EXPECT_FALSE(ResolveRunSettings(options, true).reads_labels);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
