// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The GPU memory a CUDA pass allocates for one problem, known from the
// problem alone, so that the backend can refuse a problem that cannot fit
// before it allocates anything (COLMAP #465, #3207: out of memory midway).
#pragma once

#include <cstddef>

#include "colmap/mvs/dvp/kernel/backend.h"

namespace colmap {
namespace mvs {
namespace dvp {

// The bytes of every buffer the CUDA backend allocates for the problem
// (PassResult::device_bytes after the pass). The driver's own reservations
// (context, the kernels' stack frames) come on top.
size_t PassDeviceBytes(const PassProblem& problem);

// Throws DeviceError(kOutOfMemory), naming both amounts, when the buffers
// alone need more than the free memory: such a problem fails for certain,
// and the controller then names the image and the fix.
void CheckPassFits(size_t needed_bytes, size_t free_bytes);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
