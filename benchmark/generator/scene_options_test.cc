// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/scene_options.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_bench {
namespace {

bool Parse(std::vector<std::string> args,
           SceneOptions* options,
           std::string* error) {
  args.insert(args.begin(), "dvp_make_scene");
  std::vector<char*> argv;
  for (std::string& arg : args) {
    argv.push_back(arg.data());
  }
  bool help = false;
  return ParseSceneOptions(static_cast<int>(argv.size()), argv.data(), options,
                           &help, error);
}

TEST(SceneOptions, ParsesFlagsAndFillsPresetDefaults) {
  SceneOptions options;
  std::string error;
  ASSERT_TRUE(Parse({"--preset", "tiny", "--output_path", "/tmp/x", "--seed",
                     "42", "--noise_sigma=0.5", "--num_views", "5"},
                    &options, &error))
      << error;
  const SceneOptions resolved = options.Resolved();
  EXPECT_EQ(resolved.preset, "tiny");
  EXPECT_EQ(resolved.seed, 42u);
  EXPECT_EQ(resolved.noise_sigma, 0.5);
  EXPECT_EQ(resolved.num_views, 5);
  EXPECT_EQ(resolved.width, 200);
  EXPECT_EQ(resolved.height, 150);
  EXPECT_TRUE(resolved.Check());
}

TEST(SceneOptions, RejectsUnknownFlagsAndBadValues) {
  SceneOptions options;
  std::string error;
  EXPECT_FALSE(Parse({"--colour", "red"}, &options, &error));
  EXPECT_NE(error.find("--colour"), std::string::npos);
  EXPECT_NE(error.find("--texture_strength"), std::string::npos);
  EXPECT_FALSE(Parse({"--width", "12x"}, &options, &error));
  EXPECT_FALSE(Parse({"--seed", "-1"}, &options, &error));
  EXPECT_FALSE(Parse({"--width"}, &options, &error));
}

TEST(SceneOptions, CheckRejectsInvalidSettings) {
  SceneOptions options;
  options.output_path = "/tmp/x";
  EXPECT_TRUE(options.Resolved().Check());
  options.preset = "huge";
  EXPECT_FALSE(options.Resolved().Check());
  options.preset = "tiny";
  options.num_views = 2;
  EXPECT_FALSE(options.Resolved().Check());
  options.num_views = 0;
  options.output_path.clear();
  EXPECT_FALSE(options.Resolved().Check());
}

TEST(SceneOptions, SuiteOptionsParseAndCheck) {
  SceneOptions options;
  std::string error;
  ASSERT_TRUE(Parse({"--preset", "small", "--output_path", "/tmp/x",
                     "--layout", "corridor", "--camera_path", "corridor",
                     "--ambient", "0.05", "--mono_scale_drift", "0.3",
                     "--mono_drop_thin", "1", "--mono_blur_px", "5"},
                    &options, &error))
      << error;
  const SceneOptions resolved = options.Resolved();
  EXPECT_EQ(resolved.width, 768);
  EXPECT_EQ(resolved.layout, "corridor");
  EXPECT_EQ(resolved.camera_path, "corridor");
  EXPECT_EQ(resolved.ambient, 0.05);
  EXPECT_TRUE(resolved.mono_drop_thin);
  EXPECT_TRUE(resolved.Check());
  EXPECT_FALSE(Parse({"--mono_drop_thin", "2"}, &options, &error));

  SceneOptions defaults;
  defaults.output_path = "/tmp/x";
  EXPECT_EQ(defaults.Resolved().layout, "furnished");
  EXPECT_EQ(defaults.Resolved().camera_path, "walk");
  defaults.preset = "tiny";
  EXPECT_EQ(defaults.Resolved().layout, "tiny");

  SceneOptions bad = resolved;
  bad.layout = "castle";
  EXPECT_FALSE(bad.Check());
  bad = resolved;
  bad.camera_path = "drone";
  EXPECT_FALSE(bad.Check());
  bad = resolved;
  bad.layout = "tiny";  // tiny's room only with the tiny preset
  EXPECT_FALSE(bad.Check());
}

}  // namespace
}  // namespace dvp_bench
}  // namespace colmap
