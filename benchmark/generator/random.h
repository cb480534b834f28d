// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Deterministic random numbers for the scene generator.
//
// Every random quantity is derived from the user's seed through fixed-width
// integer arithmetic only, one draw per statement, so a seed gives the same scene on every platform
// and for every thread count: Rng wraps std::mt19937_64 (its output sequence
// is fixed by the C++ standard, unlike the std:: distributions, which are
// implementation-defined), and per-pixel quantities use a counter-based hash
// so they do not depend on the order in which OpenMP visits pixels.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include <Eigen/Core>

namespace colmap {
namespace dvp_bench {

// SplitMix64 finaliser: a bijective, well-mixing 64-bit permutation.
inline uint64_t Mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

inline uint64_t Hash(uint64_t a) { return Mix64(a); }

template <typename... Rest>
inline uint64_t Hash(uint64_t a, uint64_t b, Rest... rest) {
  return Hash(Mix64(a) ^ (b + 0x632be59bd9b4e019ULL), rest...);
}

// Uniform double in [0, 1) from the 53 high bits.
inline double ToUnit(uint64_t bits) {
  return static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0);
}

// Standard normal deviate that is a pure function of `key` (Box-Muller).
inline double HashGaussian(uint64_t key) {
  const double u1 = ToUnit(Mix64(key)) + 1e-300;
  const double u2 = ToUnit(Mix64(key ^ 0xd1b54a32d192ed03ULL));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

// Independent streams for the parts of a scene, so that e.g. adding a view
// does not move the furniture.
enum class Stream : uint64_t {
  kLayout = 1,
  kCameras = 2,
  kSensorNoise = 3,
  kSparse = 4,
  kMonoDepth = 5,
  kTextures = 6,
};

class Rng {
 public:
  Rng(uint64_t seed, Stream stream, uint64_t index = 0)
      : engine_(Hash(seed, static_cast<uint64_t>(stream), index)) {}

  uint64_t Next() { return engine_(); }
  double Uniform() { return ToUnit(engine_()); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Integer in [lo, hi], both inclusive.
  int UniformInt(int lo, int hi) {
    const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
    return lo + static_cast<int>(engine_() % span);
  }
  double Normal(double mean, double sigma) {
    return mean + sigma * HashGaussian(engine_());
  }
  // Components drawn x first: function arguments are evaluated in an
  // unspecified order, so draws never go into one argument list.
  Eigen::Vector3d UniformVector(const Eigen::Vector3d& lo,
                                const Eigen::Vector3d& hi) {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      v(i) = Uniform(lo(i), hi(i));
    }
    return v;
  }
  Eigen::Vector3d UniformVector(const double lo, const double hi) {
    return UniformVector(Eigen::Vector3d::Constant(lo),
                         Eigen::Vector3d::Constant(hi));
  }
  Eigen::Vector2d Normal2(const double sigma) {
    const double x = Normal(0.0, sigma);
    const double y = Normal(0.0, sigma);
    return Eigen::Vector2d(x, y);
  }
  // Uniform sample of [lo, hi] on a log scale.
  double LogUniform(double lo, double hi) {
    return std::exp(Uniform(std::log(lo), std::log(hi)));
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace dvp_bench
}  // namespace colmap
