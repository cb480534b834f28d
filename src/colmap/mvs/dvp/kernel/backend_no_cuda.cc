// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Stand-in for the CUDA backend in builds without CUDA.
#include <stdexcept>

#include "colmap/mvs/dvp/kernel/backend.h"

namespace colmap {
namespace mvs {
namespace dvp {

int NumCudaDevices() { return 0; }

std::unique_ptr<Backend> CreateCudaBackend(int /*gpu_index*/) {
  throw std::runtime_error(
      "colmap-dvp was built without CUDA. Use --DvpPatchMatchStereo.backend cpu, or rebuild "
      "with the CUDA Toolkit installed.");
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
