// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/noise.h"

#include "benchmark/generator/random.h"

#include <cmath>

namespace colmap {
namespace dvp_bench {
namespace {

inline double Fade(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

// One mixing round per lattice point: the odd multipliers spread the
// coordinates over all bits before the mixer; textures need no more.
inline double Lattice(int64_t x, int64_t y, int64_t z, uint64_t seed) {
  const uint64_t h = Mix64(seed ^ (static_cast<uint64_t>(x) * 0x9e3779b97f4a7c15ULL) ^
                           (static_cast<uint64_t>(y) * 0xc2b2ae3d27d4eb4fULL) ^
                           (static_cast<uint64_t>(z) * 0x165667b19e3779f9ULL));
  return 2.0 * ToUnit(h) - 1.0;
}

}  // namespace

double ValueNoise3(const Eigen::Vector3d& p, const uint64_t seed) {
  const double fx = std::floor(p.x());
  const double fy = std::floor(p.y());
  const double fz = std::floor(p.z());
  const int64_t x0 = static_cast<int64_t>(fx);
  const int64_t y0 = static_cast<int64_t>(fy);
  const int64_t z0 = static_cast<int64_t>(fz);
  const double u = Fade(p.x() - fx);
  const double v = Fade(p.y() - fy);
  const double w = Fade(p.z() - fz);

  double c[2][2];
  for (int dz = 0; dz < 2; ++dz) {
    for (int dy = 0; dy < 2; ++dy) {
      const double a = Lattice(x0, y0 + dy, z0 + dz, seed);
      const double b = Lattice(x0 + 1, y0 + dy, z0 + dz, seed);
      c[dz][dy] = a + u * (b - a);
    }
  }
  const double e0 = c[0][0] + v * (c[0][1] - c[0][0]);
  const double e1 = c[1][0] + v * (c[1][1] - c[1][0]);
  return e0 + w * (e1 - e0);
}

double FractalNoise3(const Eigen::Vector3d& p,
                     const double base_period,
                     const int octaves,
                     const double persistence,
                     const uint64_t seed) {
  double sum = 0.0;
  double norm = 0.0;
  double amplitude = 1.0;
  double frequency = 1.0 / base_period;
  for (int octave = 0; octave < octaves; ++octave) {
    // A per-octave offset keeps the lattices of the octaves from lining up
    // (aligned lattices show as a grid).
    const uint64_t octave_seed = Hash(seed, static_cast<uint64_t>(octave));
    const Eigen::Vector3d offset(ToUnit(Hash(octave_seed, 1)) * 97.0,
                                 ToUnit(Hash(octave_seed, 2)) * 97.0,
                                 ToUnit(Hash(octave_seed, 3)) * 97.0);
    sum += amplitude * ValueNoise3(p * frequency + offset, octave_seed);
    norm += amplitude;
    amplitude *= persistence;
    frequency *= 2.0;
  }
  return sum / norm;
}

}  // namespace dvp_bench
}  // namespace colmap
