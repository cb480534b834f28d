// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/interrupt.h"

#include <signal.h>

#include <string>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// The command ends with status 128 + signal and one line that names the
// signal and how to resume.
void ExpectQuietExitOn(int signal, const std::string& name) {
  EXPECT_EXIT(
      {
        ExitQuietlyOnInterrupt("dvp_test_command");
        raise(signal);
      },
      ::testing::ExitedWithCode(128 + signal),
      "^dvp_test_command interrupted \\(" + name +
          "\\); rerun the same command to resume\\.\n$");
}

TEST(InterruptDeathTest, SigtermEndsWithOneLineAndStatus143) {
  ExpectQuietExitOn(SIGTERM, "SIGTERM");
}

TEST(InterruptDeathTest, SigintEndsWithOneLineAndStatus130) {
  ExpectQuietExitOn(SIGINT, "SIGINT");
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
