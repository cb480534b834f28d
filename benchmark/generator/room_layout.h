// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Builds the indoor room of a preset: textureless walls, floor and ceiling;
// textured furniture and posters; thin table legs and a pole; a ramp; a
// column and a sphere; a point light that casts shadows.
#pragma once

#include "benchmark/generator/scene.h"
#include "benchmark/generator/scene_options.h"

namespace colmap {
namespace dvp_bench {

// Deterministic in options.seed; uses options.preset and
// options.texture_strength (a resolved, checked copy).
Scene BuildRoomScene(const SceneOptions& options);

}  // namespace dvp_bench
}  // namespace colmap
