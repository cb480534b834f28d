// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/mono_depth.h"

#include "benchmark/generator/random.h"
#include "colmap/util/logging.h"

#include <algorithm>
#include <cmath>

namespace colmap {
namespace dvp_bench {
namespace {

constexpr double kTwoPi = 6.283185307179586;

std::vector<double> GaussianKernel(const double sigma) {
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<double> kernel(2 * radius + 1);
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i) {
    kernel[i + radius] = std::exp(-0.5 * i * i / (sigma * sigma));
    sum += kernel[i + radius];
  }
  for (double& k : kernel) {
    k /= sum;
  }
  return kernel;
}

// The image convolved with the (odd-sized, centred) kernel along its rows
// (vertical false) or its columns, the border clamped.
std::vector<double> Convolve1D(const std::vector<double>& image,
                               const int width,
                               const int height,
                               const std::vector<double>& kernel,
                               const bool vertical) {
  const int radius = static_cast<int>(kernel.size() / 2);
  std::vector<double> out(image.size());
#pragma omp parallel for schedule(static)
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double sum = 0.0;
      for (int k = -radius; k <= radius; ++k) {
        const int xx = vertical ? x : std::clamp(x + k, 0, width - 1);
        const int yy = vertical ? std::clamp(y + k, 0, height - 1) : y;
        sum += kernel[k + radius] * image[static_cast<size_t>(yy) * width + xx];
      }
      out[static_cast<size_t>(y) * width + x] = sum;
    }
  }
  return out;
}

// Separable blur with clamped borders.
std::vector<double> Blur(const std::vector<double>& image,
                         const int width,
                         const int height,
                         const double sigma) {
  if (sigma <= 0.0) {
    return image;
  }
  const std::vector<double> kernel = GaussianKernel(sigma);
  return Convolve1D(Convolve1D(image, width, height, kernel, /*vertical=*/false),
                    width, height, kernel, /*vertical=*/true);
}

double Bilinear(const std::vector<double>& image,
                const int width,
                const int height,
                double x,
                double y) {
  x = std::clamp(x, 0.0, width - 1.0);
  y = std::clamp(y, 0.0, height - 1.0);
  const int x0 = std::min(static_cast<int>(x), std::max(width - 2, 0));
  const int y0 = std::min(static_cast<int>(y), std::max(height - 2, 0));
  const int x1 = std::min(x0 + 1, width - 1);
  const int y1 = std::min(y0 + 1, height - 1);
  const double fx = x - x0;
  const double fy = y - y0;
  const auto at = [&](int xx, int yy) {
    return image[static_cast<size_t>(yy) * width + xx];
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x1, y0)) +
         fy * ((1 - fx) * at(x0, y1) + fx * at(x1, y1));
}

// A few low-order waves whose amplitudes add up to at most `max_total`.
std::vector<SmoothWave> RandomWaves(Rng* rng, const double max_total) {
  const int count = 4;
  std::vector<SmoothWave> waves(count);
  for (SmoothWave& wave : waves) {
    wave.amplitude = rng->Uniform(0.25, 1.0) * max_total / count;
    wave.fu = rng->Uniform(-1.2, 1.2);
    wave.fv = rng->Uniform(-1.2, 1.2);
    wave.phase = rng->Uniform(0.0, kTwoPi);
  }
  return waves;
}

// Sums of waves on the map grid. cos(x + y) = cos x cos y - sin x sin y
// turns each wave into per-column and per-row tables, which keeps the
// number of cos/sin calls linear in the map size.
class WaveField {
 public:
  WaveField(const std::vector<SmoothWave>& waves,
            const int width,
            const int height) {
    for (const SmoothWave& wave : waves) {
      std::vector<double> cu(width), su(width), cv(height), sv(height);
      for (int u = 0; u < width; ++u) {
        const double x = kTwoPi * wave.fu * (u + 0.5) / width;
        cu[u] = std::cos(x);
        su[u] = std::sin(x);
      }
      for (int v = 0; v < height; ++v) {
        const double y = kTwoPi * wave.fv * (v + 0.5) / height + wave.phase;
        cv[v] = wave.amplitude * std::cos(y);
        sv[v] = wave.amplitude * std::sin(y);
      }
      cos_u_.push_back(std::move(cu));
      sin_u_.push_back(std::move(su));
      cos_v_.push_back(std::move(cv));
      sin_v_.push_back(std::move(sv));
    }
  }

  double operator()(const int u, const int v) const {
    double sum = 0.0;
    for (size_t k = 0; k < cos_u_.size(); ++k) {
      sum += cos_u_[k][u] * cos_v_[k][v] - sin_u_[k][u] * sin_v_[k][v];
    }
    return sum;
  }

 private:
  std::vector<std::vector<double>> cos_u_, sin_u_, cos_v_, sin_v_;
};

}  // namespace

