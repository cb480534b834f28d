// The controller of `colmap dvp_patch_match_stereo`: reads a COLMAP dense
// workspace exactly as patch_match_stereo does, runs the coarse-to-fine
// schedule of passes over all problems on the chosen backends, and writes
// depth and normal maps in COLMAP's format for stock stereo_fusion.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/kernel/patch_match_options.h"

namespace colmap {
namespace mvs {
namespace dvp {

struct DvpRunSummary {
  int num_problems = 0;
  int num_skipped = 0;  // outputs existed already (resume)
  int num_scales = 0;
  std::string backend;
  double seconds = 0;
};

// Runs the whole workspace. Throws std::runtime_error with a message that
// names the offending file and the fix for bad input.
DvpRunSummary RunDvpPatchMatch(const DvpPatchMatchOptions& options,
                               const std::string& workspace_path,
                               const std::string& workspace_format = "COLMAP",
                               const std::string& config_path = "");

// The workers of a run, one backend each: one CPU backend, or one CUDA
// backend per entry of gpu_index. Throws for an unusable gpu_index.
std::vector<std::unique_ptr<Backend>> CreateBackends(const DvpPatchMatchOptions& options);

// RunDvpPatchMatch on the workers that `make_backends` returns (called once,
// and only when some problem is left to run). The problems of a pass are
// handed out to them as to several GPUs, which lets the tests run the
// multi-GPU path on CPU backends.
using BackendFactory = std::function<std::vector<std::unique_ptr<Backend>>()>;
DvpRunSummary RunDvpPatchMatch(const DvpPatchMatchOptions& options,
                               const std::string& workspace_path,
                               const std::string& workspace_format,
                               const std::string& config_path,
                               const BackendFactory& make_backends);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
