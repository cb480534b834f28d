// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The images of a sparse model that a run works on: all, in the order of
// their names (progress lines in a stable order, and the order that shards
// split), or those of a shard or a list (util/shard_selection.h).
#pragma once

#include <string>
#include <vector>

#include "colmap/mvs/dvp/util/compact_sparse_model.h"
#include "colmap/mvs/dvp/util/shard_selection.h"

namespace colmap {
namespace mvs {
namespace dvp {

// The indices of model.views, sorted by name.
std::vector<int> ViewsByName(const CompactSparseModel& model);

// The views of ViewsByName that `selection` takes. A listed name the model
// lacks throws std::invalid_argument naming `option` and the name.
std::vector<int> SelectViews(const CompactSparseModel& model, const ShardSelection& selection,
                             const std::string& option);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
