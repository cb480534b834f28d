// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The controller of `colmap dvp_patch_match_stereo`, in the shape of
// COLMAP's PatchMatchController: read the workspace, read the problems,
// run the coarse-to-fine schedule of passes over all problems on the chosen
// backends, process one problem of a pass at a time. Every file goes
// through DvpWorkspace, the pass states of a resumable run through
// PassCheckpoints.
//
// The parts it runs: the schedule (schedule.h), the resume state of a run
// killed part way (resume_state.h), the images through caches bounded by
// cache_size (view_store.h), a problem's inputs for a pass
// (pass_problem_builder.h) and a run of one pass of one shard
// (sharded_pass_runner.h).
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/stereo/pass_problem_builder.h"
#include "colmap/mvs/dvp/stereo/patch_match_options.h"
#include "colmap/mvs/dvp/stereo/resume_state.h"
#include "colmap/mvs/dvp/stereo/schedule.h"
#include "colmap/mvs/dvp/stereo/stereo_run.h"
#include "colmap/mvs/dvp/stereo/view_store.h"
#include "colmap/mvs/dvp/stereo/workers.h"
#include "colmap/mvs/dvp/stereo/workspace.h"

namespace colmap {
namespace mvs {
namespace dvp {

class DvpPatchMatchController {
 public:
  DvpPatchMatchController(const DvpPatchMatchOptions& options, std::string workspace_path,
                          std::string workspace_format, std::string config_path,
                          BackendFactory make_backends);

  // Runs the whole workspace. Throws std::runtime_error with a message that
  // names the offending file and the fix for bad input.
  DvpRunSummary Run();

 private:
  using Pass = SchedulePass;  // schedule.h

  void ReadWorkspace();
  void ResolveSettings();
  void ReadProblems();
  void ChooseNumScales();
  DvpRunSummary RunAllPasses(std::chrono::steady_clock::time_point start);
  // One pass, of one shard (sharded_pass_runner.h).
  DvpRunSummary RunOnePass(std::chrono::steady_clock::time_point start);
  void CreateWorkers();
  void ReadViews();
  void RunSchedule();
  void RunPass(const Pass& pass, const std::vector<bool>& selected);
  bool ResumeProblem(size_t problem_idx, const Pass& pass);
  void VerifyOutputs() const;
  void ProcessProblem(size_t worker, size_t problem_idx, const Pass& pass);
  PassResult RunOnDevice(size_t worker, size_t problem_idx, const Pass& pass,
                         const PassProblem& pp) const;
  void LogPass(size_t worker, size_t problem_idx, const Pass& pass, const KernelParams& params,
               const PassResult& result, double seconds);

  const DvpPatchMatchOptions options_;
  const std::string workspace_path_;
  const std::string workspace_format_;
  const std::string config_path_;
  const BackendFactory make_backends_;

  std::unique_ptr<DvpWorkspace> workspace_;
  StereoRun run_;
  std::unique_ptr<ResumeState> resume_;
  std::unique_ptr<ViewStore> views_;             // created once there is work (ReadViews)
  std::unique_ptr<PassProblemBuilder> builder_;  // reads views_
  std::vector<std::unique_ptr<Backend>> backends_;
  DvpRunSummary summary_;
  std::mutex log_mutex_;
};

// The entry point of the command: the controller on CreateBackends(options)
// or on the workers of `make_backends`.
DvpRunSummary RunDvpPatchMatch(const DvpPatchMatchOptions& options,
                               const std::string& workspace_path,
                               const std::string& workspace_format = "COLMAP",
                               const std::string& config_path = "");
DvpRunSummary RunDvpPatchMatch(const DvpPatchMatchOptions& options,
                               const std::string& workspace_path,
                               const std::string& workspace_format,
                               const std::string& config_path,
                               const BackendFactory& make_backends);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
