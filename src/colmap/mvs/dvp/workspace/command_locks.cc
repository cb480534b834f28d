// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/workspace/command_locks.h"

namespace colmap {
namespace mvs {
namespace dvp {

CommandLocks::CommandLocks(const WorkspacePaths& paths, const std::string& command,
                           const ShardSelection& shard)
    : workspace_(paths.LockPrefix(command) + ".lock", command,
                 shard.All() ? LockMode::kExclusive : LockMode::kShared) {
  if (!shard.All()) {
    shard_ = std::make_unique<ProcessLock>(shard.LockFileName(paths.LockPrefix(command)),
                                           command + " of " + shard.Describe());
  }
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
