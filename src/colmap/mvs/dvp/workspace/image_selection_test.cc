// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/workspace/image_selection.h"

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/util/test_support.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

CompactSparseModel ModelOf(const std::vector<std::string>& names) {
  CompactSparseModel model;
  for (const std::string& name : names) model.views.push_back({name});
  return model;
}

TEST(ImageSelection, ListsTheViewsByName) {
  const CompactSparseModel model = ModelOf({"c.png", "a.png", "b.png"});
  EXPECT_EQ(ViewsByName(model), (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(SelectViews(model, ShardSelection(), "--T.image_names"), (std::vector<int>{1, 2, 0}));
}

// Shards split the order of the names, whatever the order of the file.
TEST(ImageSelection, SelectsAShardOrAListAndNamesAnUnknownImage) {
  const CompactSparseModel model = ModelOf({"c.png", "a.png", "b.png"});
  EXPECT_EQ(SelectViews(model, ShardSelection::Parse("1/2", "", "--T."), "--T.image_names"),
            (std::vector<int>{2}));
  EXPECT_EQ(SelectViews(model, ShardSelection::Parse("", "c.png,a.png", "--T."), "--T.image_names"),
            (std::vector<int>{1, 0}));
  testing::ExpectThrowNaming(
      [&] { SelectViews(model, ShardSelection::Parse("", "d.png", "--T."), "--T.image_names"); },
      "--T.image_names: the sparse model has no image d.png.");
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
