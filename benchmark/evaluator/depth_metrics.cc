// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "depth_metrics.h"

#include "colmap/util/logging.h"

#include <algorithm>
#include <cmath>

namespace colmap {
namespace dvp_eval {
namespace {

constexpr uint8_t kTexturelessThreshold = 128;

double Percent(const size_t count, const size_t total) {
  return total == 0 ? 0.0 : 100.0 * count / total;
}

}  // namespace

void DepthMetricsOptions::Check() const {
  THROW_CHECK(!tolerances.empty()) << "give at least one depth tolerance.";
  for (const double tolerance : tolerances) {
    THROW_CHECK_GT(tolerance, 0.0) << "depth tolerances are positive.";
  }
  edge.Check();
}

ViewDepthMetrics ComputeViewDepthMetrics(const std::string& name,
                                         const FloatMap& gt_depth,
                                         const FloatMap* estimate,
                                         const ByteMap* textureless,
                                         const FloatMap* gt_normals,
                                         const FloatMap* estimated_normals,
                                         const DepthMetricsOptions& options) {
  options.Check();
  const int width = static_cast<int>(gt_depth.GetWidth());
  const int height = static_cast<int>(gt_depth.GetHeight());
  if (textureless != nullptr) {
    THROW_CHECK(static_cast<int>(textureless->GetWidth()) == width &&
                static_cast<int>(textureless->GetHeight()) == height)
        << name << ": the textureless mask is " << textureless->GetWidth()
        << "x" << textureless->GetHeight() << " but the GT depth map is "
        << width << "x" << height << "; regenerate the scene.";
  }
  const bool with_normals = gt_normals != nullptr &&
                            estimated_normals != nullptr &&
                            gt_normals->GetDepth() == 3 &&
                            estimated_normals->GetDepth() == 3;

  const size_t num_tolerances = options.tolerances.size();
  std::vector<size_t> hits(num_tolerances, 0);
  std::vector<size_t> textureless_hits(num_tolerances, 0);
  size_t num_gt = 0;
  size_t num_textureless = 0;
  size_t num_both = 0;
  double sum_error = 0.0;
  double sum_angle = 0.0;
  size_t num_angles = 0;
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      const float gt = gt_depth.Get(row, col);
      if (!IsValidDepth(gt)) continue;
      ++num_gt;
      const bool is_textureless =
          textureless != nullptr &&
          textureless->Get(row, col) >= kTexturelessThreshold;
      num_textureless += is_textureless;
      if (estimate == nullptr) continue;
      const float depth = SampleNearest(*estimate, width, height, col, row);
      if (!IsValidDepth(depth)) continue;
      ++num_both;
      const double error = std::abs(static_cast<double>(depth) - gt);
      sum_error += error;
      for (size_t t = 0; t < num_tolerances; ++t) {
        if (error <= options.tolerances[t]) {
          ++hits[t];
          textureless_hits[t] += is_textureless;
        }
      }
      if (with_normals) {
        Eigen::Vector3d gt_normal;
        Eigen::Vector3d normal;
        for (int c = 0; c < 3; ++c) {
          gt_normal[c] = gt_normals->Get(row, col, c);
          normal[c] = SampleNearest(*estimated_normals, width, height, col,
                                    row, c);
        }
        if (gt_normal.norm() > 0.5 && normal.norm() > 0.5) {
          const double cosine = std::clamp(
              gt_normal.normalized().dot(normal.normalized()), -1.0, 1.0);
          sum_angle += std::acos(cosine) * 180.0 / M_PI;
          ++num_angles;
        }
      }
    }
  }

  ViewDepthMetrics metrics;
  metrics.name = name;
  metrics.has_estimate = estimate != nullptr;
  metrics.num_gt_pixels = num_gt;
  metrics.num_textureless_pixels = num_textureless;
  metrics.coverage = Percent(num_both, num_gt);
  for (size_t t = 0; t < num_tolerances; ++t) {
    metrics.completeness.push_back(Percent(hits[t], num_gt));
    metrics.accuracy.push_back(Percent(hits[t], num_both));
    if (num_textureless > 0) {
      metrics.textureless_completeness.push_back(
          Percent(textureless_hits[t], num_textureless));
    }
  }
  if (num_both > 0) metrics.mean_absolute_error = sum_error / num_both;
  if (num_angles > 0) metrics.mean_normal_error_deg = sum_angle / num_angles;
  metrics.edge_fattening = ComputeEdgeFattening(gt_depth, estimate, options.edge);
  return metrics;
}

ViewDepthMetrics AverageDepthMetrics(
    const std::vector<ViewDepthMetrics>& views, const size_t num_tolerances) {
  ViewDepthMetrics mean;
  mean.name = "mean";
  mean.has_estimate = !views.empty();
  mean.completeness.assign(num_tolerances, 0.0);
  mean.accuracy.assign(num_tolerances, 0.0);
  std::vector<double> textureless(num_tolerances, 0.0);
  size_t num_textureless_views = 0;
  size_t num_accuracy_views = 0;
  double sum_error = 0.0;
  size_t num_error_views = 0;
  double sum_angle = 0.0;
  size_t num_angle_views = 0;
  for (const ViewDepthMetrics& view : views) {
    mean.has_estimate &= view.has_estimate;
    mean.num_gt_pixels += view.num_gt_pixels;
    mean.num_textureless_pixels += view.num_textureless_pixels;
    mean.coverage += view.coverage;
    for (size_t t = 0; t < num_tolerances; ++t) {
      mean.completeness[t] += view.completeness[t];
    }
    // Accuracy is undefined for a view without estimates, not zero.
    if (view.coverage > 0.0) {
      ++num_accuracy_views;
      for (size_t t = 0; t < num_tolerances; ++t) {
        mean.accuracy[t] += view.accuracy[t];
      }
    }
    if (!view.textureless_completeness.empty()) {
      ++num_textureless_views;
      for (size_t t = 0; t < num_tolerances; ++t) {
        textureless[t] += view.textureless_completeness[t];
      }
    }
    if (std::isfinite(view.mean_absolute_error)) {
      sum_error += view.mean_absolute_error;
      ++num_error_views;
    }
    if (std::isfinite(view.mean_normal_error_deg)) {
      sum_angle += view.mean_normal_error_deg;
      ++num_angle_views;
    }
    mean.edge_fattening.num_band_pixels += view.edge_fattening.num_band_pixels;
    mean.edge_fattening.num_estimated += view.edge_fattening.num_estimated;
    mean.edge_fattening.num_fattened += view.edge_fattening.num_fattened;
  }
  if (views.empty()) return mean;
  mean.coverage /= views.size();
  for (size_t t = 0; t < num_tolerances; ++t) {
    mean.completeness[t] /= views.size();
    if (num_accuracy_views > 0) mean.accuracy[t] /= num_accuracy_views;
    if (num_textureless_views > 0) {
      mean.textureless_completeness.push_back(textureless[t] /
                                              num_textureless_views);
    }
  }
  if (num_error_views > 0) mean.mean_absolute_error = sum_error / num_error_views;
  if (num_angle_views > 0) {
    mean.mean_normal_error_deg = sum_angle / num_angle_views;
  }
  return mean;
}

}  // namespace dvp_eval
}  // namespace colmap
