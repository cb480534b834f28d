// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// ETH3D-style point-cloud metrics. Per tolerance t:
//   accuracy      share of reconstructed points within t of the GT cloud,
//   completeness  share of GT points within t of the reconstruction,
//   F1            their harmonic mean (0 when both are 0).
// Shares are not taken over points but over occupied voxel cells (average
// the per-point 0/1 inside each cell, then over cells), so a dense patch of
// the cloud weighs no more than a sparse one of the same area. Two grids,
// shifted by half a cell in x, y and z, are averaged so the result does not
// hinge on where the cell walls fall. All values are percentages (0-100).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace colmap {
namespace dvp_eval {

struct CloudMetricsOptions {
  // Metres. 0.02 is the headline tolerance of the paper's tables.
  std::vector<double> tolerances = {0.01, 0.02, 0.05, 0.10, 0.20, 0.50};
  double voxel_size = 0.01;
  int num_threads = -1;

  void Check() const;
};

struct CloudMetrics {
  std::vector<double> tolerances;
  // One entry per tolerance.
  std::vector<double> accuracy;
  std::vector<double> completeness;
  std::vector<double> f1;
  // Completeness over the GT points flagged textureless only; empty when no
  // flags were given or none is set.
  std::vector<double> textureless_completeness;

  size_t num_reconstruction_points = 0;
  size_t num_gt_points = 0;
  size_t num_textureless_gt_points = 0;

  // Index of `tolerance` in `tolerances`, or -1.
  int ToleranceIndex(double tolerance) const;
};

// The cell-averaged share of points whose `distances` entry is <= tolerance,
// in percent, averaged over the two shifted grids; 0 for no points.
double CellAveragedPercentage(const std::vector<Eigen::Vector3f>& points,
                              const std::vector<float>& distances,
                              double tolerance,
                              double voxel_size);

double F1Score(double accuracy, double completeness);

// gt_textureless: empty, or one flag (non-zero = textureless) per GT point.
// An empty reconstruction yields 0 everywhere. The GT cloud must not be
// empty.
CloudMetrics ComputeCloudMetrics(
    const std::vector<Eigen::Vector3f>& reconstruction,
    const std::vector<Eigen::Vector3f>& gt,
    const std::vector<uint8_t>& gt_textureless,
    const CloudMetricsOptions& options);

}  // namespace dvp_eval
}  // namespace colmap
