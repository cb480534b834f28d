// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/renderer.h"

#include "benchmark/generator/random.h"

#include <algorithm>
#include <cmath>

namespace colmap {
namespace dvp_bench {

double ToneMap(const double radiance) {
  const double exposed = 1.0 - std::exp(-1.2 * std::max(radiance, 0.0));
  return std::pow(exposed, 1.0 / 2.2);
}

RenderedView RenderView(const Scene& scene,
                        const CameraIntrinsics& camera,
                        const View& view,
                        const RenderOptions& options) {
  const int width = camera.width;
  const int height = camera.height;
  const size_t num_pixels = static_cast<size_t>(width) * height;
  RenderedView out;
  out.width = width;
  out.height = height;
  out.rgb.assign(3 * num_pixels, 0);
  out.depth.assign(num_pixels, 0.0f);
  out.normals.assign(3 * num_pixels, 0.0f);
  out.segments.assign(num_pixels, 0.0f);
  out.textureless.assign(num_pixels, 0);

  const int ss = options.supersample;
  const double inv_samples = 1.0 / (ss * ss);
  const uint64_t noise_key =
      Hash(options.seed, static_cast<uint64_t>(Stream::kSensorNoise),
           static_cast<uint64_t>(options.view_index));

  // Rows are independent and every random value is a hash of its pixel, so
  // the result does not depend on the schedule.
#pragma omp parallel for schedule(dynamic, 2)
  for (int row = 0; row < height; ++row) {
    SurfacePoint surface;
    for (int col = 0; col < width; ++col) {
      const size_t idx = static_cast<size_t>(row) * width + col;

      double depth_per_distance = 0.0;
      const Ray center_ray =
          view.ImageRay(camera, col + 0.5, row + 0.5, &depth_per_distance);
      if (scene.Trace(center_ray, 0.0, 1e30, &surface)) {
        out.depth[idx] = static_cast<float>(surface.t * depth_per_distance);
        const Eigen::Vector3d n_cam = view.rotation * surface.normal;
        for (int c = 0; c < 3; ++c) {
          out.normals[c * num_pixels + idx] = static_cast<float>(n_cam(c));
        }
        out.segments[idx] = static_cast<float>(surface.segment_id);
        out.textureless[idx] = scene.IsTextureless(surface) ? 255 : 0;
      }

      Eigen::Vector3d color = Eigen::Vector3d::Zero();
      for (int sy = 0; sy < ss; ++sy) {
        for (int sx = 0; sx < ss; ++sx) {
          const Ray ray = view.ImageRay(camera, col + (sx + 0.5) / ss,
                                        row + (sy + 0.5) / ss, nullptr);
          if (scene.Trace(ray, 0.0, 1e30, &surface)) {
            const Eigen::Vector3d radiance = scene.Radiance(surface);
            for (int c = 0; c < 3; ++c) {
              color(c) += ToneMap(radiance(c));
            }
          }
        }
      }
      color *= inv_samples;
      for (int c = 0; c < 3; ++c) {
        const double noise =
            options.noise_sigma * HashGaussian(Hash(noise_key, idx, c));
        const double value = std::round(255.0 * color(c) + noise);
        out.rgb[3 * idx + c] =
            static_cast<uint8_t>(std::clamp(value, 0.0, 255.0));
      }
    }
  }
  return out;
}

}  // namespace dvp_bench
}  // namespace colmap
