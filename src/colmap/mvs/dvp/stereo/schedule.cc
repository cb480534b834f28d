// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/schedule.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// The most scales the automatic choice (num_scales -1) takes.
constexpr int kMaxAutoScales = 8;

}  // namespace

MapType MapTypeOf(const SchedulePass& pass) {
  return pass.geometric ? MapType::kGeometric : MapType::kPhotometric;
}

std::vector<SchedulePass> MakeSchedule(int num_scales, bool geom_consistency,
                                       int num_geom_passes) {
  std::vector<SchedulePass> schedule;
  int index = 0;
  for (int scale = num_scales - 1; scale >= 0; --scale) {
    // The maps are written at the finest scale, by the last pass of each
    // type: photometric maps by the photometric pass, geometric ones by
    // the last geometric pass.
    schedule.push_back({index++, scale, /*geometric=*/false, "photometric", scale == 0});
    if (!geom_consistency) continue;
    for (int g = 0; g < num_geom_passes; ++g) {
      const bool last = g + 1 == num_geom_passes;
      schedule.push_back({index++, scale, /*geometric=*/true,
                          last ? "geometric-final" : "geometric", scale == 0 && last});
    }
  }
  return schedule;
}

int NumScalesFor(int num_scales_option, int max_side, int coarsest_max_size) {
  if (num_scales_option >= 0) return num_scales_option;
  int num_scales = 1;
  while ((max_side >> (num_scales - 1)) > coarsest_max_size && num_scales < kMaxAutoScales) {
    ++num_scales;
  }
  return num_scales;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
