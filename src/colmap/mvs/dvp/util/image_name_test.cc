// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/image_name.h"

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

TEST(ImageName, RelativeNamesAndSubfoldersAreFine) {
  for (const char* name : {"0001.jpg", "cam1/0001.jpg", "a..b.png", "..hidden.png", "x/.../y"}) {
    EXPECT_EQ(UnsafeImageNameReason(name), "") << name;
  }
}

TEST(ImageName, AbsoluteNamesAndDotDotComponentsAreRefused) {
  EXPECT_EQ(UnsafeImageNameReason("/etc/x.png"), "is absolute");
  for (const char* name : {"../x.png", "cam1/../../x.png", "a/..", ".."}) {
    EXPECT_EQ(UnsafeImageNameReason(name), "has a '..' component") << name;
  }
  const std::string message = UnsafeImageNameMessage("../x.png", "has a '..' component");
  EXPECT_EQ(message.rfind("image name '../x.png' has a '..' component: ", 0), 0u) << message;
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
