// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The options both commands read (util/shared_options.inc): --Dvp.<name>.
// DvpPriorOptions and DvpPatchMatchOptions each have a field of each name;
// DvpSharedOptions holds what the command line or a project file said for
// both at once.
#pragma once

#include "colmap/mvs/dvp/util/option_spec.h"

namespace colmap {
namespace mvs {
namespace dvp {

constexpr char kDvpSharedSection[] = "Dvp";

struct DvpSharedOptions {
#define DVP_OPTION(type, name, default_value, min, max, unit, help) type name = default_value;
#include "colmap/mvs/dvp/util/shared_options.inc"
};

// Calls visit(spec, field) for each shared option: spec is its
// OptionSpec<T> (shared set), field(options) its T& in any options struct
// that has it (DvpSharedOptions, DvpPriorOptions, DvpPatchMatchOptions).
template <typename Visit>
void VisitDvpSharedOptions(Visit&& visit) {
#define DVP_OPTION(type, name, default_value, min, max, unit, help) \
  visit(MakeOptionSpec<type>(#name, min, max, unit, help, true),    \
        [](auto& options) -> auto& { return options.name; });
#include "colmap/mvs/dvp/util/shared_options.inc"
}

// Each shared option that `shared` sets away from its default, set in
// *options too: --Dvp.<name> wins over the command's own older spelling,
// which still sets it where --Dvp.<name> is left alone.
template <typename Options>
void ApplySharedOptions(const DvpSharedOptions& shared, Options* options) {
  const DvpSharedOptions defaults;
  VisitDvpSharedOptions([&](const auto&, auto field) {
    if (!(field(shared) == field(defaults))) field(*options) = field(shared);
  });
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
