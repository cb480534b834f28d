// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The coarse depth of one image: reading monocular (Depth Anything V2) or
// earlier stereo maps, resampling them to the image, and aligning their
// unknown scale and shift to the SfM points.
//
// Inside the priors, coarse depth is always held as inverse depth `w` (a 3D
// plane is a plane in (x, y, w) whatever the scale and shift of w), with NaN
// marking pixels that have none.
#pragma once

#include "colmap/mvs/dvp/util/grid.h"

#include <string>
#include <vector>

namespace colmap {
namespace mvs {
namespace dvp {

// Reads a single-channel map of floats. The format follows the extension:
//   .npy  NumPy array, dtype <f4 or <f8, shape (H, W), (H, W, 1) or (1, H, W)
//   .pfm  Portable Float Map, grayscale ("Pf"), either byte order
//   .png  16-bit grayscale PNG (raw integer values; 8-bit PNGs are refused,
//         their 256 levels are too coarse for planes)
//   .bin  COLMAP Mat / depth-map format
// Throws std::invalid_argument naming the file when it is missing, unknown,
// corrupt, or holds a NaN or infinite value.
Grid<float> ReadScalarMap(const std::string& path);

// Writers for the same formats (tests, tools). All write atomically; .npy's
// is util/npy_file.h's.
void WritePfm(const std::string& path, const Grid<float>& map);
void WritePng16(const std::string& path, const Grid<uint16_t>& map);

// The monocular map of `image_name` in `folder`: the first existing one of
// <image_name>.<ext> and <image_name without extension>.<ext>, for ext in
// npy, pfm, png, bin in that order. Empty if there is none.
std::string FindMonoDepthFile(const std::string& folder,
                              const std::string& image_name);

// Bilinear resampling (pixel centres aligned) to width x height. The aspect
// ratios must agree up to one pixel of rounding, else std::invalid_argument
// names `path`. A NaN tap makes the output pixel NaN.
Grid<float> ResampleToSize(const Grid<float>& map,
                           int width,
                           int height,
                           const std::string& path);

// What a map's values are.
enum class MapKind { kInverseDepth, kDepth };

// Throws std::invalid_argument naming `path` when the map holds a negative
// value and no positive one: a negated map. Depth is positive, and the
// relative inverse depth of Depth Anything V2 (or MiDaS) is >= 0 and larger
// nearer (the networks end in a ReLU), so neither kind is ever all <= 0
// with a sign; aligned with a positive scale, a negated map would fit only
// by accident (a flat wall) and turn near into far everywhere else. An
// all-zero map is not negated, only empty: its alignment fails and says so.
// A map with some negative values (an affine-invariant map shifted below
// zero) passes: its scale and shift are fitted.
void CheckNotNegated(const Grid<float>& map, MapKind kind, const std::string& path);

// Turns raw map values into inverse depth: inverse-depth maps pass through,
// depth maps become 1/d with d <= 0 invalid (NaN).
Grid<float> ToInverseDepth(const Grid<float>& map, MapKind kind);

// An SfM point seen in the image: pixel position (COLMAP convention, the
// centre of pixel (0, 0) is (0.5, 0.5)) and camera-z depth.
struct DepthObservation {
  double x = 0;
  double y = 0;
  double depth = 0;
};

struct Alignment {
  bool success = false;
  double scale = 1;
  double shift = 0;
  int num_points = 0;   // observations with a valid map value
  int num_inliers = 0;
  // Median |s * w_raw + t - 1/z| / (1/z) over the inliers.
  double median_residual = 0;
};

// Robustly fits 1/z = scale * w + shift (RANSAC over point pairs, then
// iteratively reweighted least squares on the inliers, in relative
// inverse-depth residuals). Fails when fewer than `min_points` observations
// have a map value or no fit with scale > 0 exists. Deterministic.
Alignment AlignToPoints(const Grid<float>& inverse_depth,
                        const std::vector<DepthObservation>& points,
                        int min_points,
                        double inlier_threshold,
                        int iterations = 500);

// w' = scale * w + shift, with w' <= 0 (beyond infinity) made invalid.
Grid<float> ApplyAlignment(const Grid<float>& inverse_depth,
                           const Alignment& alignment);

// Depth map from inverse depth: 1/w, and 0 where w is invalid.
Grid<float> InverseToDepth(const Grid<float>& inverse_depth);

// Value at a continuous pixel-index position (centre of pixel (0, 0) at
// (0, 0)), bilinear; NaN outside or next to an invalid pixel.
float SampleBilinear(const Grid<float>& map, double x, double y);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
