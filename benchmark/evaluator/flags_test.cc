// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "flags.h"

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_eval {
namespace {

TEST(Flags, ParsesValuesRepeatsAndLists) {
  const Flags flags({"--a", "1.5", "--b=x", "--m", "p=q", "--m", "r=s",
                     "--l", "0.1, 0.2,0.3"},
                    {"a", "b", "m", "l", "unused"});
  EXPECT_DOUBLE_EQ(flags.GetDouble("a", 0.0), 1.5);
  EXPECT_EQ(flags.Get("b", ""), "x");
  EXPECT_EQ(flags.GetAll("m"), (std::vector<std::string>{"p=q", "r=s"}));
  EXPECT_EQ(flags.GetDoubles("l", {}), (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(flags.GetInt("unused", 7), 7);
  EXPECT_FALSE(flags.Has("unused"));
  EXPECT_THROW(flags.GetRequired("unused"), std::exception);
}

TEST(Flags, RejectsMistakes) {
  EXPECT_THROW(Flags({"--typo", "1"}, {"a"}), std::exception);
  EXPECT_THROW(Flags({"--a"}, {"a"}), std::exception);
  EXPECT_THROW(Flags({"stray"}, {"a"}), std::exception);
  EXPECT_THROW(Flags({"--a", "x"}, {"a"}).GetDouble("a", 0), std::exception);
  EXPECT_THROW(Flags({"--a", "1.5"}, {"a"}).GetInt("a", 0), std::exception);
}

}  // namespace
}  // namespace dvp_eval
}  // namespace colmap
