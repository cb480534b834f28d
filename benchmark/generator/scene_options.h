// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Options of the benchmark scene generator and their command-line form.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

namespace colmap {
namespace dvp_bench {

struct SceneOptions {
  // tiny (CI, CPU PatchMatch), small (suite scenes, ~0.4 MP), medium (~1 MP),
  // large (several MP). The preset fixes the defaults of the fields left at
  // 0 or empty below.
  std::string preset = "medium";
  // What stands in the room: "furnished" (table, boxes, ramp, pole, column,
  // posters), "corridor" (a long narrow room with posters, boxes and a
  // standing board), "sparse" (a nearly bare room: one poster, a table with a
  // sphere and a cylinder on it, a standing board in front of a plain wall).
  // Empty: tiny's own room for tiny, else furnished.
  std::string layout;
  // How the views are taken: "walk" (stations 2.2-3.2 m in front of the
  // objects), "closeup" (stations 1.0-1.6 m from a wall, each view mostly
  // wall), "inward" (from near the walls across the room), "corridor" (along
  // the room's long axis). Empty: walk.
  std::string camera_path;
  // Root of the COLMAP dense workspace to write.
  std::string output_path;
  uint64_t seed = 0;

  // 0 = the preset's value.
  int width = 0;
  int height = 0;
  int num_views = 0;
  int points_per_view = 0;  // candidate SfM points sampled per view

  // Relative RMS albedo modulation of the walls, floor and ceiling.
  double texture_strength = 0.01;
  // Ambient share of the light: lower makes cast shadows darker.
  double ambient = 0.15;
  // Gaussian sensor noise, 8-bit grey levels, independent per pixel,
  // channel and image.
  double noise_sigma = 1.5;
  // N in each image's `__auto__, N` line of stereo/patch-match.cfg (capped at
  // num_views - 1).
  int num_sources = 20;
  double fov_deg = 65.0;  // horizontal field of view
  // Rays per pixel = supersample^2 (anti-aliasing).
  int supersample = 2;
  // Gaussian noise on the sparse observations, pixels.
  double keypoint_sigma = 0.0;
  // Long side of the simulated monocular depth maps.
  int mono_long_side = 518;
  // Realistic monocular errors: edge softening (mono-map pixels), peak
  // multiplicative distortion of its low-frequency waves, an extra linear
  // scale drift across the image (relative, edge to edge), and thin
  // structures missing (the background shows through them).
  double mono_blur_px = 2.0;
  double mono_gain_distortion = 0.08;
  double mono_scale_drift = 0.0;
  bool mono_drop_thin = false;
  // Edge length of the deduplication grid of gt/points.ply, metres.
  double gt_voxel_size = 0.005;
  // OpenMP threads; <= 0 = OpenMP's default.
  int num_threads = -1;

  // A copy with every preset-dependent field filled in.
  SceneOptions Resolved() const;
  // Checks a resolved copy; logs the offending option.
  bool Check() const;
};

// Parses `--name value` pairs. Returns false and fills `error` on a bad or
// unknown flag; `*help` is set when --help is given.
bool ParseSceneOptions(int argc,
                       char** argv,
                       SceneOptions* options,
                       bool* help,
                       std::string* error);

void PrintSceneOptionsUsage(std::ostream& stream);

}  // namespace dvp_bench
}  // namespace colmap
