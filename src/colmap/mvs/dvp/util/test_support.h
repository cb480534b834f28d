// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Test-only support shared by the tests of every folder: fresh folders for
// the files they write, and the messages of the errors they provoke.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace testing {

// A fresh empty folder for one test, <temp>/dvp_test_<pid>_<name>, removed
// when the test process exits. The pid keeps concurrent runs apart (ctest
// -j, another checkout's tests on the same machine); a name is unique
// within one test binary.
std::filesystem::path NewTestDir(const std::string& name);

// The bytes of a file ("" when it cannot be read).
std::string FileBytes(const std::filesystem::path& path);

// The message of the std::invalid_argument that `f` throws; empty when it
// throws none.
std::string InvalidArgumentOf(const std::function<void()>& f);

// Expects `f` to throw std::invalid_argument mentioning `needle`: bad input
// must fail with a message that names the offending file or option.
template <typename F>
void ExpectThrowNaming(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one naming " << needle;
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
  }
}

}  // namespace testing
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
