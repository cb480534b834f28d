// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/region_planes.h"

#include "colmap/util/logging.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Eigenvalues>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// The median of `values`, which it reorders: a region's typical inverse
// depth, its plane's scale.
double MedianOf(std::vector<float>* values) {
  std::nth_element(values->begin(), values->begin() + values->size() / 2, values->end());
  return (*values)[values->size() / 2];
}

// Hypotheses are scored on at most this many pixels; the inlier ratio of a
// large region is estimated to about 1 % from them. The final ratio uses all.
constexpr size_t kMaxScoredPixels = 2000;
// The refit band, in multiples of the inlier threshold.
constexpr double kRefitBand = 3.0;

// A plane D = A x + B y + C in the scaled space (x, y, D = 100 w / s).
struct ScaledPlane {
  double A = 0;
  double B = 0;
  double C = 0;
  double Distance(double x, double y, double d) const {
    return std::abs(A * x + B * y + C - d) / std::sqrt(A * A + B * B + 1);
  }
};

struct ScaledPoint {
  double x;
  double y;
  double d;
};

bool PlaneThrough(const ScaledPoint& p1,
                  const ScaledPoint& p2,
                  const ScaledPoint& p3,
                  ScaledPlane* plane) {
  const Eigen::Vector3d u(p2.x - p1.x, p2.y - p1.y, p2.d - p1.d);
  const Eigen::Vector3d v(p3.x - p1.x, p3.y - p1.y, p3.d - p1.d);
  const Eigen::Vector3d n = u.cross(v);
  // Collinear pixels, or a plane along the depth axis (not a function of x, y).
  if (std::abs(n.z()) <= 1e-9 * n.norm() || n.norm() == 0) return false;
  plane->A = -n.x() / n.z();
  plane->B = -n.y() / n.z();
  plane->C = p1.d - plane->A * p1.x - plane->B * p1.y;
  return true;
}

bool TotalLeastSquares(const std::vector<ScaledPoint>& points,
                       const std::vector<int>& subset,
                       ScaledPlane* plane) {
  if (subset.size() < 3) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const int i : subset) mean += Eigen::Vector3d(points[i].x, points[i].y, points[i].d);
  mean /= static_cast<double>(subset.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const int i : subset) {
    const Eigen::Vector3d q =
        Eigen::Vector3d(points[i].x, points[i].y, points[i].d) - mean;
    cov += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::Vector3d n = solver.eigenvectors().col(0);
  if (std::abs(n.z()) <= 1e-9) return false;
  plane->A = -n.x() / n.z();
  plane->B = -n.y() / n.z();
  plane->C = mean.z() - plane->A * mean.x() - plane->B * mean.y();
  return true;
}

// RANSAC over the scored points: the hypothesis with the most inliers
// within `threshold`, stopping early once another is unlikely (0.1 %) to
// find more. False when every sample was degenerate.
bool RansacPlane(const std::vector<ScaledPoint>& points, const std::vector<int>& scored,
                 double threshold, int max_iterations, uint32_t seed, ScaledPlane* best_out) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, points.size() - 1);
  ScaledPlane& best = *best_out;
  int best_count = -1;
  for (int it = 0; it < max_iterations; ++it) {
    ScaledPlane hypothesis;
    if (!PlaneThrough(points[pick(rng)], points[pick(rng)], points[pick(rng)],
                      &hypothesis)) {
      continue;
    }
    int count = 0;
    for (const int i : scored) {
      count += hypothesis.Distance(points[i].x, points[i].y, points[i].d) <=
               threshold;
    }
    if (count > best_count) {
      best_count = count;
      best = hypothesis;
      // Stop once another hypothesis is unlikely (0.1 %) to find more
      // inliers than this one.
      const double ratio = static_cast<double>(count) / scored.size();
      const double all_inliers = ratio * ratio * ratio;
      if (all_inliers >= 1.0) break;
      if (all_inliers > 0) {
        const double needed = std::log(0.001) / std::log(1.0 - all_inliers);
        max_iterations = std::min(
            max_iterations, static_cast<int>(std::ceil(needed)) + it + 1);
      }
    }
  }
  return best_count >= 0;
}

