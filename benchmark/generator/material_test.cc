// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/material.h"

#include "benchmark/generator/random.h"

#include <cmath>

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_bench {
namespace {

// texture_strength is documented as the RMS relative albedo modulation.
TEST(Material, PlainModulationHasTheRequestedRms) {
  for (const double strength : {0.004, 0.01, 0.05}) {
    Material m;
    m.pattern = Pattern::kPlain;
    m.color_a = Eigen::Vector3d(0.8, 0.78, 0.74);
    m.amplitude = strength;
    m.seed = 99;
    Rng rng(1, Stream::kTextures);
    double sum = 0.0, sum2 = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p(rng.Uniform(0.0, 5.0), rng.Uniform(0.0, 2.5),
                              0.0);
      const double rel = EvaluateAlbedo(m, p).x() / m.color_a.x() - 1.0;
      sum += rel;
      sum2 += rel * rel;
    }
    const double rms = std::sqrt(sum2 / n - (sum / n) * (sum / n));
    EXPECT_GT(rms, 0.6 * strength) << strength;
    EXPECT_LT(rms, 1.4 * strength) << strength;
  }
}

// Furniture and posters carry strong texture at the centimetre scale (with
// parameters in the middle of the ranges room_layout draws from).
TEST(Material, TexturedPatternsChangeWithinACentimetre) {
  for (const Pattern pattern :
       {Pattern::kNoise, Pattern::kWood, Pattern::kTiles, Pattern::kPoster}) {
    Material m;
    m.pattern = pattern;
    m.color_a = pattern == Pattern::kPoster ? Eigen::Vector3d(0.6, 0.6, 0.55)
                                            : Eigen::Vector3d(0.15, 0.2, 0.3);
    m.color_b = Eigen::Vector3d(0.8, 0.7, 0.6);
    m.period = pattern == Pattern::kWood     ? 0.04
               : pattern == Pattern::kPoster ? 0.06
                                             : 0.1;
    m.amplitude = 0.3;
    m.seed = 5;
    Rng rng(2, Stream::kTextures);
    double mean_change = 0.0;
    const int n = 5000;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p(rng.Uniform(-0.3, 0.3), rng.Uniform(-0.3, 0.3),
                              rng.Uniform(-0.3, 0.3));
      const Eigen::Vector3d q = p + Eigen::Vector3d(0.01, 0.0, 0.0);
      mean_change += std::abs(Luminance(EvaluateAlbedo(m, p)) -
                              Luminance(EvaluateAlbedo(m, q)));
    }
    EXPECT_GT(mean_change / n, 0.02) << PatternName(pattern);
  }
}

}  // namespace
}  // namespace dvp_bench
}  // namespace colmap
