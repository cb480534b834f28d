// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Which GT points lie on textureless surfaces. A GT point is textureless
// when, among the GT views that see it (it projects inside the view and its
// camera depth is within max_relative_depth of the GT depth map there), at
// least half mark that pixel textureless in gt/textureless/ (value >= 128).
// Points seen by no view are not textureless. Textureless completeness is
// the cloud completeness restricted to these points (same cells, same
// tolerances).
#pragma once

#include "scene_io.h"

#include <cstdint>
#include <vector>

namespace colmap {
namespace dvp_eval {

struct TexturelessLabelOptions {
  double max_relative_depth = 0.01;
  int num_threads = -1;
};

// Votes are added one view at a time so that the GT maps of a large scene
// need not be in memory together.
class TexturelessVotes {
 public:
  TexturelessVotes(const std::vector<Eigen::Vector3f>& points,
                   const TexturelessLabelOptions& options);

  // gt_depth and mask must have the size of the view's camera.
  void AddView(const View& view, const FloatMap& gt_depth, const ByteMap& mask);

  // One flag per point (1 = textureless).
  std::vector<uint8_t> Labels() const;

 private:
  const std::vector<Eigen::Vector3f>& points_;
  TexturelessLabelOptions options_;
  std::vector<uint16_t> num_seen_;
  std::vector<uint16_t> num_textureless_;
};

}  // namespace dvp_eval
}  // namespace colmap
