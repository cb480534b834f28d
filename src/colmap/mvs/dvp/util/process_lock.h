// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// One process at a time per workspace and command: two runs of one command
// on one workspace would write the same files. The lock is an flock(2) on a
// file that holds the owner's pid, so the kernel releases it when its owner
// dies (kill -9 included) and a stale lock file never blocks a later run.
#pragma once

#include <string>

namespace colmap {
namespace mvs {
namespace dvp {

class ProcessLock {
 public:
  // Takes the lock of `path` (created if needed) or throws
  // std::invalid_argument naming `command`, the owner's pid and the file.
  ProcessLock(const std::string& path, const std::string& command);
  ~ProcessLock();
  ProcessLock(const ProcessLock&) = delete;
  ProcessLock& operator=(const ProcessLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