// The refit takes pixels within a wider band than the inlier threshold: on
// a monocular map that bends a plane by a few percent, the pixels within
// the threshold form a narrow strip along which the plane may tilt almost
// freely, so a refit to them alone gives unstable normals.
void RefitInBand(const std::vector<ScaledPoint>& points, double threshold, ScaledPlane* best) {
  for (int round = 0; round < 3; ++round) {
    std::vector<int> inliers;
    for (size_t i = 0; i < points.size(); ++i) {
      if (best->Distance(points[i].x, points[i].y, points[i].d) <=
          kRefitBand * threshold) {
        inliers.push_back(static_cast<int>(i));
      }
    }
    ScaledPlane refined;
    if (!TotalLeastSquares(points, inliers, &refined)) break;
    *best = refined;
  }
}

}  // namespace

double RegionPlane::Distance(const double x,
                             const double y,
                             const double w) const {
  const double k = 100.0 / scale;
  const double A = k * a;
  const double B = k * b;
  return std::abs(k * (InverseDepthAt(x, y) - w)) /
         std::sqrt(A * A + B * B + 1);
}

Eigen::Vector3d RegionPlane::Normal(const PinholeIntrinsics& intrinsics) const {
  // In COLMAP's pixel convention u = x + 0.5, w = a u + b v + c'. For the ray
  // r = K^-1 (u, v, 1) of a point X = r / w on the plane, w = m . r with
  // m = K^T (a, b, c'), so m . X = 1: m / |m| is the normal, 1 / |m| the
  // plane's distance from the camera.
  const double c_colmap = c - 0.5 * (a + b);
  const Eigen::Vector3d m(intrinsics.fx * a,
                          intrinsics.fy * b,
                          intrinsics.cx * a + intrinsics.cy * b + c_colmap);
  const double norm = m.norm();
  return norm > 0 ? Eigen::Vector3d(m / norm) : Eigen::Vector3d(0, 0, 1);
}

RegionPlane FitRegionPlane(const Grid<float>& inverse_depth,
                           const std::vector<int>& pixels,
                           const PlaneFitOptions& options) {
  RegionPlane plane;
  std::vector<int> valid;
  valid.reserve(pixels.size());
  for (const int p : pixels) {
    if (std::isfinite(inverse_depth.data[p])) valid.push_back(p);
  }
  plane.num_valid = static_cast<int>(valid.size());
  if (valid.size() < 3 ||
      valid.size() < kMinDepthFraction * static_cast<double>(pixels.size())) {
    return plane;
  }

  std::vector<float> values;
  values.reserve(valid.size());
  for (const int p : valid) values.push_back(inverse_depth.data[p]);
  const double scale = MedianOf(&values);
  // A region at or beyond infinity has no relative scale; it has no plane.
  if (!(scale > 0)) return plane;
  const double k = 100.0 / scale;

  std::vector<ScaledPoint> points;
  points.reserve(valid.size());
  for (const int p : valid) {
    points.push_back({static_cast<double>(p % inverse_depth.width),
                      static_cast<double>(p / inverse_depth.width),
                      k * inverse_depth.data[p]});
  }
  std::vector<int> scored;
  const size_t stride = std::max<size_t>(1, points.size() / kMaxScoredPixels);
  for (size_t i = 0; i < points.size(); i += stride) {
    scored.push_back(static_cast<int>(i));
  }

  const double threshold = options.inlier_threshold;
  const uint32_t seed = static_cast<uint32_t>(valid.size() * 2654435761u) ^
                        static_cast<uint32_t>(valid.front());
  ScaledPlane best;
  if (!RansacPlane(points, scored, threshold, options.max_iterations, seed, &best)) {
    // Only degenerate samples (e.g. a one-pixel-wide region): fit all.
    std::vector<int> all(points.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    if (!TotalLeastSquares(points, all, &best)) return plane;
  }
  RefitInBand(points, threshold, &best);

  plane.valid = true;
  plane.scale = scale;
  plane.a = best.A / k;
  plane.b = best.B / k;
  plane.c = best.C / k;
  plane.inlier_ratio = InlierRatio(plane, inverse_depth, pixels, threshold);
  return plane;
}

RegionPlane FitPlaneLeastSquares(const Grid<float>& inverse_depth,
                                 const std::vector<int>& pixels) {
  RegionPlane plane;
  std::vector<float> values;
  std::vector<int> valid;
  for (const int p : pixels) {
    if (std::isfinite(inverse_depth.data[p])) {
      valid.push_back(p);
      values.push_back(inverse_depth.data[p]);
    }
  }
  plane.num_valid = static_cast<int>(valid.size());
  if (valid.size() < 3) return plane;
  const double scale = MedianOf(&values);
  if (!(scale > 0)) return plane;
  const double k = 100.0 / scale;
  std::vector<ScaledPoint> points;
  std::vector<int> all;
  for (const int p : valid) {
    all.push_back(static_cast<int>(points.size()));
    points.push_back({static_cast<double>(p % inverse_depth.width),
                      static_cast<double>(p / inverse_depth.width),
                      k * inverse_depth.data[p]});
  }
  ScaledPlane fitted;
  if (!TotalLeastSquares(points, all, &fitted)) return plane;
  // Collinear pixels leave the plane's tilt across the line undetermined.
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const ScaledPoint& q : points) mean += Eigen::Vector2d(q.x, q.y);
  mean /= static_cast<double>(points.size());
  for (const ScaledPoint& q : points) {
    const Eigen::Vector2d d = Eigen::Vector2d(q.x, q.y) - mean;
    spread += d * d.transpose();
  }
  if (spread.determinant() <= 1e-9 * spread.squaredNorm()) return plane;
  plane.valid = true;
  plane.scale = scale;
  plane.a = fitted.A / k;
  plane.b = fitted.B / k;
  plane.c = fitted.C / k;
  return plane;
}

