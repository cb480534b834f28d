// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Surface albedo models: near-uniform paint for the room and strong
// procedural patterns for furniture and posters.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace colmap {
namespace dvp_bench {

enum class Pattern {
  // color_a modulated by (1 + amplitude * noise): walls, floor, ceiling.
  kPlain,
  // High-contrast fractal blend of color_a and color_b.
  kNoise,
  // Wavy bands (wood grain) of color_a/color_b with fine noise.
  kWood,
  // 3D checkerboard of color_a/color_b with noise, tiles of size `period`.
  kTiles,
  // Coloured discs, rectangles and text-like stripes on color_a.
  kPoster,
};

const char* PatternName(Pattern pattern);

struct PosterShape {
  enum Kind { kDisc = 0, kRect = 1, kStripes = 2 };
  Kind kind = kDisc;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();  // disc: radius in x
  Eigen::Vector3d color = Eigen::Vector3d::Zero();
};

struct Material {
  std::string name;
  Pattern pattern = Pattern::kPlain;
  Eigen::Vector3d color_a = Eigen::Vector3d::Constant(0.5);
  Eigen::Vector3d color_b = Eigen::Vector3d::Constant(0.5);
  // Size of the largest pattern feature, metres.
  double period = 0.1;
  // kPlain: relative albedo modulation; others: contrast of the fine noise.
  double amplitude = 0.0;
  uint64_t seed = 0;
  // True for the surfaces that carry (almost) no texture on purpose; they
  // form gt/textureless.
  bool textureless = false;
  std::vector<PosterShape> shapes;  // kPoster only, in the quad's (x, y)
};

// Linear RGB albedo in [0, 1] at `p`, a point in the object's local frame
// (metres). Posters use p.x(), p.y() as their 2D coordinates.
Eigen::Vector3d EvaluateAlbedo(const Material& material,
                               const Eigen::Vector3d& p);

inline double Luminance(const Eigen::Vector3d& rgb) {
  return 0.2126 * rgb.x() + 0.7152 * rgb.y() + 0.0722 * rgb.z();
}

}  // namespace dvp_bench
}  // namespace colmap
