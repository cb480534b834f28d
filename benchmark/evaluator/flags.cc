// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "flags.h"

#include "colmap/util/logging.h"
#include "colmap/util/string.h"

#include <algorithm>
#include <cstdlib>

namespace colmap {
namespace dvp_eval {
namespace {

double ParseDouble(const std::string& name, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  THROW_CHECK(!text.empty() && end != nullptr && *end == '\0')
      << "--" << name << ": '" << text << "' is not a number.";
  return value;
}

}  // namespace

Flags::Flags(const std::vector<std::string>& args,
             const std::vector<std::string>& known) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    THROW_CHECK(arg.size() > 2 && arg.compare(0, 2, "--") == 0)
        << "unexpected argument '" << arg << "'; flags look like --name value.";
    std::string name = arg.substr(2);
    std::string value;
    const size_t equals = name.find('=');
    if (equals != std::string::npos) {
      value = name.substr(equals + 1);
      name = name.substr(0, equals);
    } else {
      THROW_CHECK_LT(i + 1, args.size())
          << "--" << name << " needs a value.";
      value = args[++i];
    }
    THROW_CHECK(std::find(known.begin(), known.end(), name) != known.end())
        << "unknown flag --" << name << "; run with --help for the list.";
    values_[name].push_back(value);
  }
}

bool Flags::Has(const std::string& name) const {
  return values_.count(name) > 0;
}

std::string Flags::Get(const std::string& name,
                       const std::string& default_value) const {
  const auto it = values_.find(name);
  return it == values_.end() ? default_value : it->second.back();
}

std::string Flags::GetRequired(const std::string& name) const {
  THROW_CHECK(Has(name)) << "--" << name << " is required.";
  return Get(name, "");
}

std::vector<std::string> Flags::GetAll(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>() : it->second;
}

double Flags::GetDouble(const std::string& name,
                        const double default_value) const {
  return Has(name) ? ParseDouble(name, Get(name, "")) : default_value;
}

int Flags::GetInt(const std::string& name, const int default_value) const {
  if (!Has(name)) return default_value;
  const double value = ParseDouble(name, Get(name, ""));
  THROW_CHECK_EQ(value, static_cast<int>(value))
      << "--" << name << " must be an integer.";
  return static_cast<int>(value);
}

std::vector<double> Flags::GetDoubles(
    const std::string& name, const std::vector<double>& default_value) const {
  if (!Has(name)) return default_value;
  std::vector<double> values;
  for (const std::string& item : GetStrings(name)) {
    values.push_back(ParseDouble(name, item));
  }
  return values;
}

std::vector<std::string> Flags::GetStrings(const std::string& name) const {
  std::vector<std::string> items;
  for (const std::string& value : GetAll(name)) {
    for (std::string item : StringSplit(value, ",")) {
      StringTrim(&item);
      if (!item.empty()) items.push_back(item);
    }
  }
  return items;
}

}  // namespace dvp_eval
}  // namespace colmap
