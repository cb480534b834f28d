// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/process_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "colmap/util/logging.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

std::string ReadOwner(int fd) {
  char buffer[32] = {0};
  const ssize_t n = ::pread(fd, buffer, sizeof(buffer) - 1, 0);
  std::string owner = n > 0 ? std::string(buffer, static_cast<size_t>(n)) : "";
  while (!owner.empty() && (owner.back() == '\n' || owner.back() == ' ')) owner.pop_back();
  return owner.empty() ? "unknown" : owner;
}

}  // namespace

ProcessLock::ProcessLock(const std::string& path, const std::string& command, LockMode mode) {
  std::error_code error;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), error);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  THROW_CHECK(fd_ >= 0) << "Cannot open the lock file " << path << " of " << command << ": "
                        << std::strerror(errno) << ". Check that the workspace is writable.";
  const int operation = mode == LockMode::kShared  ? LOCK_SH | LOCK_NB
                        : mode == LockMode::kWait ? LOCK_EX
                                                  : LOCK_EX | LOCK_NB;
  int result;
  do {
    result = ::flock(fd_, operation);
  } while (result != 0 && errno == EINTR);
  if (result != 0) {
    const int flock_error = errno;
    const std::string owner = ReadOwner(fd_);
    ::close(fd_);
    fd_ = -1;
    THROW_CHECK(flock_error != EWOULDBLOCK)
        << "Another " << command << " (pid " << owner
        << ") is running on this workspace: it holds the lock " << path
        << ". Wait for it to finish; two runs would write the same files.";
    THROW_CHECK(false) << "Cannot lock " << path << ": " << std::strerror(flock_error) << ".";
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  // The pid is for the message of a process that finds the lock taken.
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    LOG(WARNING) << "Cannot record this process in the lock file " << path << ": "
                 << std::strerror(errno);
  }
}

ProcessLock::~ProcessLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
