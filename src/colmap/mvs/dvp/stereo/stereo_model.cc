// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/stereo_model.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "colmap/geometry/triangulation.h"
#include "colmap/mvs/dvp/stereo/depth_range.h"
#include "colmap/mvs/dvp/workspace/workspace_paths.h"
#include "colmap/math/math.h"
#include "colmap/util/logging.h"
#include "colmap/util/misc.h"
#include "colmap/util/string.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// The percentile of a pair's triangulation angles that `__auto__` ranks
// source images by, as COLMAP's patch_match_stereo does.
constexpr float kTriangulationAnglePercentile = 75.0f;

// The inverted index of the tracks (the points of each image) is built for
// a block of images at a time, holding at most this share of the
// observations. The whole index would add 4 bytes per observation to the
// run's peak memory, which grows with the number of images; each block
// costs one more scan of the tracks.
constexpr size_t kInvertedIndexBlocks = 8;

// Images [first, end) of the next block after `first`: as many as keep the
// block's observations within `max_observations` (one image at least).
size_t BlockEnd(const std::vector<size_t>& begin, size_t first, size_t max_observations) {
  size_t end = first + 1;
  while (end + 1 < begin.size() && begin[end + 1] - begin[first] <= max_observations) ++end;
  return end;
}

}  // namespace

// Scratch arrays of the overlap computation, one entry per image.
struct StereoModel::OverlapScratch {
  std::vector<Eigen::Vector3d> proj_centers;
  std::vector<int> num_pairs;      // shared points with the current image
  std::vector<size_t> angle_end;   // where each image's angles end
};

StereoModel::StereoModel(const CompactSparseModel& model, const std::string& images_dir) {
  images_.reserve(model.views.size());
  for (const CompactSparseModel::View& view : model.views) {
    name_to_idx_.emplace(view.name, static_cast<int>(names_.size()));
    names_.push_back(view.name);
    images_.emplace_back(JoinPaths(images_dir, view.name), view.width, view.height, view.K, view.R,
                         view.T);
  }
  ComputeFromPoints(model);
}

StereoModel::StereoModel(const Model& model) {
  images_ = model.images;
  CompactSparseModel points;
  for (size_t i = 0; i < images_.size(); ++i) {
    names_.push_back(model.GetImageName(static_cast<int>(i)));
    name_to_idx_.emplace(names_.back(), static_cast<int>(i));
  }
  for (const Model::Point& point : model.points) {
    points.xyz.insert(points.xyz.end(), {point.x, point.y, point.z});
    for (const int v : point.track) points.track_views.push_back(v);
    points.track_begin.push_back(points.track_views.size());
  }
  ComputeFromPoints(points);
}

StereoModel StereoModel::Read(const std::string& workspace_path, const std::string& format) {
  std::string format_lower = format;
  StringToLower(&format_lower);
  if (format_lower == "colmap") {
    const WorkspacePaths paths(workspace_path);
    return StereoModel(ReadCompactSparseModel(paths.SparseDir()), paths.ImagesDir());
  }
  Model model;
  model.Read(workspace_path, format);
  return StereoModel(model);
}

int StereoModel::FindImage(const std::string& name) const {
  const auto it = name_to_idx_.find(name);
  return it == name_to_idx_.end() ? -1 : it->second;
}

void StereoModel::Downsize(int max_size) {
  for (Image& image : images_) image.Downsize(max_size, max_size);
}

