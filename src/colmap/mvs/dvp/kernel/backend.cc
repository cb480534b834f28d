// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/backend.h"

namespace colmap {
namespace mvs {
namespace dvp {

void CheckPassInputSizes(const PassProblem& problem) {
  const size_t n = static_cast<size_t>(problem.ref_image->width) * problem.ref_image->height;
  if (!problem.random_init && problem.init_planes != nullptr &&
      problem.init_planes->size() != n) {
    throw std::invalid_argument("init planes size");
  }
  if (problem.area_planes != nullptr && !problem.area_planes->empty() &&
      problem.area_planes->size() != n) {
    throw std::invalid_argument("area planes size");
  }
  if (problem.prior_inverse_depth != nullptr && !problem.prior_inverse_depth->Empty() &&
      problem.prior_inverse_depth->data.size() != n) {
    throw std::invalid_argument("prior inverse depth size");
  }
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
