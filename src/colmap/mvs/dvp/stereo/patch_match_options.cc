// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/patch_match_options.h"

#include <sstream>
#include <stdexcept>
#include <utility>

#include "colmap/mvs/dvp/kernel/matching_cost.h"
#include "colmap/util/string.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

const std::string kPrefix = std::string(kDvpPatchMatchSection) + ".";

int PatchSide(int radius, int step) { return 2 * (radius / step) + 1; }

// What the tables' ranges cannot say: the patch's steps and samples.
void CheckPatchSampling(const KernelOptions& k) {
  for (const auto& [name, step] : {std::pair<const char*, int>{"window_step", k.window_step},
                                   {"centre_patch_step", k.centre_patch_step},
                                   {"anchor_patch_step", k.anchor_patch_step}}) {
    if (step > k.window_radius) {
      throw std::invalid_argument("--" + kPrefix + name + " is " + std::to_string(step) +
                                  "; it must be at most window_radius (" +
                                  std::to_string(k.window_radius) + ").");
    }
    const int side = PatchSide(k.window_radius, step);
    if (side * side > kMaxPatchSamples) {
      std::ostringstream msg;
      msg << "A window of radius " << k.window_radius << " sampled every " << step
          << " px has " << side * side << " samples; at most " << kMaxPatchSamples
          << " are supported (use a step >= 2 for radius 5).";
      throw std::invalid_argument(msg.str());
    }
  }
}

// What the tables' ranges cannot say about the device and the schedule.
void CheckRun(const DvpPatchMatchOptions& o) {
  if (o.max_image_size == 0 || o.max_image_size < -1) {
    throw std::invalid_argument("--" + kPrefix + "max_image_size must be -1 or positive.");
  }
  if (o.backend != "auto" && o.backend != "cuda" && o.backend != "cpu") {
    throw std::invalid_argument("--" + kPrefix + "backend is '" + o.backend +
                                "'; it must be auto, cuda or cpu.");
  }
  const std::vector<int> gpus = o.GpuIndices();  // its syntax, on every backend
  if (o.backend == "cpu" && !gpus.empty()) {
    throw std::invalid_argument("--" + kPrefix + "gpu_index " + o.gpu_index +
                                " names GPUs, but --" + kPrefix +
                                "backend is cpu; pass gpu_index -1 (the CPU backend takes no "
                                "GPU index).");
  }
  if (o.num_scales == 0) throw std::invalid_argument("--" + kPrefix + "num_scales must not be 0.");
  if (o.geom_consistency && o.num_geom_passes < 1) {
    throw std::invalid_argument("--" + kPrefix + "geom_consistency 1 needs num_geom_passes >= 1 "
                                "(or set geom_consistency 0 for photometric maps only).");
  }
  if (o.pass < 0 && !o.Selection().All()) {
    throw std::invalid_argument(
        "--" + kPrefix + "shard and image_names need --" + kPrefix + "pass: the passes of a "
        "schedule wait for each other, so only one pass at a time can be sharded.");
  }
}

}  // namespace

void DvpPatchMatchOptions::Check() const {
  VisitDvpPatchMatchOptions(
      [this](const auto& spec, auto field) { CheckOptionRange(kPrefix, spec, field(*this)); });
  const KernelOptions& k = kernel;
  if (k.depth_min > 0 && k.depth_max > 0 && k.depth_min >= k.depth_max) {
    throw std::invalid_argument("--" + kPrefix + "depth_min must be below depth_max.");
  }
  CheckPatchSampling(k);
  CheckRun(*this);
}

ShardSelection DvpPatchMatchOptions::Selection() const {
  return ShardSelection::Parse(shard, image_names, "--" + kPrefix);
}

std::vector<int> DvpPatchMatchOptions::GpuIndices() const {
  std::string spec = gpu_index;
  StringTrim(&spec);
  if (spec.empty() || spec == "-1") return {};
  std::vector<int> gpus;
  for (std::string item : StringSplit(spec, ",")) {
    StringTrim(&item);
    const bool digits = !item.empty() && item.size() <= 4 &&
                        item.find_first_not_of("0123456789") == std::string::npos;
    if (!digits) {
      throw std::invalid_argument("--DvpPatchMatchStereo.gpu_index '" + gpu_index +
                                  "' is not -1 or a comma-separated list of GPU indices "
                                  "(0, 1, ...).");
    }
    gpus.push_back(std::stoi(item));
  }
  return gpus;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
