// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Options of the depth-edge aligned prior (--DvpPriors.<name>): each a row
// of prior_options.inc, which gives its name, type, default, range, unit
// and help, or of util/shared_options.inc (paper_configuration).
#pragma once

#include <string>

#include "colmap/mvs/dvp/util/option_spec.h"
#include "colmap/mvs/dvp/util/shard_selection.h"
#include "colmap/mvs/dvp/util/shared_options.h"

namespace colmap {
namespace mvs {
namespace dvp {

constexpr char kDvpPriorSection[] = "DvpPriors";

struct DvpPriorOptions {
#define DVP_OPTION(type, name, default_value, min, max, unit, help) type name = default_value;
#include "colmap/mvs/dvp/priors/prior_options.inc"
#define DVP_OPTION(type, name, default_value, min, max, unit, help) type name = default_value;
#include "colmap/mvs/dvp/util/shared_options.inc"

  // mono_depth_path, or <workspace>/mono_depth when it is empty.
  std::string MonoDepthDir(const std::string& workspace_path) const;

  // cross_view_weight, or 0 in the paper's configuration.
  double CrossViewWeight() const { return paper_configuration ? 0.0 : cross_view_weight; }

  double InlierThreshold() const {
    return inlier_threshold > 0 ? inlier_threshold : delta;
  }

  // Logs the offending option and returns false when an option is invalid.
  bool Check() const;
  // shard and image_names; throws std::invalid_argument naming the option.
  ShardSelection Selection() const;
};

// Calls visit(spec, field) for each option, in the tables' order: spec is
// its OptionSpec<T>, field(options) its T& in a DvpPriorOptions.
template <typename Visit>
void VisitDvpPriorOptions(Visit&& visit) {
#define DVP_OPTION(type, name, default_value, min, max, unit, help) \
  visit(MakeOptionSpec<type>(#name, min, max, unit, help),          \
        [](auto& options) -> auto& { return options.name; });
#include "colmap/mvs/dvp/priors/prior_options.inc"
  VisitDvpSharedOptions(visit);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
