// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/interrupt.h"

#include <signal.h>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

TEST(InterruptDeathTest, SigtermEndsWithOneLineAndStatus143) {
  EXPECT_EXIT(
      {
        ExitQuietlyOnInterrupt("dvp_test_command");
        raise(SIGTERM);
      },
      ::testing::ExitedWithCode(128 + SIGTERM),
      "^dvp_test_command interrupted \\(SIGTERM\\); rerun the same command to resume\\.\n$");
}

TEST(InterruptDeathTest, SigintEndsWithOneLineAndStatus130) {
  EXPECT_EXIT(
      {
        ExitQuietlyOnInterrupt("dvp_test_command");
        raise(SIGINT);
      },
      ::testing::ExitedWithCode(128 + SIGINT),
      "^dvp_test_command interrupted \\(SIGINT\\); rerun the same command to resume\\.\n$");
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
