// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// gt/scene.json: everything needed to interpret (or regenerate) a scene.
#pragma once

#include "benchmark/generator/camera_path.h"
#include "benchmark/generator/mono_depth.h"
#include "benchmark/generator/scene.h"
#include "benchmark/generator/scene_options.h"
#include "colmap/scene/reconstruction.h"

#include <string>
#include <vector>

namespace colmap {
namespace dvp_bench {

// Name of face `face` of a shape, e.g. "floor", "+z", "side".
std::string FaceName(const Shape& shape, int face);

std::string SceneJson(const SceneOptions& options,
                      const Scene& scene,
                      const CameraIntrinsics& camera,
                      const std::vector<View>& views,
                      const std::vector<MonoDepthMap>& mono,
                      const Reconstruction& sparse,
                      size_t num_gt_points);

}  // namespace dvp_bench
}  // namespace colmap
