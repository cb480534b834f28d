// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Ray casts one view: the 8-bit image and its ground-truth maps.
#pragma once

#include "benchmark/generator/camera_path.h"
#include "benchmark/generator/scene.h"

#include <cstdint>
#include <vector>

namespace colmap {
namespace dvp_bench {

struct RenderOptions {
  int supersample = 2;       // supersample^2 rays per pixel
  double noise_sigma = 1.5;  // grey levels
  uint64_t seed = 0;
  int view_index = 0;        // decorrelates the noise of the views
};

// All maps are row-major, pixel (col, row) at index row * width + col. The
// ground truth describes the ray through the pixel centre
// (col + 0.5, row + 0.5); the image averages the supersampled rays.
struct RenderedView {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;          // 3 interleaved channels
  std::vector<float> depth;          // camera z, metres; 0 = no surface
  std::vector<float> normals;        // camera frame, channel-planar (3 planes)
  std::vector<float> segments;       // segment id; 0 = no surface
  std::vector<uint8_t> textureless;  // 255 on textureless surfaces
};

// Tone curve from linear radiance to display value in [0, 1]: exposure
// with a soft shoulder, then the sRGB-like gamma. Identical for all views,
// so photo-consistency holds.
double ToneMap(double radiance);

RenderedView RenderView(const Scene& scene,
                        const CameraIntrinsics& camera,
                        const View& view,
                        const RenderOptions& options);

}  // namespace dvp_bench
}  // namespace colmap
