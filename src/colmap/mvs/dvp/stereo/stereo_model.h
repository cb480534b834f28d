// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The sparse model as dvp_patch_match_stereo keeps it for a whole run: per
// image its name, its mvs::Image (path, size, K, R, T), its depth range and
// the images it overlaps, and nothing of the points. Both are computed as
// COLMAP 3.10's mvs::Model computes them (ComputeDepthRanges,
// ComputeSharedPoints, ComputeTriangulationAngles with the 75th
// percentile), to the bit, but one reference image at a time: mvs::Model
// keeps every triangulation angle of every image pair at once, memory that
// grows with the sum of the squared track lengths.
#pragma once

#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "colmap/mvs/dvp/util/compact_sparse_model.h"
#include "colmap/mvs/image.h"
#include "colmap/mvs/model.h"

namespace colmap {
namespace mvs {
namespace dvp {

// An image that shares sparse points with another.
struct ImageOverlap {
  int image_idx = -1;
  // Pairs of observations of a point, one in each image (mvs::Model's
  // ComputeSharedPoints).
  int num_shared_points = 0;
  // The 75th percentile of their triangulation angles, radians.
  float triangulation_angle = 0;
};

class StereoModel {
 public:
  StereoModel() = default;
  // The images of `model` under images_dir/<name>.
  StereoModel(const CompactSparseModel& model, const std::string& images_dir);
  // PMVS workspaces, which COLMAP's reader knows.
  explicit StereoModel(const Model& model);

  // The workspace's model as patch_match_stereo reads it: COLMAP format
  // through ReadCompactSparseModel (checked; binary streaming), PMVS
  // through mvs::Model.
  static StereoModel Read(const std::string& workspace_path, const std::string& format);

  size_t NumImages() const { return images_.size(); }
  const Image& GetImage(int image_idx) const { return images_.at(image_idx); }
  const std::string& ImageName(int image_idx) const { return names_.at(image_idx); }
  // -1 when no image has that name (the first, if several have).
  int FindImage(const std::string& name) const;
  // Downsizes every image's camera to at most max_size x max_size.
  void Downsize(int max_size);

  // mvs::Model::ComputeDepthRanges: (-1, -1) for an image without points.
  const std::vector<std::pair<float, float>>& DepthRanges() const { return depth_ranges_; }
  // The images an image shares points with, by increasing index.
  const std::vector<ImageOverlap>& Overlaps(int image_idx) const {
    return overlaps_.at(image_idx);
  }

 private:
  // The depth ranges and overlaps from the points and tracks of `points`
  // (its views are the images_ already read).
  struct OverlapScratch;
  void ComputeFromPoints(const CompactSparseModel& points);
  // Image r's depth range and overlaps from its `num` points.
  void ComputeImage(const CompactSparseModel& points, size_t r, const uint32_t* points_of_image,
                    size_t num, OverlapScratch* scratch);

  std::vector<std::string> names_;
  std::unordered_map<std::string, int> name_to_idx_;
  std::vector<Image> images_;
  std::vector<std::pair<float, float>> depth_ranges_;
  std::vector<std::vector<ImageOverlap>> overlaps_;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
