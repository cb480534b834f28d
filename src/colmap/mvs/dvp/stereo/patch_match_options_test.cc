// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Check() takes its ranges from the option tables and names the option.
#include "colmap/mvs/dvp/stereo/patch_match_options.h"

#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

std::string CheckError(const DvpPatchMatchOptions& options) {
  try {
    options.Check();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DvpPatchMatchOptions, DefaultsPass) { EXPECT_EQ(CheckError(DvpPatchMatchOptions()), ""); }

TEST(DvpPatchMatchOptions, ErrorsNameTheOptionAndItsRange) {
  DvpPatchMatchOptions options;
  options.kernel.window_radius = 0;
  EXPECT_EQ(CheckError(options),
            "--DvpPatchMatchStereo.window_radius is 0; it must be in [1, 10].");
  options = DvpPatchMatchOptions();
  options.kernel.geom_consistency_regularizer = -1;
  EXPECT_NE(CheckError(options).find("--DvpPatchMatchStereo.geom_consistency_regularizer"),
            std::string::npos);
  options = DvpPatchMatchOptions();
  options.kernel.depth_min = 5;
  options.kernel.depth_max = 2;
  EXPECT_NE(CheckError(options).find("depth_min"), std::string::npos);
  options = DvpPatchMatchOptions();
  options.kernel.normal_perturbation_deg = 100;
  EXPECT_EQ(CheckError(options),
            "--DvpPatchMatchStereo.normal_perturbation_deg is 100; it must be in [0, 90].");
  options = DvpPatchMatchOptions();
  options.cache_size = 0;
  EXPECT_EQ(CheckError(options), "--DvpPatchMatchStereo.cache_size is 0; it must be > 0.");
}

// Every row with a range is checked: its value just outside the range is
// refused, by the option's name.
TEST(DvpPatchMatchOptions, EveryRangeOfTheTablesIsChecked) {
  int num_ranges = 0;
  VisitDvpPatchMatchOptions([&](const auto& spec, auto field) {
    using T = std::decay_t<decltype(field(std::declval<DvpPatchMatchOptions&>()))>;
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      if (!spec.min.set) return;
      ++num_ranges;
      DvpPatchMatchOptions options;
      field(options) = spec.min.inclusive ? spec.min.value - 1 : spec.min.value;
      EXPECT_NE(CheckError(options).find(std::string(spec.name) + " is "), std::string::npos)
          << spec.name;
    }
  });
  EXPECT_GT(num_ranges, 30);
}

TEST(DvpPatchMatchOptions, PatchStepsStayWithinTheWindow) {
  DvpPatchMatchOptions options;
  options.kernel.window_radius = 3;
  options.kernel.centre_patch_step = 3;
  options.kernel.window_step = 4;
  EXPECT_EQ(CheckError(options),
            "--DvpPatchMatchStereo.window_step is 4; it must be at most window_radius (3).");
  options.kernel.window_step = 1;  // 7 x 7 samples
  EXPECT_NE(CheckError(options).find("at most 36 are supported"), std::string::npos);
}

TEST(DvpPatchMatchOptions, OptionNamesAreTheFieldNames) {
  // The kernel's angles are the only options named otherwise (in degrees).
  std::set<std::string> names;
  size_t count = 0;
  VisitDvpPatchMatchOptions([&](const auto& spec, auto) {
    names.insert(spec.name);
    ++count;
  });
  EXPECT_EQ(names.size(), count);
  for (const char* name : {"window_radius", "geom_consistency_regularizer",
                           "filter_min_num_consistent", "normal_perturbation_deg",
                           "planar_prior_normal_sigma_deg", "paper_configuration", "backend"}) {
    EXPECT_EQ(names.count(name), 1u) << name;
  }
  EXPECT_EQ(names.count("anchor_tries"), 0u);  // a constant of the method, no option
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
