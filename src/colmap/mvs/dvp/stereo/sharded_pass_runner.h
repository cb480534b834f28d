// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// A run of one pass of the schedule (--DvpPatchMatchStereo.pass), over all
// problems or one shard of them: one task of a job array on a cluster
// (tools/dvp_slurm.py). The passes of a run then meet only on the disk, in
// the states that an uninterrupted run keeps for its resume
// (pass_checkpoint.h): pass p of a problem reads its own planes and its
// sources' depths after pass p - 1 from there, exactly what a single
// process holds in memory, so the maps are those of a single process, byte
// for byte, however the problems are sharded. The manifest (run.txt) is
// written by the first shard of pass 0 and read by all the others; the
// last shard of the final pass removes the states.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <vector>

#include "colmap/mvs/dvp/stereo/patch_match_options.h"
#include "colmap/mvs/dvp/stereo/resume_state.h"
#include "colmap/mvs/dvp/stereo/schedule.h"
#include "colmap/mvs/dvp/stereo/stereo_run.h"
#include "colmap/mvs/dvp/stereo/workspace.h"

namespace colmap {
namespace mvs {
namespace dvp {

class ShardedPassRunner {
 public:
  // What the controller does for the runner, once the shard has work.
  struct Steps {
    // Creates the workers (they name summary->backend) and the image cache.
    std::function<void()> start_workers;
    // Runs `pass` over the problems `selected` marks but those done before;
    // a problem that has a state of the pass (summary->resumed_from_pass)
    // finished it before.
    std::function<void(const SchedulePass& pass, const std::vector<bool>& selected)> run_pass;
  };

  // The workspace (opened for options.Selection()), the run, the resume
  // state and the controller's summary, which the runner fills, outlive it.
  ShardedPassRunner(const DvpPatchMatchOptions& options, const DvpWorkspace& workspace,
                    const StereoRun& run, ResumeState* resume, DvpRunSummary* summary,
                    Steps steps);

  // Runs pass options.pass of the shard; `start`: when the run began.
  // Throws std::invalid_argument for options that no pass can run with,
  // std::runtime_error naming the file and the fix otherwise.
  void Run(std::chrono::steady_clock::time_point start);

 private:
  void SelectProblems();
  bool PlanOnePass(const SchedulePass& pass);
  bool AllSelectedFinished() const;
  bool HasStateAfter(size_t problem_idx, int pass) const;
  void CheckStatesFor(const SchedulePass& previous) const;
  void VerifyPassOutputs(const SchedulePass& pass) const;
  void EndRunIfComplete();

  const DvpPatchMatchOptions& options_;
  const DvpWorkspace& workspace_;
  const StereoRun& run_;
  ResumeState* const resume_;
  DvpRunSummary* const summary_;
  const Steps steps_;
  std::vector<bool> selected_;  // the problems this process runs (a shard's, or all)
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
