// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "cloud_metrics.h"

#include "kd_tree.h"

#include "colmap/util/logging.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace colmap {
namespace dvp_eval {
namespace {

// Cell id of every point (ids are dense, 0 .. num_cells - 1).
std::vector<uint32_t> AssignCells(const std::vector<Eigen::Vector3f>& points,
                                  const double voxel_size,
                                  const double offset,
                                  size_t* num_cells) {
  using Key = std::array<int64_t, 3>;
  std::vector<std::pair<Key, uint32_t>> keyed(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    Key key;
    for (int d = 0; d < 3; ++d) {
      key[d] = static_cast<int64_t>(
          std::floor((static_cast<double>(points[i][d]) - offset) /
                     voxel_size));
    }
    keyed[i] = {key, static_cast<uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<uint32_t> cells(points.size());
  uint32_t cell = 0;
  for (size_t i = 0; i < keyed.size(); ++i) {
    if (i > 0 && keyed[i].first != keyed[i - 1].first) ++cell;
    cells[keyed[i].second] = cell;
  }
  *num_cells = points.empty() ? 0 : cell + 1;
  return cells;
}

double CellAverage(const std::vector<uint32_t>& cells,
                   const size_t num_cells,
                   const std::vector<float>& distances,
                   const double tolerance) {
  if (num_cells == 0) return 0.0;
  std::vector<uint32_t> hits(num_cells, 0);
  std::vector<uint32_t> counts(num_cells, 0);
  for (size_t i = 0; i < cells.size(); ++i) {
    ++counts[cells[i]];
    if (distances[i] <= tolerance) ++hits[cells[i]];
  }
  double sum = 0.0;
  for (size_t c = 0; c < num_cells; ++c) {
    sum += static_cast<double>(hits[c]) / counts[c];
  }
  return sum / num_cells;
}

// Both shifted grids of one point set, built once for all tolerances.
class CellGrids {
 public:
  CellGrids(const std::vector<Eigen::Vector3f>& points,
            const double voxel_size) {
    for (int g = 0; g < 2; ++g) {
      cells_[g] = AssignCells(points, voxel_size, 0.5 * g * voxel_size,
                              &num_cells_[g]);
    }
  }

  double Percentage(const std::vector<float>& distances,
                    const double tolerance) const {
    return 50.0 * (CellAverage(cells_[0], num_cells_[0], distances,
                               tolerance) +
                   CellAverage(cells_[1], num_cells_[1], distances,
                               tolerance));
  }

 private:
  std::vector<uint32_t> cells_[2];
  size_t num_cells_[2] = {0, 0};
};

}  // namespace

void CloudMetricsOptions::Check() const {
  THROW_CHECK(!tolerances.empty()) << "give at least one tolerance.";
  for (const double tolerance : tolerances) {
    THROW_CHECK_GT(tolerance, 0.0) << "tolerances are positive distances.";
  }
  THROW_CHECK_GT(voxel_size, 0.0) << "voxel_size must be positive.";
}

int CloudMetrics::ToleranceIndex(const double tolerance) const {
  for (size_t i = 0; i < tolerances.size(); ++i) {
    if (std::abs(tolerances[i] - tolerance) < 1e-9) return static_cast<int>(i);
  }
  return -1;
}

double CellAveragedPercentage(const std::vector<Eigen::Vector3f>& points,
                              const std::vector<float>& distances,
                              const double tolerance,
                              const double voxel_size) {
  THROW_CHECK_EQ(points.size(), distances.size());
  return CellGrids(points, voxel_size).Percentage(distances, tolerance);
}

double F1Score(const double accuracy, const double completeness) {
  if (accuracy + completeness <= 0.0) return 0.0;
  return 2.0 * accuracy * completeness / (accuracy + completeness);
}

CloudMetrics ComputeCloudMetrics(
    const std::vector<Eigen::Vector3f>& reconstruction,
    const std::vector<Eigen::Vector3f>& gt,
    const std::vector<uint8_t>& gt_textureless,
    const CloudMetricsOptions& options) {
  options.Check();
  THROW_CHECK(!gt.empty()) << "the GT point cloud is empty; regenerate the "
                           << "scene (gt/points.ply).";
  THROW_CHECK(gt_textureless.empty() || gt_textureless.size() == gt.size())
      << "textureless flags: " << gt_textureless.size() << " for "
      << gt.size() << " GT points.";

  CloudMetrics metrics;
  metrics.tolerances = options.tolerances;
  metrics.num_reconstruction_points = reconstruction.size();
  metrics.num_gt_points = gt.size();
  const float max_tolerance = static_cast<float>(
      *std::max_element(options.tolerances.begin(), options.tolerances.end()));

  const KdTree gt_tree(gt);
  const KdTree reconstruction_tree(reconstruction);
  const std::vector<float> accuracy_distances =
      gt_tree.NearestDistances(reconstruction, max_tolerance,
                               options.num_threads);
  const std::vector<float> completeness_distances =
      reconstruction_tree.NearestDistances(gt, max_tolerance,
                                           options.num_threads);

  std::vector<Eigen::Vector3f> textureless_points;
  std::vector<float> textureless_distances;
  for (size_t i = 0; i < gt_textureless.size(); ++i) {
    if (gt_textureless[i] != 0) {
      textureless_points.push_back(gt[i]);
      textureless_distances.push_back(completeness_distances[i]);
    }
  }
  metrics.num_textureless_gt_points = textureless_points.size();

  const CellGrids reconstruction_grids(reconstruction, options.voxel_size);
  const CellGrids gt_grids(gt, options.voxel_size);
  const CellGrids textureless_grids(textureless_points, options.voxel_size);
  for (const double tolerance : options.tolerances) {
    const double accuracy =
        reconstruction_grids.Percentage(accuracy_distances, tolerance);
    const double completeness =
        gt_grids.Percentage(completeness_distances, tolerance);
    metrics.accuracy.push_back(accuracy);
    metrics.completeness.push_back(completeness);
    metrics.f1.push_back(F1Score(accuracy, completeness));
    if (!textureless_points.empty()) {
      metrics.textureless_completeness.push_back(
          textureless_grids.Percentage(textureless_distances, tolerance));
    }
  }
  return metrics;
}

}  // namespace dvp_eval
}  // namespace colmap
