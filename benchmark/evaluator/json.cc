// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "json.h"

#include "colmap/util/logging.h"

#include <cmath>
#include <cstdio>

namespace colmap {
namespace dvp_eval {
namespace {

void AppendEscaped(const std::string& text, std::string* out) {
  out->push_back('"');
  for (const char c : text) {
    switch (c) {
      case '"':
        out->append("\\\"");
        break;
      case '\\':
        out->append("\\\\");
        break;
      case '\n':
        out->append("\\n");
        break;
      case '\t':
        out->append("\\t");
        break;
      case '\r':
        out->append("\\r");
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
          out->append(buffer);
        } else {
          out->push_back(c);
        }
    }
  }
  out->push_back('"');
}

void AppendNewline(const int indent, const int depth, std::string* out) {
  if (indent <= 0) return;
  out->push_back('\n');
  out->append(static_cast<size_t>(indent * depth), ' ');
}

}  // namespace

Json::Json() = default;
Json::Json(const double number) : kind_(Kind::kNumber), number_(number) {}
Json::Json(const int number) : Json(static_cast<double>(number)) {}
Json::Json(const size_t number) : Json(static_cast<double>(number)) {}
Json::Json(const bool value) : kind_(Kind::kBool), bool_(value) {}
Json::Json(const char* text) : kind_(Kind::kString), string_(text) {}
Json::Json(std::string text)
    : kind_(Kind::kString), string_(std::move(text)) {}
Json::Json(const std::vector<double>& numbers) : kind_(Kind::kArray) {
  for (const double number : numbers) items_.emplace_back(number);
}
Json::Json(const std::vector<std::string>& texts) : kind_(Kind::kArray) {
  for (const std::string& text : texts) items_.emplace_back(text);
}

Json Json::Array() {
  Json json;
  json.kind_ = Kind::kArray;
  return json;
}

Json Json::Object() {
  Json json;
  json.kind_ = Kind::kObject;
  return json;
}

Json& Json::Append(Json value) {
  THROW_CHECK(kind_ == Kind::kArray) << "Append on a JSON value not an array.";
  items_.push_back(std::move(value));
  return *this;
}

Json& Json::Set(const std::string& key, Json value) {
  THROW_CHECK(kind_ == Kind::kObject) << "Set on a JSON value not an object.";
  for (auto& member : members_) {
    if (member.first == key) {
      member.second = std::move(value);
      return *this;
    }
  }
  members_.emplace_back(key, std::move(value));
  return *this;
}

std::string Json::Dump(const int indent) const {
  std::string out;
  DumpTo(indent, 0, &out);
  out.push_back('\n');
  return out;
}

void Json::DumpTo(const int indent, const int depth, std::string* out) const {
  switch (kind_) {
    case Kind::kNull:
      out->append("null");
      return;
    case Kind::kBool:
      out->append(bool_ ? "true" : "false");
      return;
    case Kind::kNumber: {
      if (!std::isfinite(number_)) {
        out->append("null");
        return;
      }
      char buffer[32];
      std::snprintf(buffer, sizeof(buffer), "%.10g", number_);
      out->append(buffer);
      return;
    }
    case Kind::kString:
      AppendEscaped(string_, out);
      return;
    case Kind::kArray: {
      // Arrays of scalars stay on one line: they are short metric rows.
      bool nested = false;
      for (const Json& item : items_) {
        nested |= item.kind_ == Kind::kArray || item.kind_ == Kind::kObject;
      }
      out->push_back('[');
      for (size_t i = 0; i < items_.size(); ++i) {
        if (i > 0) out->push_back(',');
        if (nested) {
          AppendNewline(indent, depth + 1, out);
        } else if (i > 0) {
          out->push_back(' ');
        }
        items_[i].DumpTo(indent, depth + 1, out);
      }
      if (nested && !items_.empty()) AppendNewline(indent, depth, out);
      out->push_back(']');
      return;
    }
    case Kind::kObject: {
      out->push_back('{');
      for (size_t i = 0; i < members_.size(); ++i) {
        if (i > 0) out->push_back(',');
        AppendNewline(indent, depth + 1, out);
        AppendEscaped(members_[i].first, out);
        out->append(indent > 0 ? ": " : ":");
        members_[i].second.DumpTo(indent, depth + 1, out);
      }
      if (!members_.empty()) AppendNewline(indent, depth, out);
      out->push_back('}');
      return;
    }
  }
}

}  // namespace dvp_eval
}  // namespace colmap
