// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/atomic_file.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/util/test_support.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;
using testing::InvalidArgumentOf;
using testing::NewTestDir;

int NumTemporaries(const fs::path& dir) {
  int n = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    n += entry.path().extension() == ".tmp";
  }
  return n;
}

TEST(AtomicFile, WritesIntoNewFoldersAndLeavesNoTemporary) {
  const fs::path dir = NewTestDir("atomic_file_ok");
  const fs::path target = dir / "sub" / "out.txt";
  WriteFileAtomically(target.string(), "done");
  EXPECT_EQ(testing::FileBytes(target), "done");
  WriteFileAtomically(target.string(), "again");
  EXPECT_EQ(testing::FileBytes(target), "again");
  EXPECT_EQ(NumTemporaries(dir), 0);
}

// A short write, as on a full disk: the file size limit makes write(2) fail
// with EFBIG part way (in a child process, whose limit is its own).
TEST(AtomicFile, AShortWriteIsAnErrorNamingTheFileAndKeepsTheOldOne) {
  const fs::path dir = NewTestDir("atomic_file_short");
  const fs::path target = dir / "out.bin";
  std::ofstream(target) << "old";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{100, 100};
    setrlimit(RLIMIT_FSIZE, &limit);
    const std::string error =
        InvalidArgumentOf([&] { WriteFileAtomically(target.string(), std::string(1000, 'x')); });
    const bool named = error.find("Cannot write " + target.string()) != std::string::npos;
    const bool full = error.find("the disk may be full") != std::string::npos;
    _exit(named && full ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the error did not name the file and a full disk";
  EXPECT_EQ(testing::FileBytes(target), "old");
  EXPECT_EQ(NumTemporaries(dir), 0);
}

TEST(AtomicFile, AFileWhereTheFolderShouldBeIsNamed) {
  const fs::path dir = NewTestDir("atomic_file_blocked");
  std::ofstream(dir / "blocker") << "x";
  const std::string target = (dir / "blocker" / "out.bin").string();
  EXPECT_NE(InvalidArgumentOf([&] { WriteFileAtomically(target, "x"); }).find("blocker"),
            std::string::npos);
  EXPECT_NE(InvalidArgumentOf([&] { CheckWritableDir(target); }).find(target), std::string::npos);
}

TEST(AtomicFile, TemporariesAreUniquePerProcessAndCall) {
  const std::string a = TemporaryPath("/w/x.bin"), b = TemporaryPath("/w/x.bin");
  EXPECT_NE(a, b);
  EXPECT_EQ(a.rfind("/w/x.bin." + std::to_string(getpid()) + "-", 0), 0u) << a;
  EXPECT_EQ(fs::path(a).extension(), ".tmp");
}

TEST(AtomicFile, OnlyTheTemporariesOfDeadProcessesAreStale) {
  const fs::path dir = NewTestDir("atomic_file_stale");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(0);
  ASSERT_EQ(waitpid(child, nullptr, 0), child);  // a pid that no longer runs
  const std::string dead = "a.bin." + std::to_string(child) + "-0123abcd-0.tmp";
  const std::string alive = "a.bin." + std::to_string(getppid()) + "-0123abcd-1.tmp";
  fs::create_directories(dir / "sub");
  for (const fs::path& p : {dir / "sub" / dead, dir / alive, dir / "other.tmp"}) {
    std::ofstream(p) << "x";
  }
  EXPECT_EQ(RemoveStaleTemporaries(dir.string()), 1);
  EXPECT_FALSE(fs::exists(dir / "sub" / dead));
  EXPECT_TRUE(fs::exists(dir / alive));
  EXPECT_TRUE(fs::exists(dir / "other.tmp"));
}

TEST(AtomicFile, AWritableFolderPassesItsCheckAndKeepsNoProbe) {
  const fs::path dir = NewTestDir("atomic_file_writable") / "new";
  CheckWritableDir(dir.string());
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
