// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>
#include <regex>

#include "colmap/util/logging.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

// What a failed write, flush or rename says beyond the system's reason.
std::string Reason(int error) {
  std::string reason = std::strerror(error);
  if (error == ENOSPC || error == EDQUOT || error == EFBIG || error == 0) {
    reason += "; the disk may be full (or a file size limit reached)";
  }
  return reason;
}

// The random part of TemporaryPath, drawn once per process.
uint32_t ProcessRandom() {
  static const uint32_t value = std::random_device()();
  return value;
}

void CreateParentFolder(const std::string& path) {
  const fs::path target(path);
  if (!target.has_parent_path()) return;
  std::error_code error;
  fs::create_directories(target.parent_path(), error);
  THROW_CHECK(!error) << "Cannot create the folder of " << path << ": " << error.message();
}

// Writes all of `bytes` to `fd`; returns 0 or the errno of the failure (a
// write that makes no progress counts as a full disk).
int WriteAll(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return ENOSPC;
    done += static_cast<size_t>(n);
  }
  return 0;
}

// Writes, flushes and closes the temporary; returns 0 or the errno.
int WriteTemporary(const std::string& tmp, const std::string& bytes) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  THROW_CHECK(fd >= 0) << "Cannot create " << tmp << " (the temporary of this file): "
                       << std::strerror(errno) << ". Check that the folder is writable.";
  int error = WriteAll(fd, bytes);
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  return error;
}

bool ProcessRuns(long pid) {
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

std::string TemporaryPath(const std::string& path) {
  static std::atomic<uint64_t> counter{0};
  char suffix[64];
  std::snprintf(suffix, sizeof(suffix), ".%ld-%08x-%llu.tmp", static_cast<long>(::getpid()),
                ProcessRandom(), static_cast<unsigned long long>(counter++));
  return path + suffix;
}

void WriteFileAtomically(const std::string& path, const std::string& bytes) {
  CreateParentFolder(path);
  const std::string tmp = TemporaryPath(path);
  int error = 0;
  try {
    error = WriteTemporary(tmp, bytes);
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  if (error == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(tmp.c_str());
    THROW_CHECK(false) << "Cannot write " << path << ": " << Reason(error) << ".";
  }
}

int RemoveStaleTemporaries(const std::string& dir) {
  static const std::regex kTemporary(R"(.*\.(\d+)-[0-9a-f]{8}-\d+\.tmp)");
  std::error_code error;
  if (!fs::is_directory(dir, error)) return 0;
  std::vector<fs::path> stale;
  for (auto it = fs::recursive_directory_iterator(dir, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    std::smatch match;
    const std::string name = it->path().filename().string();
    if (!it->is_regular_file(error) || !std::regex_match(name, match, kTemporary)) continue;
    const long pid = std::stol(match[1]);
    if (pid != ::getpid() && !ProcessRuns(pid)) stale.push_back(it->path());
  }
  for (const fs::path& path : stale) {
    if (fs::remove(path, error)) {
      LOG(INFO) << "Removed " << path.string() << ", left by a killed run.";
    }
  }
  return static_cast<int>(stale.size());
}

void CheckWritableDir(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  THROW_CHECK(!error) << "Cannot create the output folder " << dir << ": " << error.message()
                      << ".";
  const std::string probe = TemporaryPath((fs::path(dir) / ".write_test").string());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  THROW_CHECK(fd >= 0) << "Cannot write in the output folder " << dir << ": "
                       << std::strerror(errno) << ". Make it writable, or choose another.";
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
