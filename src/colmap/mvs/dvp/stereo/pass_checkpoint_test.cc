// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The resume fingerprint holds every parameter of a pass: a resume with
// any parameter changed starts over instead of mixing two runs.
#include "colmap/mvs/dvp/stereo/pass_checkpoint.h"

#include <cstddef>
#include <set>
#include <string>
#include <type_traits>
#include <utility>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Converts to any field's type: T{AnyField, ...} compiles for as many
// initializers as the aggregate T has fields, and no more.
struct AnyField {
  template <typename T>
  operator T() const;  // NOLINT(google-explicit-constructor): never called
};

template <typename T, typename... Fields>
constexpr auto BraceInitializable(int) -> decltype(T{std::declval<Fields>()...}, true) {
  return true;
}
template <typename T, typename... Fields>
constexpr bool BraceInitializable(...) {
  return false;
}

template <typename T, size_t... I>
constexpr bool InitializableFrom(std::index_sequence<I...>) {
  return BraceInitializable<T, decltype(I, AnyField())...>(0);
}

// The number of fields of an aggregate of scalars.
template <typename T, size_t N = 0>
constexpr size_t NumFields() {
  if constexpr (InitializableFrom<T>(std::make_index_sequence<N + 1>())) {
    return NumFields<T, N + 1>();
  } else {
    return N;
  }
}

// A bool that lands in another's padding leaves sizeof as it was (the old
// guard of the fingerprint); NumFields counts it.
struct Padded {
  int a = 0;
  bool b = false;
  bool c = false;
  float d = 0;
};
static_assert(NumFields<Padded>() == 4);

std::string Fingerprint(const KernelParams& params) {
  return RunFingerprint(params, 3, true, 2, -1, true, "priors", {"a.png: b.png"});
}

template <typename T>
void Change(T* value) {
  if constexpr (std::is_same_v<T, bool>) {
    *value = !*value;
  } else {
    *value += 1;
  }
}

// A field declared outside kernel_params.inc would be in no visitor and
// so in no fingerprint: KernelParams has the table's rows and the per-pass
// fields, nothing else (however it is padded).
TEST(RunFingerprint, KernelParamsHoldOnlyTheTablesRows) {
  size_t num_rows = 0;
  VisitKernelParams([&](const char*, auto) { ++num_rows; });
  EXPECT_GT(num_rows, 40u);
  EXPECT_EQ(NumFields<KernelParams>(), num_rows + kNumPerPassParams);
}

TEST(RunFingerprint, EveryParameterChangesIt) {
  const std::string base = Fingerprint(KernelParams());
  std::set<std::string> fingerprints;
  VisitKernelParams([&](const char* name, auto field) {
    KernelParams changed;
    Change(&field(changed));
    const std::string fingerprint = Fingerprint(changed);
    EXPECT_NE(fingerprint, base) << name << " is not in the fingerprint";
    EXPECT_NE(fingerprint.find(std::string("\n") + name + "="), std::string::npos) << name;
    fingerprints.insert(fingerprint);
  });
  // ... each in its own line: no two parameters print alike.
  size_t num_rows = 0;
  VisitKernelParams([&](const char*, auto) { ++num_rows; });
  EXPECT_EQ(fingerprints.size(), num_rows);
}

TEST(RunFingerprint, PerPassFieldsAreNotInIt) {
  KernelParams params;
  params.pass_index = 3;
  params.iteration = 2;
  params.color = 1;
  params.geometric = true;
  EXPECT_EQ(Fingerprint(params), Fingerprint(KernelParams()));
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
