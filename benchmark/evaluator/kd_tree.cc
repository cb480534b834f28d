// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "kd_tree.h"

#include "parallel.h"

#include "colmap/util/logging.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace colmap {
namespace dvp_eval {
namespace {

constexpr uint32_t kLeafSize = 12;

// Spreads the low 21 bits of v so that two zero bits follow each.
uint64_t SpreadBits(uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

// Query order along a Z-order curve: consecutive queries then walk the same
// part of the tree, which is what keeps a query of a few million points in
// cache (random order is several times slower).
std::vector<uint32_t> SpatialOrder(const std::vector<Eigen::Vector3f>& points) {
  std::vector<uint32_t> order(points.size());
  if (points.empty()) return order;
  Eigen::Vector3f min = points[0];
  Eigen::Vector3f max = points[0];
  for (const Eigen::Vector3f& point : points) {
    min = min.cwiseMin(point);
    max = max.cwiseMax(point);
  }
  const float extent = std::max((max - min).maxCoeff(), 1e-12f);
  const float scale = static_cast<float>((1 << 21) - 1) / extent;
  std::vector<std::pair<uint64_t, uint32_t>> keyed(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    uint64_t code = 0;
    for (int d = 0; d < 3; ++d) {
      const float cell = std::isfinite(points[i][d])
                             ? (points[i][d] - min[d]) * scale
                             : 0.0f;
      code |= SpreadBits(static_cast<uint64_t>(cell)) << d;
    }
    keyed[i] = {code, static_cast<uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  for (size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
  return order;
}

}  // namespace

KdTree::KdTree(std::vector<Eigen::Vector3f> points)
    : points_(std::move(points)) {
  THROW_CHECK_LT(points_.size(),
                 static_cast<size_t>(std::numeric_limits<uint32_t>::max()))
      << "point cloud too large for the kd-tree; subsample it.";
  if (points_.empty()) return;
  nodes_.reserve(2 * points_.size() / kLeafSize + 1);
  Build(0, static_cast<uint32_t>(points_.size()));
}

uint32_t KdTree::Build(const uint32_t begin, const uint32_t end) {
  const uint32_t index = static_cast<uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3f min = points_[begin];
  Eigen::Vector3f max = points_[begin];
  for (uint32_t i = begin + 1; i < end; ++i) {
    min = min.cwiseMin(points_[i]);
    max = max.cwiseMax(points_[i]);
  }
  nodes_[index].begin = begin;
  nodes_[index].end = end;
  nodes_[index].min = min;
  nodes_[index].max = max;
  if (end - begin <= kLeafSize) return index;

  int axis = 0;
  (max - min).maxCoeff(&axis);
  const uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(points_.begin() + begin, points_.begin() + mid,
                   points_.begin() + end,
                   [axis](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
                     return a[axis] < b[axis];
                   });
  const float split = points_[mid][axis];
  // Children are built after this node, so re-index nodes_ (it may grow).
  const uint32_t left = Build(begin, mid);
  const uint32_t right = Build(mid, end);
  Node& node = nodes_[index];
  node.axis = axis;
  node.split = split;
  node.left = left;
  node.right = right;
  return index;
}

void KdTree::Search(const uint32_t node_index,
                    const Eigen::Vector3f& query,
                    float* best_squared) const {
  const Node& node = nodes_[node_index];
  // Distance to the node's tight box: on flat clouds (surfaces) a box
  // implied by the splits alone is unbounded across the surface, and a
  // query a few centimetres off it would visit every leaf within that
  // distance along it.
  const Eigen::Vector3f outside = (node.min - query)
                                      .cwiseMax(query - node.max)
                                      .cwiseMax(Eigen::Vector3f::Zero());
  if (outside.squaredNorm() >= *best_squared) return;
  if (node.axis < 0) {
    for (uint32_t i = node.begin; i < node.end; ++i) {
      const float squared = (points_[i] - query).squaredNorm();
      if (squared < *best_squared) *best_squared = squared;
    }
    return;
  }
  const bool left_first = query[node.axis] < node.split;
  Search(left_first ? node.left : node.right, query, best_squared);
  Search(left_first ? node.right : node.left, query, best_squared);
}

float KdTree::NearestDistance(const Eigen::Vector3f& query,
                              const float max_distance) const {
  if (points_.empty()) return std::numeric_limits<float>::infinity();
  float best_squared = max_distance * max_distance;
  // A point exactly at max_distance counts as found.
  best_squared = std::nextafter(best_squared,
                                std::numeric_limits<float>::infinity());
  const float bound = best_squared;
  Search(0, query, &best_squared);
  if (best_squared >= bound) return std::numeric_limits<float>::infinity();
  return std::sqrt(best_squared);
}

std::vector<float> KdTree::NearestDistances(
    const std::vector<Eigen::Vector3f>& queries,
    const float max_distance,
    const int num_threads) const {
  std::vector<float> distances(queries.size());
  const std::vector<uint32_t> order = SpatialOrder(queries);
  ParallelForRanges(queries.size(), num_threads,
                    [&](const size_t begin, const size_t end) {
                      for (size_t i = begin; i < end; ++i) {
                        distances[order[i]] =
                            NearestDistance(queries[order[i]], max_distance);
                      }
                    });
  return distances;
}

}  // namespace dvp_eval
}  // namespace colmap
