// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "json.h"

#include <cmath>

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_eval {
namespace {

TEST(Json, DumpsNestedValues) {
  Json inner = Json::Object();
  inner.Set("x", std::vector<double>{1.0, 0.5});
  inner.Set("nan", std::nan(""));
  Json list = Json::Array();
  list.Append(inner);
  Json json = Json::Object();
  json.Set("name", "a\"b\\c\n");
  json.Set("n", 3);
  json.Set("ok", true);
  json.Set("none", Json());
  json.Set("list", list);
  json.Set("n", 4);  // replaces
  EXPECT_EQ(json.Dump(0),
            "{\"name\":\"a\\\"b\\\\c\\n\",\"n\":4,\"ok\":true,\"none\":null,"
            "\"list\":[{\"x\":[1, 0.5],\"nan\":null}]}\n");
}

TEST(Json, WrongKindThrows) {
  Json array = Json::Array();
  EXPECT_THROW(array.Set("k", 1), std::exception);
  Json object = Json::Object();
  EXPECT_THROW(object.Append(1), std::exception);
}

}  // namespace
}  // namespace dvp_eval
}  // namespace colmap
