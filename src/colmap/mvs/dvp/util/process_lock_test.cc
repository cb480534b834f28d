// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/process_lock.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/util/test_support.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

// A lock file's path, in a fresh folder of its own.
std::string LockPath(const std::string& name) {
  return (testing::NewTestDir("process_lock_" + name) / name).string();
}

TEST(ProcessLock, ASecondHolderIsRefusedByNameUntilTheFirstLetsGo) {
  const std::string path = LockPath("one.lock");
  auto first = std::make_unique<ProcessLock>(path, "dvp_test");
  try {
    ProcessLock second(path, "dvp_test");
    ADD_FAILURE() << "two holders";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Another dvp_test (pid " + std::to_string(getpid()) + ")"),
              std::string::npos) << what;
    EXPECT_NE(what.find(path), std::string::npos) << what;
  }
  first.reset();
  ProcessLock third(path, "dvp_test");  // released: no throw
}

// The shards of one run share the workspace's lock; a plain run is refused
// while any of them holds it, and they are refused while a plain run does.
TEST(ProcessLock, SharedHoldersCoexistAndExcludeAnExclusiveOne) {
  const std::string path = LockPath("shared.lock");
  auto a = std::make_unique<ProcessLock>(path, "dvp_test", LockMode::kShared);
  auto b = std::make_unique<ProcessLock>(path, "dvp_test", LockMode::kShared);
  EXPECT_THROW(ProcessLock(path, "dvp_test"), std::invalid_argument);
  a.reset();
  EXPECT_THROW(ProcessLock(path, "dvp_test"), std::invalid_argument);
  b.reset();
  auto plain = std::make_unique<ProcessLock>(path, "dvp_test");
  EXPECT_THROW(ProcessLock(path, "dvp_test", LockMode::kShared), std::invalid_argument);
}

// kill -9 leaves the lock file, but not the lock.
TEST(ProcessLock, AKilledHoldersLockIsFree) {
  const std::string path = LockPath("killed.lock");
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ProcessLock lock(path, "dvp_test");
    const char c = 'x';
    if (write(ready[1], &c, 1) != 1) _exit(1);
    pause();
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  EXPECT_THROW(ProcessLock(path, "dvp_test"), std::invalid_argument);
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  EXPECT_TRUE(fs::exists(path));
  ProcessLock after(path, "dvp_test");
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
