// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Test helper of the priors' tests: bad input must fail with a message that
// names the offending file or option.
#pragma once

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace testing {

// Expects `f` to throw std::invalid_argument mentioning `needle`.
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