// One image at a time: its points through the inverted index, its depths
// and, per overlapping image, the triangulation angles of their shared
// points, which are reduced to their percentile and dropped before the next
// image. The float and double math is mvs::Model's, expression for
// expression; the order in which points come differs, which neither a sort
// nor a percentile (an order statistic) sees.
void StereoModel::ComputeFromPoints(const CompactSparseModel& points) {
  const size_t num_images = images_.size();
  const size_t num_points = points.NumPoints();
  THROW_CHECK_LT(num_points, std::numeric_limits<uint32_t>::max());
  std::vector<size_t> begin(num_images + 1, 0);
  for (size_t e = 0; e < points.track_views.size(); ++e) {
    const int v = points.track_views[e];
    THROW_CHECK(v >= 0 && static_cast<size_t>(v) < num_images) << "track of a missing image";
    ++begin[v + 1];
  }
  std::partial_sum(begin.begin(), begin.end(), begin.begin());
  OverlapScratch scratch;
  scratch.proj_centers.resize(num_images);
  for (size_t i = 0; i < num_images; ++i) {
    Eigen::Vector3f C;
    ComputeProjectionCenter(images_[i].GetR(), images_[i].GetT(), C.data());
    scratch.proj_centers[i] = C.cast<double>();
  }
  scratch.num_pairs.assign(num_images, 0);
  scratch.angle_end.assign(num_images, 0);
  depth_ranges_.assign(num_images, {-1.0f, -1.0f});
  overlaps_.assign(num_images, {});
  const size_t max_block = points.track_views.size() / kInvertedIndexBlocks + 1;
  std::vector<uint32_t> points_of_block;
  for (size_t first = 0; first < num_images;) {
    const size_t end = BlockEnd(begin, first, max_block);
    points_of_block.assign(begin[end] - begin[first], 0);
    std::vector<size_t> next(begin.begin() + first, begin.begin() + end);
    for (size_t p = 0; p < num_points; ++p) {
      for (size_t e = points.track_begin[p]; e < points.track_begin[p + 1]; ++e) {
        const size_t v = static_cast<size_t>(points.track_views[e]);
        if (v >= first && v < end) points_of_block[next[v - first]++ - begin[first]] = p;
      }
    }
    for (size_t r = first; r < end; ++r) {
      ComputeImage(points, r, &points_of_block[begin[r] - begin[first]], begin[r + 1] - begin[r],
                   &scratch);
    }
    first = end;
  }
}

void StereoModel::ComputeImage(const CompactSparseModel& points, size_t r,
                               const uint32_t* points_of_image, size_t num,
                               OverlapScratch* scratch) {
  const Image& image = images_[r];
  std::vector<int>& num_pairs = scratch->num_pairs;
  std::vector<size_t>& angle_end = scratch->angle_end;
  std::vector<float> depths;
  std::vector<int> overlapping;
  for (size_t k = 0; k < num; ++k) {
    const size_t p = points_of_image[k];
    const Eigen::Vector3f X(points.xyz[3 * p], points.xyz[3 * p + 1], points.xyz[3 * p + 2]);
    const float depth =
        Eigen::Map<const Eigen::Vector3f>(&image.GetR()[6]).dot(X) + image.GetT()[2];
    if (depth > 0) depths.push_back(depth);
    for (size_t e = points.track_begin[p]; e < points.track_begin[p + 1]; ++e) {
      const int v = points.track_views[e];
      if (v != static_cast<int>(r) && num_pairs[v]++ == 0) overlapping.push_back(v);
    }
  }
  depth_ranges_[r] = StretchedDepthRange(&depths);

  std::sort(overlapping.begin(), overlapping.end());
  size_t total = 0;
  for (const int v : overlapping) {
    angle_end[v] = total;  // where v's angles start; advanced to their end below
    total += num_pairs[v];
  }
  std::vector<float> angles(total);
  for (size_t k = 0; k < num; ++k) {
    const size_t p = points_of_image[k];
    const Eigen::Vector3d X(points.xyz[3 * p], points.xyz[3 * p + 1], points.xyz[3 * p + 2]);
    for (size_t e = points.track_begin[p]; e < points.track_begin[p + 1]; ++e) {
      const int v = points.track_views[e];
      if (v == static_cast<int>(r)) continue;
      // The angle is symmetric in the two centres, to the bit.
      const float angle =
          CalculateTriangulationAngle(scratch->proj_centers[r], scratch->proj_centers[v], X);
      angles[angle_end[v]++] = angle;
    }
  }
  overlaps_[r].reserve(overlapping.size());
  std::vector<float> pair_angles;
  for (const int v : overlapping) {
    pair_angles.assign(angles.begin() + (angle_end[v] - num_pairs[v]),
                       angles.begin() + angle_end[v]);
    overlaps_[r].push_back(
        {v, num_pairs[v], Percentile(pair_angles, kTriangulationAnglePercentile)});
    num_pairs[v] = 0;
  }
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
