// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/device_memory.h"

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

HostImage Image(int width, int height, bool with_data) {
  HostImage image;
  image.width = width;
  image.height = height;
  if (with_data) image.data.assign(static_cast<size_t>(width) * height, 1.0f);
  return image;
}

// Per reference pixel: image, plane, cost, view mask, reliable flag,
// kNumAnchors anchors (two int16 each) and masks, anchor count, anchor plane,
// filtered depth.
constexpr size_t kBytesPerPixel = 4 + sizeof(Plane) + 4 + 4 + 1 + kNumAnchors * 2 * 2 +
                                  kNumAnchors * 4 + 1 + sizeof(Plane) + 4;

TEST(PassDeviceBytes, CountsEveryBufferOfTheProblem) {
  const HostImage ref = Image(100, 80, true), src = Image(90, 70, true);
  const HostImage depth = Image(90, 70, true), labels = Image(100, 80, true);
  PassProblem problem;
  problem.ref_image = &ref;
  problem.sources.resize(2);
  problem.sources[0].image = &src;
  problem.sources[1].image = &src;
  problem.sources[1].depth = &depth;
  const size_t n = 100 * 80, ns = 90 * 70;
  const size_t base = n * kBytesPerPixel + 2 * sizeof(SourceView) + 3 * ns * 4;
  EXPECT_EQ(PassDeviceBytes(problem), base);
  // The prior's maps count only when the problem has them.
  problem.labels = &labels;
  std::vector<Plane> area_planes(n);
  problem.area_planes = &area_planes;
  EXPECT_EQ(PassDeviceBytes(problem), base + n * 4 + n * sizeof(Plane));
}

TEST(PassDeviceBytes, NeedsNoAllocationForALargeImage) {
  // 12,000 x 9,000 with 20 sources of the same size: far beyond 2^32 bytes,
  // computed from the sizes alone.
  const HostImage ref = Image(12000, 9000, false), src = Image(12000, 9000, false);
  PassProblem problem;
  problem.ref_image = &ref;
  problem.sources.resize(20);
  for (PassSource& s : problem.sources) s.image = &src;
  const size_t n = size_t{12000} * 9000;
  EXPECT_EQ(PassDeviceBytes(problem), n * kBytesPerPixel + 20 * sizeof(SourceView) + 20 * n * 4);
  EXPECT_GT(PassDeviceBytes(problem), size_t{1} << 34);
}

TEST(CheckPassFits, RefusesWhatCannotFitAsOutOfMemory) {
  EXPECT_NO_THROW(CheckPassFits(100, 100));
  try {
    CheckPassFits(size_t{3} << 30, size_t{1} << 30);
    FAIL() << "no error";
  } catch (const DeviceError& error) {
    EXPECT_EQ(error.fault(), DeviceFault::kOutOfMemory);
    const std::string what = error.what();
    EXPECT_NE(what.find("3072 MiB"), std::string::npos) << what;
    EXPECT_NE(what.find("1024 MiB are free"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
