// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// What one problem needs for one pass of the schedule, gathered for the
// kernel: the reference's and its sources' images at the pass's scale, the
// sources' depths of the pass before, the prior's maps (labels, area
// planes, inverse coarse depth), the pass's parameters and the initial
// planes. The controller only runs what this builds, so how a pass reads
// its inputs is in one place.
#pragma once

#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/stereo/bounded_cache.h"
#include "colmap/mvs/dvp/stereo/depth_range.h"
#include "colmap/mvs/dvp/stereo/problem_config.h"
#include "colmap/mvs/dvp/stereo/run_settings.h"
#include "colmap/mvs/dvp/stereo/schedule.h"
#include "colmap/mvs/dvp/stereo/views.h"

namespace colmap {
namespace mvs {
namespace dvp {

// Source depths are keyed by the pass that reads them and the image.
using SourceDepthKey = std::pair<int, int>;
using ViewCache = BoundedCache<int, ViewInfo>;
using SourceDepthCache = BoundedCache<SourceDepthKey, HostImage>;

// A PassProblem with everything it points to. The cached images are held
// here until the pass is done, because the caches may evict them meanwhile.
// Not movable: `problem` points into the members.
struct PreparedProblem {
  PreparedProblem() = default;
  PreparedProblem(const PreparedProblem&) = delete;
  PreparedProblem& operator=(const PreparedProblem&) = delete;

  PassProblem problem;
  std::shared_ptr<const ViewInfo> ref;
  std::vector<std::shared_ptr<const ViewInfo>> src_pixels;
  std::vector<std::shared_ptr<const HostImage>> src_depths;
  HostImage labels;
  std::vector<Plane> area_planes;
  HostImage prior_inverse_depth;
  std::vector<Plane> init_planes;
};

class PassProblemBuilder {
 public:
  // The problem's planes after the pass before `pass`, which it ran (from
  // the resume state, pass_checkpoint.h).
  using PlanesBefore =
      std::function<std::vector<Plane>(size_t problem_idx, const SchedulePass& pass)>;

  // `depth_ranges` (per image, the sparse points') and the caches outlive
  // the builder.
  PassProblemBuilder(const RunSettings& settings, const std::vector<DepthRange>& depth_ranges,
                     int num_scales, ViewCache* view_pixels, SourceDepthCache* source_depths,
                     PlanesBefore planes_before);

  std::unique_ptr<PreparedProblem> Build(size_t problem_idx, const StereoProblem& problem,
                                         const SchedulePass& pass) const;

 private:
  void AddSources(const StereoProblem& problem, const SchedulePass& pass,
                  PreparedProblem* out) const;
  void AddPriors(const ViewInfo& ref, const SchedulePass& pass, PreparedProblem* out) const;
  // The pass's parameters for this problem: its depth range (the sparse
  // points', widened to the reference's coarse depth) and anchor radius.
  KernelParams Params(const StereoProblem& problem, const SchedulePass& pass,
                      const ViewInfo& ref) const;
  std::vector<Plane> InitialPlanes(size_t problem_idx, const SchedulePass& pass,
                                   const ViewInfo& ref, bool* random_init) const;

  const RunSettings& settings_;
  const std::vector<DepthRange>& depth_ranges_;
  const int num_scales_;
  ViewCache* const view_pixels_;
  SourceDepthCache* const source_depths_;
  const PlanesBefore planes_before_;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
