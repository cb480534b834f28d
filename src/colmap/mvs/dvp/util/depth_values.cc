// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/depth_values.h"

#include <cmath>
#include <cstddef>
#include <sstream>

namespace colmap {
namespace mvs {
namespace dvp {

std::string DescribeInvalidDepths(const std::vector<float>& values, int width,
                                  const std::string& path) {
  size_t num_negative = 0, first_negative = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) return path + " holds NaN or infinite values";
    if (values[i] < 0 && num_negative++ == 0) first_negative = i;
  }
  if (num_negative == 0) return "";
  std::ostringstream why;
  why << path << " holds " << num_negative << " negative depths of " << values.size()
      << " (the first " << values[first_negative] << " at pixel ("
      << first_negative % static_cast<size_t>(width) << ", "
      << first_negative / static_cast<size_t>(width)
      << ")); a depth is 0 (none) or positive, so the map was damaged or not written by "
         "colmap-dvp";
  return why.str();
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
