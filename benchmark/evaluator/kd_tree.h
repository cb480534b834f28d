// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Exact nearest-neighbour distances in 3D for the cloud metrics. A kd-tree
// rather than a hash grid because the tolerances span 1 cm to 50 cm: one
// grid cell size cannot suit both ends.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace colmap {
namespace dvp_eval {

class KdTree {
 public:
  explicit KdTree(std::vector<Eigen::Vector3f> points);

  size_t Size() const { return points_.size(); }

  // Euclidean distance from `query` to the closest point, or +infinity when
  // no point lies within `max_distance` (which bounds the search).
  float NearestDistance(const Eigen::Vector3f& query,
                        float max_distance) const;

  // NearestDistance for every query, on num_threads threads (<= 0: all).
  std::vector<float> NearestDistances(
      const std::vector<Eigen::Vector3f>& queries,
      float max_distance,
      int num_threads) const;

 private:
  struct Node {
    // Leaves have axis -1 and own points_[begin, end).
    int axis = -1;
    float split = 0.0f;
    uint32_t begin = 0;
    uint32_t end = 0;
    uint32_t left = 0;
    uint32_t right = 0;
    // Bounding box of the node's points.
    Eigen::Vector3f min = Eigen::Vector3f::Zero();
    Eigen::Vector3f max = Eigen::Vector3f::Zero();
  };

  uint32_t Build(uint32_t begin, uint32_t end);
  void Search(uint32_t node_index,
              const Eigen::Vector3f& query,
              float* best_squared) const;

  std::vector<Eigen::Vector3f> points_;
  std::vector<Node> nodes_;
};

}  // namespace dvp_eval
}  // namespace colmap
