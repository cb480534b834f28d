// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/schedule.h"

#include <string>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

TEST(Schedule, RunsCoarsestFirstAndWritesMapsByTheLastPassOfEachTypeAtTheFinestScale) {
  const std::vector<SchedulePass> schedule =
      MakeSchedule(/*num_scales=*/2, /*geom_consistency=*/true, /*num_geom_passes=*/2);
  ASSERT_EQ(schedule.size(), 6u);
  for (size_t k = 0; k < schedule.size(); ++k) EXPECT_EQ(schedule[k].index, static_cast<int>(k));
  EXPECT_EQ(schedule[0].scale, 1);
  EXPECT_EQ(schedule[3].scale, 0);
  EXPECT_EQ(std::string(schedule[2].name), "geometric-final");
  EXPECT_FALSE(schedule[2].write_maps);  // not the finest scale
  EXPECT_TRUE(schedule[3].write_maps);   // photometric, finest
  EXPECT_FALSE(schedule[4].write_maps);  // geometric, not the last
  EXPECT_TRUE(schedule[5].write_maps);
  EXPECT_EQ(MapTypeOf(schedule[3]), MapType::kPhotometric);
  EXPECT_EQ(MapTypeOf(schedule[5]), MapType::kGeometric);
}

TEST(Schedule, WithoutGeometricConsistencyHasOnePhotometricPassPerScale) {
  const std::vector<SchedulePass> schedule = MakeSchedule(3, false, 2);
  ASSERT_EQ(schedule.size(), 3u);
  for (const SchedulePass& pass : schedule) EXPECT_FALSE(pass.geometric);
  EXPECT_TRUE(schedule.back().write_maps);
}

TEST(Schedule, ChoosesScalesUntilTheCoarsestFitsAndKeepsAnExplicitChoice) {
  EXPECT_EQ(NumScalesFor(-1, 1000, 1000), 1);
  EXPECT_EQ(NumScalesFor(-1, 1001, 1000), 2);
  EXPECT_EQ(NumScalesFor(-1, 3200, 400), 4);
  EXPECT_EQ(NumScalesFor(-1, 1 << 20, 1), 8);  // at most kMaxAutoScales
  EXPECT_EQ(NumScalesFor(3, 100, 1000), 3);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
