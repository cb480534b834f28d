// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/region_partition.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <Eigen/Core>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

constexpr int kPartitionRounds = 3;
constexpr int kMajorityRadius = 2;
constexpr int kMajorityPasses = 2;

}  // namespace

// The vote runs on the region's bounding box, so that pixels where both
// planes fit equally well (near a crease) or noise do not scatter the
// sub-regions.
void SmoothPartition(const std::vector<int>& pixels,
                     const int width,
                     std::vector<uint8_t>* classes) {
  int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = -1, y1 = -1;
  for (const int p : pixels) {
    x0 = std::min(x0, p % width);
    x1 = std::max(x1, p % width);
    y0 = std::min(y0, p / width);
    y1 = std::max(y1, p / width);
  }
  Grid<int8_t> local(x1 - x0 + 1, y1 - y0 + 1, -1);  // -1 = not in region
  for (size_t i = 0; i < pixels.size(); ++i) {
    local(pixels[i] % width - x0, pixels[i] / width - y0) =
        static_cast<int8_t>((*classes)[i]);
  }
  for (int pass = 0; pass < kMajorityPasses; ++pass) {
    Grid<int8_t> next = local;
    for (size_t i = 0; i < pixels.size(); ++i) {
      const int lx = pixels[i] % width - x0;
      const int ly = pixels[i] / width - y0;
      int votes[2] = {0, 0};
      for (int dy = -kMajorityRadius; dy <= kMajorityRadius; ++dy) {
        for (int dx = -kMajorityRadius; dx <= kMajorityRadius; ++dx) {
          if (!local.Inside(lx + dx, ly + dy)) continue;
          const int8_t c = local(lx + dx, ly + dy);
          if (c == 0 || c == 1) ++votes[c];
        }
      }
      if (votes[0] + votes[1] > 0) {
        next(lx, ly) = votes[1] > votes[0] ? 1 : 0;
      }
    }
    local = std::move(next);
  }
  for (size_t i = 0; i < pixels.size(); ++i) {
    const int8_t c = local(pixels[i] % width - x0, pixels[i] / width - y0);
    // Pixels without depth and without classified neighbours join class 0.
    (*classes)[i] = c == 1 ? 1 : 0;
  }
}

bool ResidualPartition(const std::vector<int>& pixels,
                       const RegionPlane& plane,
                       const Grid<float>& w,
                       const PlaneFitOptions& fit,
                       std::vector<uint8_t>* classes) {
  const int width = w.width;
  std::vector<int> outliers;
  for (const int p : pixels) {
    const float value = w.data[p];
    if (std::isfinite(value) &&
        plane.Distance(p % width, p / width, value) > fit.inlier_threshold) {
      outliers.push_back(p);
    }
  }
  if (outliers.size() < 3) return false;
  RegionPlane plane_a = plane;
  RegionPlane plane_b = FitRegionPlane(w, outliers, fit);
  if (!plane_b.valid) return false;

  classes->assign(pixels.size(), 2);
  for (int round = 0; round < kPartitionRounds; ++round) {
    std::vector<int> members[2];
    for (size_t i = 0; i < pixels.size(); ++i) {
      const int p = pixels[i];
      const float value = w.data[p];
      if (!std::isfinite(value)) continue;
      const double x = p % width;
      const double y = p / width;
      const double ra = std::abs(value - plane_a.InverseDepthAt(x, y));
      const double rb = std::abs(value - plane_b.InverseDepthAt(x, y));
      (*classes)[i] = ra <= rb ? 0 : 1;
      members[(*classes)[i]].push_back(p);
    }
    if (members[0].size() < 3 || members[1].size() < 3) return false;
    if (round + 1 == kPartitionRounds) break;
    plane_a = FitRegionPlane(w, members[0], fit);
    plane_b = FitRegionPlane(w, members[1], fit);
    if (!plane_a.valid || !plane_b.valid) return false;
  }
  SmoothPartition(pixels, width, classes);
  return true;
}

