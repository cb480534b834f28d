// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/shard_selection.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

const char kPrefix[] = "--Test.";

TEST(ShardSelection, ShardsPartitionThePositions) {
  int taken[7] = {0};
  for (int i = 0; i < 3; ++i) {
    const ShardSelection s = ShardSelection::Parse(std::to_string(i) + "/3", "", kPrefix);
    EXPECT_FALSE(s.All());
    for (int k = 0; k < 7; ++k) taken[k] += s.Selects(k, "any");
  }
  for (int k = 0; k < 7; ++k) EXPECT_EQ(taken[k], 1) << k;
  EXPECT_TRUE(ShardSelection::Parse("0/3", "", kPrefix).Selects(3, "x"));
  EXPECT_FALSE(ShardSelection::Parse("1/3", "", kPrefix).Selects(3, "x"));
}

TEST(ShardSelection, EmptyOptionsAndOneShardSelectEverything) {
  EXPECT_TRUE(ShardSelection::Parse("", "", kPrefix).All());
  EXPECT_TRUE(ShardSelection::Parse("0/1", "", kPrefix).All());
  EXPECT_TRUE(ShardSelection().Selects(5, "x"));
}

TEST(ShardSelection, AListSelectsItsNamesAnywhere) {
  const ShardSelection s = ShardSelection::Parse("", "b.png, a.png,b.png", kPrefix);
  EXPECT_TRUE(s.Selects(0, "a.png"));
  EXPECT_TRUE(s.Selects(9, "b.png"));
  EXPECT_FALSE(s.Selects(1, "c.png"));
  EXPECT_EQ(s.Describe(), "2 listed images");
  EXPECT_EQ(s.UnknownNames({"a.png", "c.png"}), std::vector<std::string>{"b.png"});
}

TEST(ShardSelection, LockFilesDifferPerShardAndList) {
  const auto lock = [](const std::string& shard, const std::string& names) {
    return ShardSelection::Parse(shard, names, kPrefix).LockFileName(".x");
  };
  EXPECT_EQ(lock("1/3", ""), ".x.shard1of3.lock");
  EXPECT_NE(lock("1/3", ""), lock("2/3", ""));
  EXPECT_EQ(lock("", "a,b"), lock("", "b,a"));
  EXPECT_NE(lock("", "a,b"), lock("", "a,c"));
}

TEST(ShardSelection, BadValuesAreRefusedByName) {
  for (const std::string bad : {"3/3", "1", "-1/3", "1/0", "a/3", "1/3/4", "/3"}) {
    try {
      ShardSelection::Parse(bad, "", kPrefix);
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--Test.shard"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(ShardSelection::Parse("0/2", "a.png", kPrefix), std::invalid_argument);
  EXPECT_THROW(ShardSelection::Parse("", " , ", kPrefix), std::invalid_argument);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
