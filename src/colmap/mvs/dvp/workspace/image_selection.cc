// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/workspace/image_selection.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace colmap {
namespace mvs {
namespace dvp {

std::vector<int> ViewsByName(const CompactSparseModel& model) {
  std::vector<int> views(model.views.size());
  std::iota(views.begin(), views.end(), 0);
  std::sort(views.begin(), views.end(),
            [&](int a, int b) { return model.views[a].name < model.views[b].name; });
  return views;
}

std::vector<int> SelectViews(const CompactSparseModel& model, const ShardSelection& selection,
                             const std::string& option) {
  const std::vector<int> all = ViewsByName(model);
  std::vector<std::string> names;
  std::vector<int> selected;
  for (size_t k = 0; k < all.size(); ++k) {
    names.push_back(model.views[all[k]].name);
    if (selection.Selects(k, names.back())) selected.push_back(all[k]);
  }
  const std::vector<std::string> unknown = selection.UnknownNames(names);
  if (!unknown.empty()) {
    throw std::invalid_argument(option + ": the sparse model has no image " + unknown.front() +
                                ".");
  }
  return selected;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
