// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Procedural solid noise used for surface textures.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace colmap {
namespace dvp_bench {

// Smooth lattice value noise in [-1, 1] with unit lattice spacing. The fade
// curve has continuous first and second derivatives, so textures have no
// visible lattice creases.
double ValueNoise3(const Eigen::Vector3d& p, uint64_t seed);

// Sum of `octaves` value-noise layers; the first has feature size
// `base_period` (metres), each next one half of it with amplitude times
// `persistence`. The result is normalised by the sum of the amplitudes, so
// it lies in [-1, 1] (standard deviation roughly 0.25-0.35).
double FractalNoise3(const Eigen::Vector3d& p,
                     double base_period,
                     int octaves,
                     double persistence,
                     uint64_t seed);

}  // namespace dvp_bench
}  // namespace colmap
