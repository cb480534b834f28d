// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/test_support.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

namespace colmap {
namespace mvs {
namespace dvp {
namespace testing {
namespace {

std::vector<std::filesystem::path>& TestDirs() {
  static std::vector<std::filesystem::path> dirs;
  return dirs;
}

pid_t& OwnerPid() {
  static pid_t pid = 0;
  return pid;
}

// Only the process that made the folders removes them: a forked child
// that exits normally (a death test) must leave its parent's files.
void RemoveTestDirs() {
  if (getpid() != OwnerPid()) return;
  for (const std::filesystem::path& dir : TestDirs()) {
    std::error_code error;
    std::filesystem::remove_all(dir, error);
  }
}

}  // namespace

std::filesystem::path NewTestDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("dvp_test_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  if (TestDirs().empty()) {
    OwnerPid() = getpid();
    std::atexit(RemoveTestDirs);
  }
  TestDirs().push_back(dir);
  return dir;
}

std::string FileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string InvalidArgumentOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace testing
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
