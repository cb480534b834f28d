// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Colour PNG previews of depth and error maps, and the side-by-side sheet
// (one column per method, a depth row and an error row per view).
//
// Colour map: one fixed ramp, dark violet -> blue -> cyan -> green ->
// yellow -> dark red, for depth (near to far over a given range) and for
// |estimate - GT| (0 to error_max). Black: no estimate. Dark grey: no GT.
#pragma once

#include "scene_io.h"

#include "colmap/sensor/bitmap.h"

#include <utility>
#include <vector>

namespace colmap {
namespace dvp_eval {

// t is clamped to [0, 1].
BitmapColor<uint8_t> RampColor(double t);

// The 2nd and 98th percentiles of the valid depths; (0, 1) when none.
std::pair<double, double> DepthRange(const FloatMap& depth);

// Each renders a width x height tile, sampling the map at the nearest pixel.
Bitmap RenderDepth(const FloatMap& depth,
                   double min_depth,
                   double max_depth,
                   int width,
                   int height);
// estimate may be null (all black where GT is valid).
Bitmap RenderError(const FloatMap* estimate,
                   const FloatMap& gt,
                   double error_max,
                   int width,
                   int height);
// White: textureless GT pixel; grey: textured; dark grey: no GT.
Bitmap RenderMask(const ByteMap& mask,
                  const FloatMap* gt,
                  int width,
                  int height);
Bitmap RenderBlank(int width, int height);

// Tiles laid out row by row with `gap` black pixels between them; rows may
// differ in length (missing cells stay black).
Bitmap ComposeGrid(const std::vector<std::vector<Bitmap>>& rows, int gap);

}  // namespace dvp_eval
}  // namespace colmap
