// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// One option as the option tables describe it (kernel/kernel_params.inc,
// stereo/patch_match_options.inc, priors/prior_options.inc,
// util/shared_options.inc): its name, valid range, unit and help. The
// command line, project files, the Python binding, Check() and the README's
// table are all made from these, so that none of them lists an option of
// its own.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace colmap {
namespace mvs {
namespace dvp {

// A table's min or max: kNoLimit for none, Above(x) for an exclusive bound,
// any other value for an inclusive one.
struct NoLimit {};
constexpr NoLimit kNoLimit{};
template <typename V>
struct ExclusiveLimit {
  V value;
};
template <typename V>
constexpr ExclusiveLimit<V> Above(V value) {
  return {value};
}

// One end of a range, in the option's own type.
template <typename T>
struct Limit {
  bool set = false;
  bool inclusive = true;
  T value{};
};

template <typename T>
Limit<T> MakeLimit(NoLimit) {
  return {};
}
template <typename T, typename V>
Limit<T> MakeLimit(ExclusiveLimit<V> limit) {
  return {true, false, static_cast<T>(limit.value)};
}
template <typename T, typename V>
Limit<T> MakeLimit(V value) {
  return {true, true, static_cast<T>(value)};
}

template <typename T>
struct OptionSpec {
  const char* name = "";  // --<section>.<name>, the project file's key, the Python attribute
  const char* unit = "";  // "" when none
  const char* help = "";
  Limit<T> min;
  Limit<T> max;
  // An option of the Dvp section, which both commands read (util/shared_options.inc).
  bool shared = false;
};

template <typename T, typename Min, typename Max>
OptionSpec<T> MakeOptionSpec(const char* name, Min min, Max max, const char* unit,
                             const char* help, bool shared = false) {
  return {name, unit, help, MakeLimit<T>(min), MakeLimit<T>(max), shared};
}

// A value as the README and the error messages print it (bools as 0 and 1,
// as the command line takes them).
template <typename T>
std::string ValueText(const T& value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

// "[1, 10]", "(0, 1]", ">= 3", "> 0", or "" for an option without a range.
template <typename T>
std::string RangeText(const OptionSpec<T>& spec) {
  const Limit<T>& lo = spec.min;
  const Limit<T>& hi = spec.max;
  if (lo.set && hi.set) {
    return (lo.inclusive ? "[" : "(") + ValueText(lo.value) + ", " + ValueText(hi.value) +
           (hi.inclusive ? "]" : ")");
  }
  if (lo.set) return (lo.inclusive ? ">= " : "> ") + ValueText(lo.value);
  if (hi.set) return (hi.inclusive ? "<= " : "< ") + ValueText(hi.value);
  return "";
}

template <typename T>
bool InRange(const OptionSpec<T>& spec, const T& value) {
  const Limit<T>& lo = spec.min;
  const Limit<T>& hi = spec.max;
  if (lo.set && (lo.inclusive ? value < lo.value : !(lo.value < value))) return false;
  if (hi.set && (hi.inclusive ? hi.value < value : !(value < hi.value))) return false;
  // NaN passes every comparison above; no range holds it.
  return lo.set || hi.set ? value == value : true;
}

// Throws std::invalid_argument "--<prefix><name> is <value>; it must be in
// <range>." when value lies outside the option's range.
template <typename T>
void CheckOptionRange(const std::string& prefix, const OptionSpec<T>& spec, const T& value) {
  if (InRange(spec, value)) return;
  const std::string range = RangeText(spec);
  throw std::invalid_argument("--" + prefix + spec.name + " is " + ValueText(value) +
                              "; it must be " + (range[0] == '[' || range[0] == '(' ? "in " : "") +
                              range + ".");
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
