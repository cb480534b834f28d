// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// One process at a time per workspace and command: two runs of one command
// on one workspace would write the same files. The lock is an flock(2) on a
// file that holds the owner's pid, so the kernel releases it when its owner
// dies (kill -9 included) and a stale lock file never blocks a later run.
// The shards of a sharded run (util/shard_selection) share the workspace's
// lock and each holds its own shard's lock exclusively: shards run side by
// side, a plain run is refused while any shard runs, and vice versa.
#pragma once

#include <string>

namespace colmap {
namespace mvs {
namespace dvp {

enum class LockMode {
  kExclusive,  // one holder; refused at once when taken
  kShared,     // any number of kShared holders, refused while a kExclusive one holds it
  kWait,       // one holder; waits for the others (short critical sections)
};

class ProcessLock {
 public:
  // Takes the lock of `path` (created if needed) or throws
  // std::invalid_argument naming `command`, the owner's pid and the file.
  ProcessLock(const std::string& path, const std::string& command,
              LockMode mode = LockMode::kExclusive);
  ~ProcessLock();
  ProcessLock(const ProcessLock&) = delete;
  ProcessLock& operator=(const ProcessLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
