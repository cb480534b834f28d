// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/workers.h"

#include <stdexcept>
#include <string>

#include "colmap/util/logging.h"
#include "colmap/util/misc.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// The GPUs of gpu_index, each of which must exist.
std::vector<int> ChooseGpus(const DvpPatchMatchOptions& options, int num_devices) {
  if (num_devices == 0) {
    throw std::runtime_error("--DvpPatchMatchStereo.backend cuda, but this machine has no CUDA "
                             "device; use backend cpu or auto.");
  }
  std::vector<int> gpus = options.GpuIndices();
  for (int g : gpus) {
    if (g >= num_devices) {
      throw std::runtime_error("--DvpPatchMatchStereo.gpu_index " + options.gpu_index +
                               ": there is no GPU " + std::to_string(g) + "; this machine has " +
                               std::to_string(num_devices) + " CUDA device(s), 0 to " +
                               std::to_string(num_devices - 1) + ".");
    }
  }
  if (gpus.empty()) {
    for (int d = 0; d < num_devices; ++d) gpus.push_back(d);
  }
  return gpus;
}

}  // namespace

std::vector<std::unique_ptr<Backend>> CreateBackends(const DvpPatchMatchOptions& options) {
  const int num_devices = NumCudaDevices();
  std::vector<std::unique_ptr<Backend>> backends;
  if (options.backend == "cpu" || (options.backend == "auto" && num_devices == 0)) {
    if (!options.GpuIndices().empty()) {
      throw std::runtime_error("--DvpPatchMatchStereo.gpu_index " + options.gpu_index +
                               " names GPUs, but this machine has no CUDA device, so the CPU "
                               "backend would run; pass gpu_index -1 for the CPU backend.");
    }
    if (options.backend == "auto") {
      LOG(INFO) << "No CUDA device: running the CPU backend (slow; a GPU is much faster).";
    }
    backends.push_back(CreateCpuBackend(options.num_threads));
  } else {
    for (int g : ChooseGpus(options, num_devices)) {
      backends.push_back(CreateCudaBackend(g));
    }
  }
  return backends;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
