// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "textureless_points.h"

#include "parallel.h"

#include "colmap/util/logging.h"

#include <cmath>

namespace colmap {
namespace dvp_eval {

TexturelessVotes::TexturelessVotes(const std::vector<Eigen::Vector3f>& points,
                                   const TexturelessLabelOptions& options)
    : points_(points),
      options_(options),
      num_seen_(points.size(), 0),
      num_textureless_(points.size(), 0) {}

void TexturelessVotes::AddView(const View& view,
                               const FloatMap& gt_depth,
                               const ByteMap& mask) {
  const size_t width = view.Width();
  const size_t height = view.Height();
  THROW_CHECK(gt_depth.GetWidth() == width && gt_depth.GetHeight() == height &&
              mask.GetWidth() == width && mask.GetHeight() == height)
      << view.Name() << ": GT depth map (" << gt_depth.GetWidth() << "x"
      << gt_depth.GetHeight() << ") or textureless mask (" << mask.GetWidth()
      << "x" << mask.GetHeight() << ") differs from the camera (" << width
      << "x" << height << "); regenerate the scene.";
  ParallelForRanges(
      points_.size(), options_.num_threads,
      [&](const size_t begin, const size_t end) {
        for (size_t i = begin; i < end; ++i) {
          const Eigen::Vector3d pixel =
              view.WorldToPixel(points_[i].cast<double>());
          if (pixel.z() <= 0.0) continue;
          const long col = std::lround(pixel.x());
          const long row = std::lround(pixel.y());
          if (col < 0 || row < 0 || col >= static_cast<long>(width) ||
              row >= static_cast<long>(height)) {
            continue;
          }
          const float gt = gt_depth.Get(row, col);
          if (!(gt > 0.0f) ||
              std::abs(pixel.z() - gt) > options_.max_relative_depth * gt) {
            continue;
          }
          if (num_seen_[i] == UINT16_MAX) continue;
          ++num_seen_[i];
          num_textureless_[i] += mask.Get(row, col) >= 128;
        }
      });
}

std::vector<uint8_t> TexturelessVotes::Labels() const {
  std::vector<uint8_t> labels(points_.size(), 0);
  for (size_t i = 0; i < points_.size(); ++i) {
    labels[i] = num_seen_[i] > 0 && 2 * num_textureless_[i] >= num_seen_[i];
  }
  return labels;
}

}  // namespace dvp_eval
}  // namespace colmap
