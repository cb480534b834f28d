// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/material.h"

#include "benchmark/generator/noise.h"

#include <algorithm>
#include <cmath>

namespace colmap {
namespace dvp_bench {
namespace {

Eigen::Vector3d Mix(const Eigen::Vector3d& a,
                    const Eigen::Vector3d& b,
                    double t) {
  t = std::clamp(t, 0.0, 1.0);
  return a + t * (b - a);
}

// Maps fractal noise (std ~0.3) to a blend weight that uses the full range,
// so every patch of a textured surface has strong contrast.
double Contrast(double noise, double gain) {
  return 0.5 + 0.5 * std::tanh(gain * noise);
}

Eigen::Vector3d Plain(const Material& m, const Eigen::Vector3d& p) {
  // Low-frequency octaves dominate: across a PatchMatch window the
  // modulation is then nearly constant, far below the sensor noise.
  const double n = FractalNoise3(p, 0.4, 5, 0.6, m.seed);
  return m.color_a * (1.0 + m.amplitude * 3.0 * n);
}

Eigen::Vector3d NoisePattern(const Material& m, const Eigen::Vector3d& p) {
  const double coarse = FractalNoise3(p, m.period, 6, 0.72, m.seed);
  const double fine = FractalNoise3(p, 0.02, 2, 0.6, m.seed + 17);
  const Eigen::Vector3d base = Mix(m.color_a, m.color_b, Contrast(coarse, 5.0));
  return base * (1.0 + m.amplitude * 2.0 * fine);
}

Eigen::Vector3d WoodPattern(const Material& m, const Eigen::Vector3d& p) {
  const double warp = FractalNoise3(p, 0.3, 3, 0.5, m.seed);
  const double phase = (p.x() + 0.15 * warp) / m.period;
  const double bands = 0.5 + 0.5 * std::sin(6.283185307179586 * phase);
  const double grain = FractalNoise3(p, 0.03, 4, 0.7, m.seed + 5);
  const Eigen::Vector3d base = Mix(m.color_a, m.color_b, bands * bands);
  return base * (1.0 + m.amplitude * 2.5 * grain);
}

Eigen::Vector3d TilePattern(const Material& m, const Eigen::Vector3d& p) {
  const long parity = static_cast<long>(std::floor(p.x() / m.period)) +
                      static_cast<long>(std::floor(p.y() / m.period)) +
                      static_cast<long>(std::floor(p.z() / m.period));
  const double n = FractalNoise3(p, 0.05, 4, 0.7, m.seed);
  const Eigen::Vector3d base = (parity & 1) ? m.color_a : m.color_b;
  return base * (1.0 + m.amplitude * 2.5 * n);
}

bool InsideShape(const PosterShape& s, const Eigen::Vector2d& q) {
  const Eigen::Vector2d d = q - s.center;
  switch (s.kind) {
    case PosterShape::kDisc:
      return d.squaredNorm() <= s.half_size.x() * s.half_size.x();
    case PosterShape::kRect:
      return std::abs(d.x()) <= s.half_size.x() &&
             std::abs(d.y()) <= s.half_size.y();
    case PosterShape::kStripes: {
      if (std::abs(d.x()) > s.half_size.x() ||
          std::abs(d.y()) > s.half_size.y()) {
        return false;
      }
      // Text-like lines: 1.2 cm rows, 60 % ink.
      const double row = (d.y() + s.half_size.y()) / 0.012;
      return row - std::floor(row) < 0.6;
    }
  }
  return false;
}

Eigen::Vector3d PosterPattern(const Material& m, const Eigen::Vector3d& p) {
  const Eigen::Vector2d q = p.head<2>();
  Eigen::Vector3d color = m.color_a;
  for (const PosterShape& shape : m.shapes) {
    if (InsideShape(shape, q)) {
      color = shape.color;
    }
  }
  const double photo = FractalNoise3(p, m.period, 5, 0.75, m.seed);
  return color * (1.0 + m.amplitude * 3.0 * photo);
}

}  // namespace

const char* PatternName(const Pattern pattern) {
  switch (pattern) {
    case Pattern::kPlain:
      return "plain";
    case Pattern::kNoise:
      return "noise";
    case Pattern::kWood:
      return "wood";
    case Pattern::kTiles:
      return "tiles";
    case Pattern::kPoster:
      return "poster";
  }
  return "unknown";
}

Eigen::Vector3d EvaluateAlbedo(const Material& material,
                               const Eigen::Vector3d& p) {
  Eigen::Vector3d albedo = material.color_a;
  switch (material.pattern) {
    case Pattern::kPlain:
      albedo = Plain(material, p);
      break;
    case Pattern::kNoise:
      albedo = NoisePattern(material, p);
      break;
    case Pattern::kWood:
      albedo = WoodPattern(material, p);
      break;
    case Pattern::kTiles:
      albedo = TilePattern(material, p);
      break;
    case Pattern::kPoster:
      albedo = PosterPattern(material, p);
      break;
  }
  return albedo.cwiseMax(0.02).cwiseMin(0.95);
}

}  // namespace dvp_bench
}  // namespace colmap
