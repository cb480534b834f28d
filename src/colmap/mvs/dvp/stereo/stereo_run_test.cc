// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/stereo_run.h"

#include <sstream>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

TEST(StereoRun, TheImagesOfProblemsAreTheirReferencesAndSourcesSortedOnce) {
  const std::vector<StereoProblem> problems = {{4, {1, 2}}, {2, {4, 7}}, {0, {7}}};
  EXPECT_EQ(ImagesOf(problems), (std::vector<int>{0, 1, 2, 4, 7}));
  EXPECT_EQ(ImagesOf(problems, {true, false, false}), (std::vector<int>{1, 2, 4}));
  EXPECT_EQ(ImagesOf(problems, {false, true, true}), (std::vector<int>{0, 2, 4, 7}));
}

// The lines that tools/dvp_slurm.py reads (list_passes).
TEST(StereoRun, ListsEachPassWithItsScaleAndTheMapsItWrites) {
  StereoRun run;
  run.problems = {{0, {1}}, {1, {0}}};
  run.num_scales = 2;
  run.schedule = MakeSchedule(run.num_scales, /*geom_consistency=*/true, /*num_geom_passes=*/1);
  run.output_type = MapType::kGeometric;
  std::ostringstream out;
  ListPasses(run, out);
  EXPECT_EQ(out.str(),
            "pass 0 scale 1/2 photometric\n"
            "pass 1 scale 1/2 geometric-final\n"
            "pass 2 scale 2/2 photometric writes photometric maps\n"
            "pass 3 scale 2/2 geometric-final writes geometric maps\n"
            "problems 2\n"
            "output geometric\n");
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
