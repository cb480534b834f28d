// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/stereo_run.h"

#include <algorithm>

namespace colmap {
namespace mvs {
namespace dvp {

std::vector<int> ImagesOf(const std::vector<StereoProblem>& problems) {
  return ImagesOf(problems, std::vector<bool>(problems.size(), true));
}

std::vector<int> ImagesOf(const std::vector<StereoProblem>& problems,
                          const std::vector<bool>& selected) {
  std::vector<int> images;
  for (size_t i = 0; i < problems.size(); ++i) {
    if (!selected[i]) continue;
    images.push_back(problems[i].ref_image_idx);
    images.insert(images.end(), problems[i].src_image_idxs.begin(),
                  problems[i].src_image_idxs.end());
  }
  std::sort(images.begin(), images.end());
  images.erase(std::unique(images.begin(), images.end()), images.end());
  return images;
}

void ListPasses(const StereoRun& run, std::ostream& out) {
  for (const SchedulePass& pass : run.schedule) {
    out << "pass " << pass.index << " scale " << run.num_scales - pass.scale << "/"
        << run.num_scales << " " << pass.name;
    if (pass.write_maps) out << " writes " << MapTypeName(MapTypeOf(pass)) << " maps";
    out << "\n";
  }
  out << "problems " << run.problems.size() << "\noutput " << MapTypeName(run.output_type)
      << std::endl;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