double InlierRatio(const RegionPlane& plane,
                   const Grid<float>& inverse_depth,
                   const std::vector<int>& pixels,
                   const double threshold) {
  int valid = 0;
  int inliers = 0;
  for (const int p : pixels) {
    const float w = inverse_depth.data[p];
    if (!std::isfinite(w)) continue;
    ++valid;
    inliers += plane.Distance(p % inverse_depth.width,
                              p / inverse_depth.width, w) <= threshold;
  }
  return valid > 0 ? static_cast<double>(inliers) / valid : 0.0;
}

namespace {

// Median residual (data - plane) of the region's pixels near (x, y); 0 when
// it has none with depth there.
double LocalResidual(const RegionPlane& plane,
                     const SimilarityData& data,
                     const int32_t id,
                     const int x,
                     const int y,
                     std::vector<double>* scratch) {
  const Grid<float>& w = *data.inverse_depth;
  const Grid<int32_t>& membership = *data.membership;
  scratch->clear();
  for (int dy = -kGapRadius; dy <= kGapRadius; ++dy) {
    for (int dx = -kGapRadius; dx <= kGapRadius; ++dx) {
      const int qx = x + dx;
      const int qy = y + dy;
      if (!w.Inside(qx, qy) || membership(qx, qy) != id) continue;
      const float value = w(qx, qy);
      if (!std::isfinite(value)) continue;
      scratch->push_back(value - plane.InverseDepthAt(qx, qy));
    }
  }
  if (scratch->empty()) return 0.0;
  std::nth_element(scratch->begin(), scratch->begin() + scratch->size() / 2,
                   scratch->end());
  return (*scratch)[scratch->size() / 2];
}

}  // namespace

double PlaneSimilarity(const RegionPlane& plane_i,
                       const RegionPlane& plane_j,
                       const std::vector<int>& meeting_pixels,
                       const int width,
                       const PinholeIntrinsics& intrinsics,
                       const double offset_scale,
                       const SimilarityData* data) {
  if (!plane_i.valid || !plane_j.valid) return -2.0;
  const double orientation =
      plane_i.Normal(intrinsics).dot(plane_j.Normal(intrinsics));
  std::vector<double> gaps;
  std::vector<double> scratch;
  gaps.reserve(meeting_pixels.size());
  for (const int p : meeting_pixels) {
    const int x = p % width;
    const int y = p / width;
    double wi = plane_i.InverseDepthAt(x, y);
    double wj = plane_j.InverseDepthAt(x, y);
    if (data != nullptr) {
      wi += LocalResidual(plane_i, *data, data->id_i, x, y, &scratch);
      wj += LocalResidual(plane_j, *data, data->id_j, x, y, &scratch);
    }
    gaps.push_back(wi > 0 && wj > 0
                       ? std::abs(wi - wj) / (0.5 * (wi + wj))
                       : std::numeric_limits<double>::infinity());
  }
  double offset = 1.0;
  if (!gaps.empty()) {
    std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
    offset = std::min(1.0, gaps[gaps.size() / 2] / offset_scale);
  }
  VLOG(3) << "similarity: orientation " << orientation << ", offset term "
          << offset << " over " << meeting_pixels.size() << " pixels";
  return orientation - offset;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
