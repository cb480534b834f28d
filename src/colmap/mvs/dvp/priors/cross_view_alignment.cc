// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/cross_view_alignment.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <unordered_map>

#include <Eigen/Dense>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Relative inverse-depth residual at which a sample's Cauchy weight halves:
// about the mismatch of two views' monocular maps on a shared wall, and far
// below what an occluded or wrongly aligned sample misses by.
constexpr double kResidualScale = 0.03;
constexpr int kIterations = 10;

// A map value w of the view and the inverse depth it should take, with the
// weight of its group shared among the group's samples.
struct FitSample {
  double value;
  double target;
  double weight;
};

// Iteratively reweighted least squares of (scale * value + shift - target) /
// target, from the given start.
void FitCauchy(const std::vector<FitSample>& samples, double* scale, double* shift) {
  for (int it = 0; it < kIterations; ++it) {
    Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    for (const FitSample& s : samples) {
      const double r = (*scale * s.value + *shift - s.target) / s.target;
      const double q = r / kResidualScale;
      const double weight = s.weight / (1.0 + q * q);
      const Eigen::Vector2d row(s.value / s.target, 1.0 / s.target);
      normal += weight * row * row.transpose();
      rhs += weight * row;
    }
    if (std::abs(normal.determinant()) <= 1e-12 * normal.squaredNorm()) return;
    const Eigen::Vector2d solution = normal.ldlt().solve(rhs);
    if (!(solution(0) > 0) || !solution.allFinite()) return;
    *scale = solution(0);
    *shift = solution(1);
  }
}

// The view's raw map value at image position (x, y), bilinear on the samples.
float RawValueAt(const CoarseView& view, double x, double y) {
  return SampleBilinear(view.samples, x / view.step - 0.5, y / view.step - 0.5);
}

// Pairs (the view's raw value, the inverse depth `source` sees there) for
// every sample of `source` that projects in front of the view and onto a
// value of its map.
std::vector<FitSample> SamplesSeenFrom(const CoarseView& view, const CoarseView& source) {
  const Eigen::Matrix3d rotation = view.rotation * source.rotation.transpose();
  const Eigen::Vector3d translation = view.translation - rotation * source.translation;
  const PinholeIntrinsics& ks = source.intrinsics;
  const PinholeIntrinsics& kv = view.intrinsics;
  std::vector<FitSample> samples;
  for (int v = 0; v < source.samples.height; ++v) {
    for (int u = 0; u < source.samples.width; ++u) {
      const double w = source.alignment.scale * source.samples(u, v) + source.alignment.shift;
      if (!(w > 0)) continue;  // NaN too
      const double x = (u + 0.5) * source.step;
      const double y = (v + 0.5) * source.step;
      const Eigen::Vector3d in_source((x - ks.cx) / ks.fx / w, (y - ks.cy) / ks.fy / w, 1.0 / w);
      const Eigen::Vector3d in_view = rotation * in_source + translation;
      if (!(in_view.z() > 0)) continue;
      const float value = RawValueAt(view, kv.fx * in_view.x() / in_view.z() + kv.cx,
                                     kv.fy * in_view.y() / in_view.z() + kv.cy);
      if (std::isfinite(value)) samples.push_back({value, 1.0 / in_view.z(), 0.0});
    }
  }
  return samples;
}

// The view's SfM points as fit samples.
std::vector<FitSample> PointSamples(const CoarseView& view) {
  std::vector<FitSample> samples;
  for (const DepthObservation& point : view.points) {
    if (!(point.depth > 0)) continue;
    const float value = RawValueAt(view, point.x, point.y);
    if (std::isfinite(value)) samples.push_back({value, 1.0 / point.depth, 0.0});
  }
  return samples;
}

void ShareWeight(double total, std::vector<FitSample>* samples) {
  for (FitSample& s : *samples) s.weight = total / samples->size();
}

}  // namespace

Grid<float> SampleCoarse(const Grid<float>& inverse_depth, const int max_samples, int* step) {
  const int longer = std::max(inverse_depth.width, inverse_depth.height);
  *step = std::max(1, (longer + max_samples - 1) / max_samples);
  Grid<float> samples(std::max(1, inverse_depth.width / *step),
                      std::max(1, inverse_depth.height / *step));
  for (int v = 0; v < samples.height; ++v) {
    for (int u = 0; u < samples.width; ++u) {
      // Array index of the image position ((u + 0.5) step, (v + 0.5) step).
      samples(u, v) =
          SampleBilinear(inverse_depth, (u + 0.5) * *step - 0.5, (v + 0.5) * *step - 0.5);
    }
  }
  return samples;
}

CrossViewFit RefitAcrossViews(const std::vector<CoarseView>& views,
                              const int view,
                              const std::vector<int>& neighbors,
                              const double weight,
                              const int min_samples) {
  const CoarseView& self = views.at(view);
  CrossViewFit fit;
  fit.scale = self.alignment.scale;
  fit.shift = self.alignment.shift;
  if (!self.alignment.success || !(weight > 0)) return fit;
  std::vector<FitSample> others;
  int num_views = 0;
  for (const int j : neighbors) {
    if (j == view || !views.at(j).alignment.success) continue;
    std::vector<FitSample> seen = SamplesSeenFrom(self, views[j]);
    num_views += !seen.empty();
    others.insert(others.end(), seen.begin(), seen.end());
  }
  std::vector<FitSample> points = PointSamples(self);
  if (static_cast<int>(others.size()) < min_samples || points.empty()) return fit;
  ShareWeight(1.0, &points);
  ShareWeight(weight, &others);
  others.insert(others.end(), points.begin(), points.end());
  FitCauchy(others, &fit.scale, &fit.shift);
  fit.num_samples = static_cast<int>(others.size() - points.size());
  fit.num_views = num_views;
  return fit;
}

std::vector<int> MostOverlappingViews(const CompactSparseModel& model, const int view,
                                      const int max_views) {
  std::unordered_map<int, int> shared;
  for (const CompactSparseModel::Observation& observation :
       model.view_observations.at(view).observations) {
    for (size_t e = model.track_begin[observation.point];
         e < model.track_begin[observation.point + 1]; ++e) {
      const int other = model.track_views[e];
      if (other != view) ++shared[other];
    }
  }
  // (-count, image id, view): the most first, then the smaller id.
  std::vector<std::tuple<int, image_t, int>> ranked;
  for (const auto& [other, count] : shared) {
    ranked.emplace_back(-count, model.view_observations[other].image_id, other);
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<int> result;
  for (size_t k = 0; k < ranked.size() && static_cast<int>(k) < max_views; ++k) {
    result.push_back(std::get<2>(ranked[k]));
  }
  return result;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
