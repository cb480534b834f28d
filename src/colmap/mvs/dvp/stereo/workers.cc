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

std::vector<int> ParseGpuIndices(const std::string& spec, int num_devices) {
  std::vector<int> gpus;
  for (const std::string& item : CSVToVector<std::string>(spec)) {
    int g = 0;
    try {
      g = std::stoi(item);
    } catch (const std::exception&) {
      throw std::runtime_error("--DvpPatchMatchStereo.gpu_index '" + spec +
                               "' is not a list of integers.");
    }
    if (g == -1) {
      for (int d = 0; d < num_devices; ++d) gpus.push_back(d);
    } else {
      gpus.push_back(g);
    }
  }
  if (gpus.empty()) gpus.push_back(0);
  return gpus;
}

}  // namespace

std::vector<std::unique_ptr<Backend>> CreateBackends(const DvpPatchMatchOptions& options) {
  const int num_devices = NumCudaDevices();
  std::vector<std::unique_ptr<Backend>> backends;
  if (options.backend == "cpu" || (options.backend == "auto" && num_devices == 0)) {
    if (options.backend == "auto") {
      LOG(INFO) << "No CUDA device: running the CPU backend (slow; a GPU is much faster).";
    }
    backends.push_back(CreateCpuBackend(options.num_threads));
  } else {
    for (int g : ParseGpuIndices(options.gpu_index, num_devices)) {
      backends.push_back(CreateCudaBackend(g));
    }
  }
  return backends;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
