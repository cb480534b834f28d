// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Writes a complete synthetic COLMAP dense workspace with ground truth.
//
// Layout under options.output_path (<name> = image name, "view_000.png";
// <stem> = name without extension):
//   images/<name>                       8-bit RGB PNG
//   sparse/{cameras,images,points3D}.bin
//   stereo/patch-match.cfg, stereo/fusion.cfg
//   stereo/{depth_maps,normal_maps,consistency_graphs}/   (empty)
//   gt/depth_maps/<name>.bin            COLMAP Mat, W&H&1&, camera z
//   gt/normal_maps/<name>.bin           COLMAP Mat, W&H&3&, camera frame
//   gt/segments/<name>.bin              COLMAP Mat, W&H&1&, segment id
//   gt/textureless/<name>.png           8-bit mask, 255 = textureless
//   gt/points.ply                       float x y z nx ny nz
//   gt/scene.json                       written last: the run is complete
//   mono_depth/<stem>.npy               float32 (h, w) relative inverse depth
#pragma once

#include "benchmark/generator/scene_options.h"

#include <cstddef>

namespace colmap {
namespace dvp_bench {

struct GenerationSummary {
  int num_images = 0;
  size_t num_points3D = 0;
  size_t min_points3D_per_image = 0;
  size_t num_gt_points = 0;
};

// Resolves and checks the options (throws on invalid ones), then renders
// and writes the workspace.
GenerationSummary GenerateScene(const SceneOptions& options);

}  // namespace dvp_bench
}  // namespace colmap