namespace {

// Two weighted clusters of block normals (spherical 2-means from the mean
// and the normal farthest from it). False when one cluster empties.
bool ClusterNormals(const std::vector<Eigen::Vector3d>& normals, const std::vector<double>& weights,
                    std::vector<uint8_t>* assignment_out) {
  Eigen::Vector3d centers[2];
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < normals.size(); ++i) mean += weights[i] * normals[i];
  centers[0] = mean.normalized();
  size_t farthest = 0;
  for (size_t i = 1; i < normals.size(); ++i) {
    if (normals[i].dot(centers[0]) < normals[farthest].dot(centers[0])) {
      farthest = i;
    }
  }
  centers[1] = normals[farthest];
  std::vector<uint8_t>& assignment = *assignment_out;
  assignment.assign(normals.size(), 0);
  for (int round = 0; round < 10; ++round) {
    Eigen::Vector3d sums[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    for (size_t i = 0; i < normals.size(); ++i) {
      assignment[i] = normals[i].dot(centers[1]) > normals[i].dot(centers[0]);
      sums[assignment[i]] += weights[i] * normals[i];
    }
    if (sums[0].norm() == 0 || sums[1].norm() == 0) return false;
    centers[0] = sums[0].normalized();
    centers[1] = sums[1].normalized();
  }
  return true;
}

// The normals of the square blocks of a region (block x block pixels, keyed
// by block column and row) whose pixels mostly lie in the region and have
// depth, weighted by those pixels.
struct BlockNormals {
  std::vector<std::pair<int, int>> keys;
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> weights;
};

BlockNormals FitBlockNormals(const std::vector<int>& pixels, const Grid<float>& w,
                             const PinholeIntrinsics& intrinsics, int block) {
  std::map<std::pair<int, int>, std::vector<int>> blocks;
  for (const int p : pixels) {
    blocks[{(p % w.width) / block, (p / w.width) / block}].push_back(p);
  }
  BlockNormals out;
  for (const auto& [key, members] : blocks) {
    // Blocks mostly outside the region see too little of it.
    if (members.size() < static_cast<size_t>(block * block / 2)) continue;
    const RegionPlane plane = FitPlaneLeastSquares(w, members);
    if (!plane.valid || plane.num_valid < block * block / 2) continue;
    out.keys.push_back(key);
    out.normals.push_back(plane.Normal(intrinsics));
    out.weights.push_back(plane.num_valid);
  }
  return out;
}

// Each pixel's class by its block's cluster (2: a skipped block), and
// whether it lies near the border between the clusters: in or beside a
// block of the other cluster, or in a skipped block.
void ClassifyByBlocks(const std::vector<int>& pixels, int width, int block,
                      const std::map<std::pair<int, int>, uint8_t>& block_class,
                      std::vector<uint8_t>* classes, std::vector<char>* near_border) {
  const auto class_of = [&](int bx, int by) -> int {
    const auto it = block_class.find({bx, by});
    return it == block_class.end() ? 2 : it->second;
  };
  classes->assign(pixels.size(), 2);
  near_border->assign(pixels.size(), 0);
  for (size_t i = 0; i < pixels.size(); ++i) {
    const int bx = (pixels[i] % width) / block;
    const int by = (pixels[i] / width) / block;
    const int c = class_of(bx, by);
    (*classes)[i] = static_cast<uint8_t>(c);
    for (int dy = -1; dy <= 1 && c != 2; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int other = class_of(bx + dx, by + dy);
        if (other != 2 && other != c) (*near_border)[i] = 1;
      }
    }
    if (c == 2) (*near_border)[i] = 1;
  }
}

// Blocks decide far from the border between the clusters, whatever a bent
// plane's residual says there; near it (and in skipped blocks) the
// residuals to the two clusters' planes decide, pixel by pixel. False when
// a cluster has too few pixels far from the border for a plane.
bool ResolveNearBorder(const std::vector<int>& pixels, const Grid<float>& w,
                       const std::vector<char>& near_border, std::vector<uint8_t>* classes) {
  std::vector<int> members[2];
  for (size_t i = 0; i < pixels.size(); ++i) {
    if ((*classes)[i] != 2 && !near_border[i]) {
      members[(*classes)[i]].push_back(pixels[i]);
    }
  }
  if (members[0].size() < 3 || members[1].size() < 3) return false;
  const RegionPlane plane_a = FitPlaneLeastSquares(w, members[0]);
  const RegionPlane plane_b = FitPlaneLeastSquares(w, members[1]);
  if (!plane_a.valid || !plane_b.valid) return false;
  for (size_t i = 0; i < pixels.size(); ++i) {
    if (!near_border[i]) continue;
    const int p = pixels[i];
    const float value = w.data[p];
    if (!std::isfinite(value)) {
      (*classes)[i] = 2;
      continue;
    }
    const double x = p % w.width;
    const double y = p / w.width;
    const double ra = std::abs(value - plane_a.InverseDepthAt(x, y));
    const double rb = std::abs(value - plane_b.InverseDepthAt(x, y));
    (*classes)[i] = ra <= rb ? 0 : 1;
  }
  return true;
}

}  // namespace

bool OrientationPartition(const std::vector<int>& pixels,
                          const Grid<float>& w,
                          const PinholeIntrinsics& intrinsics,
                          std::vector<uint8_t>* classes) {
  const int block = std::clamp(
      static_cast<int>(std::lround(std::sqrt(pixels.size() / 100.0))), 6, 32);
  const BlockNormals blocks = FitBlockNormals(pixels, w, intrinsics, block);
  if (blocks.normals.size() < 2) return false;
  std::vector<uint8_t> assignment;
  if (!ClusterNormals(blocks.normals, blocks.weights, &assignment)) return false;
  std::map<std::pair<int, int>, uint8_t> block_class;
  for (size_t i = 0; i < blocks.keys.size(); ++i) block_class[blocks.keys[i]] = assignment[i];
  std::vector<char> near_border;
  ClassifyByBlocks(pixels, w.width, block, block_class, classes, &near_border);
  if (!ResolveNearBorder(pixels, w, near_border, classes)) return false;
  SmoothPartition(pixels, w.width, classes);
  return true;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
