// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/prior_options.h"

#include <functional>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

TEST(DvpPriorOptions, DefaultsAreThePapersAndValid) {
  const DvpPriorOptions options;
  EXPECT_TRUE(options.Check());
  EXPECT_EQ(options.min_region_size, 300);
  EXPECT_DOUBLE_EQ(options.sigma, 0.5);
  EXPECT_DOUBLE_EQ(options.gamma, 1.2);
  EXPECT_DOUBLE_EQ(options.kappa, 0.7);
  EXPECT_DOUBLE_EQ(options.delta, 0.8);
  EXPECT_DOUBLE_EQ(options.epsilon, 0.005);
  EXPECT_TRUE(options.erosion);
  EXPECT_TRUE(options.dilation);
  EXPECT_TRUE(options.filtering);
  EXPECT_DOUBLE_EQ(options.InlierThreshold(), options.delta);
}

TEST(DvpPriorOptions, RejectsInvalidValues) {
  const auto rejected = [](const std::function<void(DvpPriorOptions*)>& set) {
    DvpPriorOptions options;
    set(&options);
    return !options.Check();
  };
  EXPECT_TRUE(rejected([](DvpPriorOptions* o) { o->mono_depth_type = "disp"; }));
  EXPECT_TRUE(rejected([](DvpPriorOptions* o) { o->coarse_depth_source = "x"; }));
  EXPECT_TRUE(rejected([](DvpPriorOptions* o) { o->min_region_size = 0; }));
  EXPECT_TRUE(rejected([](DvpPriorOptions* o) { o->sigma = 1.5; }));
  EXPECT_TRUE(rejected([](DvpPriorOptions* o) { o->kappa = -0.1; }));
  EXPECT_TRUE(rejected([](DvpPriorOptions* o) { o->delta = 0; }));
  EXPECT_TRUE(rejected([](DvpPriorOptions* o) { o->epsilon = 0; }));
  EXPECT_TRUE(rejected([](DvpPriorOptions* o) { o->num_threads = 0; }));
  EXPECT_TRUE(rejected([](DvpPriorOptions* o) { o->min_alignment_points = 1; }));
  EXPECT_FALSE(rejected([](DvpPriorOptions* o) { o->coarse_depth_source = "depth_maps"; }));
  EXPECT_FALSE(rejected([](DvpPriorOptions* o) { o->mono_depth_type = "depth"; }));
}

TEST(DvpPriorOptions, InlierThresholdFallsBackToDelta) {
  DvpPriorOptions options;
  options.delta = 1.5;
  EXPECT_DOUBLE_EQ(options.InlierThreshold(), 1.5);
  options.inlier_threshold = 0.3;
  EXPECT_DOUBLE_EQ(options.InlierThreshold(), 0.3);
}

TEST(DvpPriorOptions, MonoDepthDirDefaultsToTheWorkspacesFolder) {
  DvpPriorOptions options;
  EXPECT_EQ(options.MonoDepthDir("/data/dense"), "/data/dense/mono_depth");
  options.mono_depth_path = "/elsewhere/mono";
  EXPECT_EQ(options.MonoDepthDir("/data/dense"), "/elsewhere/mono");
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
