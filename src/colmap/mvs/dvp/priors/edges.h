// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Coarse image edges (Roberts operator) and the dispersed regions they
// leave: the connected areas of non-edge pixels.
#pragma once

#include "colmap/mvs/dvp/util/grid.h"

#include <cstdint>
#include <vector>

namespace colmap {
namespace mvs {
namespace dvp {

struct EdgeOptions {
  double smoothing = 1.0;      // Gaussian sigma in pixels, 0 = none
  double min_threshold = 4.0;  // gray levels (0..255)
  double noise_factor = 4.0;   // multiple of the estimated noise
};

// Separable Gaussian blur with clamped borders.
Grid<float> GaussianSmooth(const Grid<float>& image, double sigma);

// sqrt((I(x,y) - I(x+1,y+1))^2 + (I(x+1,y) - I(x,y+1))^2), borders clamped.
Grid<float> RobertsMagnitude(const Grid<float>& gray);

// max(min_threshold, noise_factor * median(magnitude) / 1.1774): in an image
// that is mostly flat, most magnitudes are noise, and the magnitude of two
// Gaussian components of standard deviation s is Rayleigh distributed with
// median 1.1774 s. Textured images raise the median and so keep only their
// strongest edges, which is what "coarse" edges should be.
double EdgeThreshold(const Grid<float>& magnitude, const EdgeOptions& options);

// 1 where the Roberts magnitude of the smoothed image exceeds the threshold.
Grid<uint8_t> DetectEdges(const Grid<float>& gray, const EdgeOptions& options);

// Connected components (4-neighbourhood, so that a diagonal edge line
// separates) of the non-edge pixels, numbered 0..*num_regions-1 in raster
// order; edge pixels get -1.
Grid<int32_t> DispersedRegions(const Grid<uint8_t>& edges, int* num_regions);

// Splits `pixels` (indices into the grid) into 4-connected components of
// pixels with equal `labels` value. Each component is a list of indices.
std::vector<std::vector<int>> ConnectedComponents(const Grid<int32_t>& labels,
                                                  const std::vector<int>& pixels);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
