// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Options of `colmap dvp_patch_match_stereo` (--DvpPatchMatchStereo.<name>).
// Every option is a row of a table, which gives its name, type, default,
// range, unit and help: the kernel's parameters in kernel/kernel_params.inc
// (`kernel`), the others in patch_match_options.inc, and the options both
// commands share in util/shared_options.inc. What a run does with them is
// decided once, by ResolveRunSettings (run_settings.h).
#pragma once

#include <string>
#include <vector>

#include "colmap/mvs/dvp/kernel/pass_context.h"
#include "colmap/mvs/dvp/util/option_spec.h"
#include "colmap/mvs/dvp/util/shard_selection.h"
#include "colmap/mvs/dvp/util/shared_options.h"

namespace colmap {
namespace mvs {
namespace dvp {

constexpr char kDvpPatchMatchSection[] = "DvpPatchMatchStereo";

// The kernel's parameters as the options give them: KernelParams' fields
// but angles, which are in degrees (<name>_deg), and without the per-pass
// fields and the method's constants (DVP_FIXED).
struct KernelOptions {
#define DVP_OPTION(type, name, default_value, min, max, unit, help) type name = default_value;
#define DVP_ANGLE(name, default_deg, min_deg, max_deg, help) double name##_deg = default_deg;
#include "colmap/mvs/dvp/kernel/kernel_params.inc"
};

struct DvpPatchMatchOptions {
#define DVP_OPTION(type, name, default_value, min, max, unit, help) type name = default_value;
#include "colmap/mvs/dvp/stereo/patch_match_options.inc"
#define DVP_OPTION(type, name, default_value, min, max, unit, help) type name = default_value;
#include "colmap/mvs/dvp/util/shared_options.inc"
  KernelOptions kernel;

  // Throws std::invalid_argument naming the option and the valid range.
  void Check() const;

  // gpu_index as numbers: empty for -1 or empty (all GPUs). Throws
  // std::invalid_argument naming the option when it is no list of integers
  // >= 0 (or -1 alone).
  std::vector<int> GpuIndices() const;

  // shard and image_names; throws std::invalid_argument as Check() does.
  ShardSelection Selection() const;
};

// Calls visit(spec, field) for each option, in the tables' order: spec is
// its OptionSpec<T>, field(options) its T& in a DvpPatchMatchOptions.
template <typename Visit>
void VisitDvpPatchMatchOptions(Visit&& visit) {
#define DVP_OPTION(type, name, default_value, min, max, unit, help) \
  visit(MakeOptionSpec<type>(#name, min, max, unit, help),          \
        [](auto& options) -> auto& { return options.name; });
#include "colmap/mvs/dvp/stereo/patch_match_options.inc"
  VisitDvpSharedOptions(visit);
#define DVP_OPTION(type, name, default_value, min, max, unit, help) \
  visit(MakeOptionSpec<type>(#name, min, max, unit, help),          \
        [](auto& options) -> auto& { return options.kernel.name; });
#define DVP_ANGLE(name, default_deg, min_deg, max_deg, help)                     \
  visit(MakeOptionSpec<double>(#name "_deg", min_deg, max_deg, "deg", help),     \
        [](auto& options) -> auto& { return options.kernel.name##_deg; });
#include "colmap/mvs/dvp/kernel/kernel_params.inc"
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
