// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Minimal pretty-printing JSON writer with locale-independent, fixed
// number formatting, so the same values always give the same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace colmap {
namespace dvp_bench {

class JsonWriter {
 public:
  void BeginObject();
  void EndObject();
  void BeginArray();
  void EndArray();
  // Inside an object, each value is preceded by its key.
  void Key(const std::string& key);

  void String(const std::string& value);
  void Number(double value);
  void Int(int64_t value);
  void Uint(uint64_t value);
  void Bool(bool value);
  // A one-line array of numbers.
  void Numbers(const std::vector<double>& values);
  void Vector(const Eigen::Vector3d& value);

  const std::string& str() const { return out_; }

 private:
  // Opens and closes an object or array, `bracket` its bracket.
  void Open(char bracket);
  void Close(char bracket);
  void BeforeValue();
  void Newline();
  void AppendQuoted(const std::string& value);
  static std::string FormatNumber(double value);

  std::string out_;
  // Per open container: whether it has no element yet.
  std::vector<bool> empty_;
  bool after_key_ = false;
};

}  // namespace dvp_bench
}  // namespace colmap
