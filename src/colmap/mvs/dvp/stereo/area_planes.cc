// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/area_planes.h"

#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// 1/z = a u + b v + c over an area.
struct InverseDepthFit {
  double a = 0, b = 0, c = 0;
  bool valid = false;
};

struct NormalEquations {
  double S[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double r[3] = {0, 0, 0};
  long count = 0;

  void Add(double u, double v, double w) {
    const double q[3] = {u, v, 1.0};
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) S[i][k] += q[i] * q[k];
      r[i] += q[i] * w;
    }
    ++count;
  }
};

// One pass over the image: the normal equations of every area, counting
// only the pixels that `previous` (when valid) predicts within the residual.
std::unordered_map<int, NormalEquations> Accumulate(
    const HostImage& labels, const HostImage& depth,
    const std::unordered_map<int, InverseDepthFit>* previous, double max_rel_residual) {
  std::unordered_map<int, NormalEquations> equations;
  for (int y = 0; y < labels.height; ++y) {
    for (int x = 0; x < labels.width; ++x) {
      const size_t i = static_cast<size_t>(y) * labels.width + x;
      const int label = static_cast<int>(labels.data[i]);
      if (label < 0 || !(depth.data[i] > 0)) continue;
      const double w = 1.0 / depth.data[i];
      if (previous != nullptr) {
        const auto it = previous->find(label);
        if (it == previous->end() || !it->second.valid) continue;
        const InverseDepthFit& f = it->second;
        if (std::fabs(f.a * x + f.b * y + f.c - w) > max_rel_residual * w) continue;
      }
      equations[label].Add(x, y, w);
    }
  }
  return equations;
}

std::unordered_map<int, InverseDepthFit> Solve(
    const std::unordered_map<int, NormalEquations>& equations, int min_pixels) {
  std::unordered_map<int, InverseDepthFit> fits;
  for (const auto& [label, eq] : equations) {
    InverseDepthFit fit;
    double x[3];
    if (eq.count >= min_pixels && SolveCramer3(eq.S, eq.r, 1e-12, x)) {
      fit = {x[0], x[1], x[2], true};
    }
    fits[label] = fit;
  }
  return fits;
}

}  // namespace

std::vector<Plane> AreaPriorPlanes(const HostImage& labels,
                                   const HostImage& depth,
                                   const Intrinsics& K,
                                   const AreaPlaneOptions& options) {
  if (labels.width != depth.width || labels.height != depth.height) {
    throw std::invalid_argument("AreaPriorPlanes: labels and depth differ in size");
  }
  const std::unordered_map<int, NormalEquations> all =
      Accumulate(labels, depth, nullptr, options.max_rel_residual);
  std::unordered_map<int, InverseDepthFit> fits = Solve(all, options.min_pixels);
  std::unordered_map<int, NormalEquations> inliers;
  for (int round = 0; round < options.num_refits; ++round) {
    inliers = Accumulate(labels, depth, &fits, options.max_rel_residual);
    fits = Solve(inliers, options.min_pixels);
  }
  for (auto& [label, fit] : fits) {
    const auto in = inliers.find(label);
    const long num_inliers = in == inliers.end() ? 0 : in->second.count;
    if (num_inliers < options.min_inlier_ratio * all.at(label).count) fit.valid = false;
  }

  Plane none;
  none.depth = -1.0f;
  std::vector<Plane> planes(labels.data.size(), none);
  for (int y = 0; y < labels.height; ++y) {
    for (int x = 0; x < labels.width; ++x) {
      const size_t i = static_cast<size_t>(y) * labels.width + x;
      const auto it = fits.find(static_cast<int>(labels.data[i]));
      if (it == fits.end() || !it->second.valid) continue;
      const InverseDepthFit& f = it->second;
      const float u = static_cast<float>(x), v = static_cast<float>(y);
      Plane plane;
      if (InverseDepthPlaneAt(K, static_cast<float>(f.a), static_cast<float>(f.b),
                              static_cast<float>(f.a * x + f.b * y + f.c), u, v, &plane)) {
        planes[i] = plane;
      }
    }
  }
  return planes;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