void MonoDepthSize(const int image_width,
                   const int image_height,
                   const int long_side,
                   int* width,
                   int* height) {
  if (image_width >= image_height) {
    *width = long_side;
    *height = std::max(
        1, static_cast<int>(std::lround(static_cast<double>(long_side) *
                                        image_height / image_width)));
  } else {
    *height = long_side;
    *width = std::max(
        1, static_cast<int>(std::lround(static_cast<double>(long_side) *
                                        image_width / image_height)));
  }
}

std::vector<float> RemoveThinStructures(const std::vector<float>& depth,
                                        const std::vector<uint8_t>& thin_mask,
                                        const int width,
                                        const int height) {
  THROW_CHECK_EQ(depth.size(), thin_mask.size());
  std::vector<float> out = depth;
  for (int y = 0; y < height; ++y) {
    const size_t row = static_cast<size_t>(y) * width;
    int x = 0;
    while (x < width) {
      if (thin_mask[row + x] == 0) {
        ++x;
        continue;
      }
      const int begin = x;
      while (x < width && thin_mask[row + x] != 0) ++x;
      // Inverse depth, linear across the gap; one-sided at the borders.
      const float left = begin > 0 ? depth[row + begin - 1] : 0.0f;
      const float right = x < width ? depth[row + x] : 0.0f;
      const double inv_left = left > 0 ? 1.0 / left : (right > 0 ? 1.0 / right : 0);
      const double inv_right = right > 0 ? 1.0 / right : inv_left;
      for (int k = begin; k < x; ++k) {
        const double t = (k - begin + 1.0) / (x - begin + 1.0);
        const double inv = (1 - t) * inv_left + t * inv_right;
        out[row + k] = inv > 0 ? static_cast<float>(1.0 / inv) : 0.0f;
      }
    }
  }
  return out;
}

MonoDepthMap SimulateMonoDepth(const std::vector<float>& depth,
                               const int image_width,
                               const int image_height,
                               const MonoDepthOptions& options) {
  THROW_CHECK_EQ(depth.size(),
                 static_cast<size_t>(image_width) * image_height);
  MonoDepthMap map;
  MonoDepthSize(image_width, image_height, options.long_side, &map.width,
                &map.height);

  std::vector<double> inverse(depth.size());
  double sum = 0.0;
  size_t count = 0;
  for (size_t i = 0; i < depth.size(); ++i) {
    inverse[i] = depth[i] > 0.0f ? 1.0 / depth[i] : 0.0;
    if (depth[i] > 0.0f) {
      sum += inverse[i];
      ++count;
    }
  }
  THROW_CHECK_GT(count, 0u) << "view without any surface";
  map.mean_inverse_depth = sum / count;

  // Blur at image resolution with the sigma that the mono map asks for.
  const double image_per_map = static_cast<double>(image_width) / map.width;
  const std::vector<double> soft =
      Blur(inverse, image_width, image_height,
           options.blur_sigma_px * std::max(1.0, image_per_map));

  Rng rng(options.seed, Stream::kMonoDepth,
          static_cast<uint64_t>(options.view_index));
  map.scale_a = rng.LogUniform(2.0, 20.0);
  // Shifts that keep the output positive everywhere, like DA-V2's.
  map.shift_b = map.scale_a * map.mean_inverse_depth * rng.Uniform(-0.1, 0.3);
  map.gain_waves = RandomWaves(&rng, options.max_gain_distortion);
  map.offset_waves = RandomWaves(&rng, options.max_offset_distortion);
  const uint64_t noise_key = rng.Next();
  // Drawn last, so that maps without drift stay as they were.
  const double drift_angle =
      options.scale_drift > 0.0 ? rng.Uniform(0.0, kTwoPi) : 0.0;
  const double drift_u = options.scale_drift * std::cos(drift_angle);
  const double drift_v = options.scale_drift * std::sin(drift_angle);

  const WaveField gain(map.gain_waves, map.width, map.height);
  const WaveField offset(map.offset_waves, map.width, map.height);
  map.data.resize(static_cast<size_t>(map.width) * map.height);
  const double sx = static_cast<double>(image_width) / map.width;
  const double sy = static_cast<double>(image_height) / map.height;
  for (int v = 0; v < map.height; ++v) {
    for (int u = 0; u < map.width; ++u) {
      const size_t idx = static_cast<size_t>(v) * map.width + u;
      // Array index of the image sample under the map pixel centre.
      const double x = (u + 0.5) * sx - 0.5;
      const double y = (v + 0.5) * sy - 0.5;
      const double s = Bilinear(soft, image_width, image_height, x, y);
      const double drift = drift_u * ((u + 0.5) / map.width - 0.5) +
                           drift_v * ((v + 0.5) / map.height - 0.5);
      const double distorted = s * (1.0 + gain(u, v) + drift) +
                               map.mean_inverse_depth * offset(u, v);
      const double noise = options.noise_rel * map.mean_inverse_depth *
                           HashGaussian(Hash(noise_key, idx));
      map.data[idx] = static_cast<float>(
          map.scale_a * (distorted + noise) + map.shift_b);
    }
  }
  return map;
}

}  // namespace dvp_bench
}  // namespace colmap
