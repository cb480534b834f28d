// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The locks one command's run holds on a workspace (util/process_lock.h),
// the same for both commands: stereo/.<command>.lock, exclusive for a run of
// everything and shared by the shards of a sharded run, each of which also
// holds its own shard's lock (stereo/.<command>.<shard>.lock) exclusively.
#pragma once

#include <memory>
#include <string>

#include "colmap/mvs/dvp/util/process_lock.h"
#include "colmap/mvs/dvp/util/shard_selection.h"
#include "colmap/mvs/dvp/workspace/workspace_paths.h"

namespace colmap {
namespace mvs {
namespace dvp {

class CommandLocks {
 public:
  // Takes the locks or throws std::invalid_argument naming the command, the
  // owner's pid and the lock file (ProcessLock).
  CommandLocks(const WorkspacePaths& paths, const std::string& command,
               const ShardSelection& shard);

 private:
  const ProcessLock workspace_;
  std::unique_ptr<ProcessLock> shard_;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
