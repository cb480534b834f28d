// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// A workspace's sparse model as dense stereo needs it: each image's name and
// geometry, each point's position and the images of its track, in a few
// bytes per observation. Reconstruction (and COLMAP's mvs::Model, which
// builds one) keeps every keypoint and track element as objects, several
// times the size of the files; this reads binary models streaming, one
// entry at a time, and keeps nothing of the keypoints.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "colmap/scene/reconstruction.h"

namespace colmap {
namespace mvs {
namespace dvp {

// The view indices of all tracks, the largest part of a model: two bytes
// each while every index is below 65,536, four from the first one above.
class TrackViews {
 public:
  void reserve(size_t n) { low_.reserve(n); }
  void push_back(int view);
  size_t size() const { return low_.size(); }
  int operator[](size_t e) const {
    return high_.empty() ? low_[e] : (static_cast<int>(high_[e]) << 16) | low_[e];
  }
  bool operator==(const TrackViews& other) const;

 private:
  std::vector<uint16_t> low_;
  std::vector<uint16_t> high_;  // empty until an index needs it
};

struct CompactSparseModel {
  // One registered image, its matrices in float and row-major as mvs::Model
  // makes them for mvs::Image (K of its camera, R and T of cam_from_world).
  struct View {
    std::string name;
    size_t width = 0, height = 0;
    float K[9] = {};
    float R[9] = {};
    float T[3] = {};
  };
  // In the order of the images file: the indices mvs::Model gives them.
  std::vector<View> views;
  // x, y, z of each point, in float as mvs::Model keeps them.
  std::vector<float> xyz;
  // The track of point p: track_views[track_begin[p] .. track_begin[p + 1]),
  // view indices, an image seeing a point twice listed twice (as COLMAP's
  // tracks do). track_begin has one entry more than there are points.
  std::vector<size_t> track_begin{0};
  TrackViews track_views;

  // What the priors fit their coarse depth to, kept only when the reader is
  // asked for it, in double as Reconstruction keeps it (the priors' outputs
  // are those of its values): per view its image id, camera and pose, and
  // its keypoints that observe a point, in the images file's order.
  struct Observation {
    double x = 0, y = 0;  // the keypoint
    uint32_t point = 0;   // the point's index: xyz[3 * point], point_xyz[point]
  };
  struct ViewObservations {
    image_t image_id = kInvalidImageId;
    double focal_x = 0, focal_y = 0, principal_x = 0, principal_y = 0;
    Rigid3d cam_from_world;
    std::vector<Observation> observations;
  };
  // Empty, or one entry per view and per point.
  std::vector<ViewObservations> view_observations;
  std::vector<Eigen::Vector3d> point_xyz;

  size_t NumPoints() const { return track_begin.size() - 1; }
};

// Which parts of the model a reader keeps: the geometry dense stereo needs,
// or that and the observations the priors need.
enum class SparseModelParts { kGeometry, kWithObservations };

// Reads the model in `sparse_dir` (binary if all three .bin files exist,
// else text, as Reconstruction::Read) with the checks of ReadSparseModel:
// a file that is truncated, has bytes after its last entry, or lists an id
// twice, an image of a camera that cameras lacks, an observation of a point
// that points3D lacks and a track element of an image that images lacks
// throw std::invalid_argument naming the file. Binary files are read
// entry by entry; text ones through ReadSparseModel. The one reader of a
// workspace's model: both commands read it through it.
CompactSparseModel ReadCompactSparseModel(
    const std::string& sparse_dir, SparseModelParts parts = SparseModelParts::kGeometry);

// The registered images in RegImageIds' order and the points in Points3D's,
// as mvs::Model reads a Reconstruction.
CompactSparseModel CompactFromReconstruction(
    const Reconstruction& reconstruction, SparseModelParts parts = SparseModelParts::kGeometry);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
