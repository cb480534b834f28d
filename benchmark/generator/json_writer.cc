// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/json_writer.h"

#include "colmap/util/logging.h"

#include <cmath>
#include <cstdio>

namespace colmap {
namespace dvp_bench {

void JsonWriter::Newline() {
  out_.push_back('\n');
  out_.append(2 * empty_.size(), ' ');
}

void JsonWriter::BeforeValue() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!empty_.empty()) {
    if (!empty_.back()) {
      out_.push_back(',');
    }
    empty_.back() = false;
    Newline();
  }
}

void JsonWriter::Open(const char bracket) {
  BeforeValue();
  out_.push_back(bracket);
  empty_.push_back(true);
}

void JsonWriter::Close(const char bracket) {
  THROW_CHECK(!empty_.empty());
  const bool was_empty = empty_.back();
  empty_.pop_back();
  if (!was_empty) {
    Newline();
  }
  out_.push_back(bracket);
}

void JsonWriter::BeginObject() { Open('{'); }

void JsonWriter::EndObject() {
  Close('}');
  if (empty_.empty()) {
    out_.push_back('\n');
  }
}

void JsonWriter::BeginArray() { Open('['); }

void JsonWriter::EndArray() { Close(']'); }

void JsonWriter::Key(const std::string& key) {
  BeforeValue();
  AppendQuoted(key);
  out_.append(": ");
  after_key_ = true;
}

void JsonWriter::String(const std::string& value) {
  BeforeValue();
  AppendQuoted(value);
}

void JsonWriter::AppendQuoted(const std::string& value) {
  out_.push_back('"');
  for (const char c : value) {
    switch (c) {
      case '"':
        out_.append("\\\"");
        break;
      case '\\':
        out_.append("\\\\");
        break;
      case '\n':
        out_.append("\\n");
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof(escaped), "\\u%04x", c);
          out_.append(escaped);
        } else {
          out_.push_back(c);
        }
    }
  }
  out_.push_back('"');
}

std::string JsonWriter::FormatNumber(const double value) {
  THROW_CHECK(std::isfinite(value));
  if (value == 0.0) {
    return "0";  // also for -0.0
  }
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.12g", value);
  return buffer;
}

void JsonWriter::Number(const double value) {
  BeforeValue();
  out_.append(FormatNumber(value));
}

void JsonWriter::Int(const int64_t value) {
  BeforeValue();
  out_.append(std::to_string(value));
}

void JsonWriter::Uint(const uint64_t value) {
  BeforeValue();
  out_.append(std::to_string(value));
}

void JsonWriter::Bool(const bool value) {
  BeforeValue();
  out_.append(value ? "true" : "false");
}

void JsonWriter::Numbers(const std::vector<double>& values) {
  BeforeValue();
  out_.push_back('[');
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) {
      out_.append(", ");
    }
    out_.append(FormatNumber(values[i]));
  }
  out_.push_back(']');
}

void JsonWriter::Vector(const Eigen::Vector3d& value) {
  Numbers({value.x(), value.y(), value.z()});
}

}  // namespace dvp_bench
}  // namespace colmap
