// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// What the evaluator reads from a scene or a COLMAP dense workspace:
// the views (cameras and poses of the sparse model), depth/normal maps in
// COLMAP's Mat format, 8-bit masks, and the view pairs of patch-match.cfg.
#pragma once

#include "colmap/mvs/mat.h"
#include "colmap/scene/camera.h"
#include "colmap/geometry/rigid3.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace colmap {
namespace dvp_eval {

using FloatMap = mvs::Mat<float>;
using ByteMap = mvs::Mat<uint8_t>;

// A posed pinhole view. Pixel (col, row) samples the image point (col, row),
// the convention of COLMAP's MVS code (patch_match, stereo_fusion), so that
// back-projected maps match the fused cloud.
class View {
 public:
  View(std::string name, Camera camera, const Rigid3d& cam_from_world);

  const std::string& Name() const { return name_; }
  int Width() const { return static_cast<int>(camera_.width); }
  int Height() const { return static_cast<int>(camera_.height); }

  // The same view for a map of another size (COLMAP's max_image_size).
  View Resized(int width, int height) const;

  Eigen::Vector3d PixelToWorld(double col, double row, double depth) const;
  // Image point and camera depth (z) of a world point; z <= 0 is behind.
  Eigen::Vector3d WorldToPixel(const Eigen::Vector3d& world) const;
  Eigen::Vector3d Center() const;
  Eigen::Vector3d ViewingDirection() const;

 private:
  std::string name_;
  Camera camera_;
  Rigid3d cam_from_world_;
  Rigid3d world_from_cam_;
};

struct SceneViews {
  // Registered images, sorted by name.
  std::vector<View> views;
  // Per view, the views sorted by how many sparse points they share with
  // it (only those sharing any).
  std::vector<std::vector<int>> covisible;
  // Per view, the 2nd and 98th percentile camera depth of the sparse points
  // it observes: a method-independent colour range for real scenes.
  // (0, 0) when the view observes fewer than 10 points.
  std::vector<std::pair<double, double>> sparse_depth_range;
};

// Reads a COLMAP model (binary or text) from `sparse_path`.
SceneViews ReadSceneViews(const std::string& sparse_path);

// Index of the view called `name`, or -1.
int FindView(const std::vector<View>& views, const std::string& name);

// Up to num_neighbors source views per view: the explicit source lists of
// patch-match.cfg where it names them (what the method matched against),
// else the most covisible views, else the nearest camera centres among
// views looking the same way.
std::vector<std::vector<int>> SelectNeighbors(
    const SceneViews& scene_views,
    const std::string& patch_match_cfg_path,
    int num_neighbors);

// COLMAP Mat files (`W&H&D&` then float32 LE), read by colmap_dvp_util's
// strict ReadMatFile (a truncated or padded file throws naming it); nullopt
// if `path` is absent.
std::optional<FloatMap> ReadFloatMapIfExists(const std::string& path);
FloatMap ReadFloatMap(const std::string& path);

// 8-bit grey PNG; nullopt if absent.
std::optional<ByteMap> ReadMaskIfExists(const std::string& path);

// A depth the maps count: positive and finite (0 marks no depth).
inline bool IsValidDepth(const float depth) { return depth > 0.0f && std::isfinite(depth); }

// Nearest sample of `map` for pixel (col, row) of a grid of width x height
// covering the same view, in the pixel convention of View.
inline float SampleNearest(const FloatMap& map,
                           int width,
                           int height,
                           int col,
                           int row,
                           int slice = 0) {
  const int map_width = static_cast<int>(map.GetWidth());
  const int map_height = static_cast<int>(map.GetHeight());
  int x = col;
  int y = row;
  if (map_width != width) {
    x = static_cast<int>(static_cast<double>(col) * map_width / width + 0.5);
  }
  if (map_height != height) {
    y = static_cast<int>(static_cast<double>(row) * map_height / height + 0.5);
  }
  x = x < 0 ? 0 : (x >= map_width ? map_width - 1 : x);
  y = y < 0 ? 0 : (y >= map_height ? map_height - 1 : y);
  return map.Get(y, x, slice);
}

}  // namespace dvp_eval
}  // namespace colmap
