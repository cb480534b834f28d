// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/device_memory.h"

#include <cstdint>
#include <sstream>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// What one DeviceBuffer<T> of n elements takes: it allocates at least one.
template <class T>
size_t BufferBytes(size_t n) {
  return sizeof(T) * (n > 0 ? n : 1);
}

size_t Pixels(const HostImage& image) {
  return static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
}

// The buffers every problem has, one entry or kNumAnchors a pixel.
size_t PerPixelBytes(size_t n) {
  return BufferBytes<float>(n) +                            // reference image
         BufferBytes<Plane>(n) + BufferBytes<float>(n) +    // planes, costs
         BufferBytes<uint32_t>(n) + BufferBytes<uint8_t>(n) +  // view masks, reliable
         BufferBytes<int16_t>(n * 2 * kNumAnchors) +
         BufferBytes<uint32_t>(n * kNumAnchors) + BufferBytes<uint8_t>(n) +
         BufferBytes<Plane>(n) + BufferBytes<float>(n);     // anchor planes, depth
}

// The prior's maps, allocated only when the problem has them.
size_t PriorBytes(const PassProblem& problem, size_t n) {
  size_t bytes = 0;
  if (problem.labels != nullptr && !problem.labels->Empty()) bytes += BufferBytes<float>(n);
  if (problem.area_planes != nullptr && !problem.area_planes->empty()) {
    bytes += BufferBytes<Plane>(n);
  }
  if (problem.prior_inverse_depth != nullptr && !problem.prior_inverse_depth->Empty()) {
    bytes += BufferBytes<float>(n);
  }
  return bytes;
}

size_t SourceBytes(const PassProblem& problem) {
  size_t bytes = BufferBytes<SourceView>(problem.sources.size());
  for (const PassSource& source : problem.sources) {
    bytes += BufferBytes<float>(Pixels(*source.image));
    if (source.depth != nullptr && !source.depth->Empty()) {
      bytes += BufferBytes<float>(Pixels(*source.depth));
    }
  }
  return bytes;
}

double MiB(size_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); }

}  // namespace

size_t PassDeviceBytes(const PassProblem& problem) {
  const size_t n = Pixels(*problem.ref_image);
  return PerPixelBytes(n) + PriorBytes(problem, n) + SourceBytes(problem);
}

void CheckPassFits(size_t needed_bytes, size_t free_bytes) {
  if (needed_bytes <= free_bytes) return;
  std::ostringstream msg;
  msg.setf(std::ios::fixed);
  msg.precision(0);
  msg << "the pass needs " << MiB(needed_bytes) << " MiB of GPU memory for its buffers, and "
      << MiB(free_bytes) << " MiB are free";
  throw DeviceError(DeviceFault::kOutOfMemory, msg.str());
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
