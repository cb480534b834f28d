// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The workers of a run, one backend each: the CPU backend, or one CUDA
// backend per GPU of --DvpPatchMatchStereo.gpu_index.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/stereo/patch_match_options.h"

namespace colmap {
namespace mvs {
namespace dvp {

// One CPU backend, or one CUDA backend per entry of gpu_index. Throws for
// an unusable gpu_index.
std::vector<std::unique_ptr<Backend>> CreateBackends(const DvpPatchMatchOptions& options);

// Returns the workers of a run (called once, and only when some problem is
// left to run). The problems of a pass are handed out to them as to several
// GPUs, which lets the tests run the multi-GPU path on CPU backends.
using BackendFactory = std::function<std::vector<std::unique_ptr<Backend>>()>;

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
