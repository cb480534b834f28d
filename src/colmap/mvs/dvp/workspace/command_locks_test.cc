// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/workspace/command_locks.h"

#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/util/test_support.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

ShardSelection Shard(const std::string& shard) {
  return ShardSelection::Parse(shard, "", "--Test.");
}

TEST(CommandLocks, ASecondRunOfTheCommandIsRefusedByName) {
  const WorkspacePaths paths(testing::NewTestDir("command_locks_second").string());
  const CommandLocks first(paths, "dvp_a", ShardSelection());
  testing::ExpectThrowNaming([&] { CommandLocks second(paths, "dvp_a", ShardSelection()); },
                             "Another dvp_a");
  testing::ExpectThrowNaming([&] { CommandLocks shard(paths, "dvp_a", Shard("0/2")); },
                             paths.LockPrefix("dvp_a") + ".lock");
  // The other command's files are not this one's.
  const CommandLocks other(paths, "dvp_b", ShardSelection());
  EXPECT_TRUE(std::filesystem::exists(paths.LockPrefix("dvp_b") + ".lock"));
}

TEST(CommandLocks, ShardsRunSideBySideButEachOnce) {
  const WorkspacePaths paths(testing::NewTestDir("command_locks_shards").string());
  auto first = std::make_unique<CommandLocks>(paths, "dvp_a", Shard("0/2"));
  const CommandLocks second(paths, "dvp_a", Shard("1/2"));
  testing::ExpectThrowNaming([&] { CommandLocks again(paths, "dvp_a", Shard("0/2")); },
                             "Another dvp_a of shard 0/2");
  testing::ExpectThrowNaming([&] { CommandLocks all(paths, "dvp_a", ShardSelection()); },
                             "Another dvp_a");
  first.reset();
  const CommandLocks again(paths, "dvp_a", Shard("0/2"));  // released: no throw
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
