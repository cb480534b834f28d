// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Simulated monocular depth that behaves like Depth Anything V2's relative
// output: affine-invariant inverse depth, smooth low-frequency distortion,
// soft edges, a little noise, at the network's own resolution.
#pragma once

#include <cstdint>
#include <vector>

namespace colmap {
namespace dvp_bench {

// One smooth field term amplitude * cos(2 pi (fu u + fv v) + phase), with
// u, v in [0, 1] across the map.
struct SmoothWave {
  double amplitude = 0.0;
  double fu = 0.0;
  double fv = 0.0;
  double phase = 0.0;
};

struct MonoDepthOptions {
  int long_side = 518;
  // Gaussian softening of depth edges, in mono-map pixels.
  double blur_sigma_px = 2.0;
  // Peak relative size of the multiplicative and additive distortions.
  double max_gain_distortion = 0.08;
  double max_offset_distortion = 0.04;
  // Per-pixel noise, relative to the mean inverse depth.
  double noise_rel = 0.004;
  // Extra linear scale drift across the map, edge to edge, in a random
  // direction per view (monocular networks drift with distance and tilt).
  double scale_drift = 0.0;
  uint64_t seed = 0;
  int view_index = 0;
};

// mono(u, v) = a * [ s(u, v) * (1 + G(u, v)) + m * O(u, v) ] + b + noise,
// where s is the blurred inverse GT depth sampled at the map pixel,
// m its mean, G and O sums of SmoothWaves.
struct MonoDepthMap {
  int width = 0;
  int height = 0;
  std::vector<float> data;  // row-major
  double scale_a = 1.0;
  double shift_b = 0.0;
  double mean_inverse_depth = 0.0;
  std::vector<SmoothWave> gain_waves;
  std::vector<SmoothWave> offset_waves;
};

// Map size for an image: long side `long_side`, the image's aspect ratio
// (rounded to whole pixels).
void MonoDepthSize(int image_width,
                   int image_height,
                   int long_side,
                   int* width,
                   int* height);

// The depth a monocular network that misses thin structures would see:
// pixels under `thin_mask` (non-zero) take the inverse depth interpolated
// between the nearest other pixels of their row.
std::vector<float> RemoveThinStructures(const std::vector<float>& depth,
                                        const std::vector<uint8_t>& thin_mask,
                                        int width,
                                        int height);

// `depth` is the row-major GT depth of an image_width x image_height view
// (0 = no surface). Map pixel (u, v) is centred at image point
// ((u + 0.5) * W / w, (v + 0.5) * H / h).
MonoDepthMap SimulateMonoDepth(const std::vector<float>& depth,
                               int image_width,
                               int image_height,
                               const MonoDepthOptions& options);

}  // namespace dvp_bench
}  // namespace colmap
