// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

fs::path NewDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("dvp_atomic_file_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Contents(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(AtomicFile, WritesIntoNewFoldersAndLeavesNoTemporary) {
  const fs::path target = NewDir("ok") / "sub" / "out.txt";
  WriteAtomically(target.string(), [](const std::string& tmp) {
    std::ofstream(tmp) << "done";
    return true;
  });
  EXPECT_EQ(Contents(target), "done");
  EXPECT_FALSE(fs::exists(target.string() + ".tmp"));
}

TEST(AtomicFile, FailedWritesKeepTheOldFileAndNameThePath) {
  const fs::path target = NewDir("failed") / "out.bin";
  std::ofstream(target) << "old";
  for (const bool throws : {false, true}) {
    try {
      WriteAtomically(target.string(), [throws](const std::string& tmp) {
        std::ofstream(tmp) << "partial";
        if (throws) throw std::invalid_argument("writer failed");
        return false;
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(throws ? "writer failed" : target.string()), std::string::npos)
          << what;
    }
    EXPECT_EQ(Contents(target), "old");
    EXPECT_FALSE(fs::exists(target.string() + ".tmp"));
  }
}

TEST(AtomicFile, AFileWhereTheFolderShouldBeIsNamed) {
  const fs::path dir = NewDir("blocked");
  std::ofstream(dir / "blocker") << "x";
  const std::string target = (dir / "blocker" / "out.bin").string();
  try {
    WriteAtomically(target, [](const std::string&) { return true; });
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("blocker"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
