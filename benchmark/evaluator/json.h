// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// A small JSON document builder for the evaluator's report (objects keep
// insertion order so the report reads top-down). Non-finite numbers are
// written as null.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace colmap {
namespace dvp_eval {

class Json {
 public:
  Json();  // null
  Json(double number);       // NOLINT: implicit, so Set("x", 1.5) reads well.
  Json(int number);          // NOLINT
  Json(size_t number);       // NOLINT
  Json(bool value);          // NOLINT
  Json(const char* text);    // NOLINT
  Json(std::string text);    // NOLINT
  Json(const std::vector<double>& numbers);  // NOLINT: an array
  Json(const std::vector<std::string>& texts);  // NOLINT: an array

  static Json Array();
  static Json Object();

  // Arrays only.
  Json& Append(Json value);
  // Objects only; a repeated key replaces the earlier value.
  Json& Set(const std::string& key, Json value);

  std::string Dump(int indent = 2) const;

 private:
  enum class Kind { kNull, kNumber, kBool, kString, kArray, kObject };
  void DumpTo(int indent, int depth, std::string* out) const;

  Kind kind_ = Kind::kNull;
  double number_ = 0.0;
  bool bool_ = false;
  std::string string_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
};

}  // namespace dvp_eval
}  // namespace colmap
