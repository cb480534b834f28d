// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Reads stereo/patch-match.cfg with the semantics of COLMAP's
// patch_match_stereo: a reference image name, then a line that is
// `__auto__, N` (the N images sharing most sparse points with it, among those
// with a sufficient triangulation angle; ties by index), `__all__`, or
// explicit names.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "colmap/mvs/dvp/stereo/stereo_model.h"

namespace colmap {
namespace mvs {
namespace dvp {

struct StereoProblem {
  int ref_image_idx = -1;
  std::vector<int> src_image_idxs;
};

// Throws std::runtime_error naming the file and line for unknown images or a
// reference without a source line. Warns, naming the line, and computes
// once: a reference listed again (the first entry counts), a source listed
// twice; a reference listed as its own source is dropped from its sources.
// Of candidate sources (image index, shared points), the indices of the
// `max_num` that share most points, most first; ties by index, so the
// order is stable.
std::vector<int> MostSharedFirst(std::vector<std::pair<int, int>> candidates, size_t max_num);

std::vector<StereoProblem> ReadStereoProblems(const StereoModel& model, const std::string& config_path,
                                              double min_triangulation_angle_deg);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
