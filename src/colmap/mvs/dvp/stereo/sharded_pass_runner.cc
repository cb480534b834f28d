// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/sharded_pass_runner.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "colmap/mvs/dvp/util/process_lock.h"
#include "colmap/util/logging.h"
#include "colmap/util/misc.h"
#include "colmap/util/string.h"

namespace colmap {
namespace mvs {
namespace dvp {

ShardedPassRunner::ShardedPassRunner(const DvpPatchMatchOptions& options,
                                     const DvpWorkspace& workspace, const StereoRun& run,
                                     ResumeState* resume, DvpRunSummary* summary, Steps steps)
    : options_(options),
      workspace_(workspace),
      run_(run),
      resume_(resume),
      summary_(summary),
      steps_(std::move(steps)),
      selected_(run.problems.size(), true) {}

void ShardedPassRunner::Run(std::chrono::steady_clock::time_point start) {
  if (options_.overwrite) {
    throw std::invalid_argument(
        "--DvpPatchMatchStereo.overwrite cannot be combined with pass: the shards of a pass "
        "would discard each other's states. Remove stereo/depth_maps and normal_maps instead.");
  }
  const std::vector<SchedulePass>& schedule = run_.schedule;
  if (options_.pass >= static_cast<int>(schedule.size())) {
    throw std::invalid_argument("--DvpPatchMatchStereo.pass " + std::to_string(options_.pass) +
                                ": the schedule has passes 0 to " +
                                std::to_string(schedule.size() - 1) +
                                " (--DvpPatchMatchStereo.list_passes 1 lists them).");
  }
  const SchedulePass& pass = schedule[options_.pass];
  SelectProblems();
  if (!PlanOnePass(pass)) return;
  for (size_t i = 0; i < run_.problems.size(); ++i) {
    if (!selected_[i]) continue;
    summary_->num_problems++;
    // A problem that has moved on to a later pass has finished this one.
    if (resume_->DoneBefore(i) || HasStateAfter(i, pass.index)) {
      selected_[i] = false;
      summary_->num_skipped++;
    }
  }
  const std::string what = StringPrintf("pass %d (%s, scale %d/%d), %s", pass.index, pass.name,
                                        run_.num_scales - pass.scale, run_.num_scales,
                                        options_.Selection().Describe().c_str());
  if (summary_->num_skipped < summary_->num_problems) {
    // Only the images of the selected problems are read, when their
    // problems run (the image cache loads on demand).
    steps_.start_workers();
    if (pass.index > 0) CheckStatesFor(schedule[pass.index - 1]);
    summary_->resumed_from_pass = pass.index;  // a state of this pass is its record
    LOG(INFO) << "dvp_patch_match_stereo " << what << ": " << summary_->num_problems
              << " problems (" << summary_->num_skipped << " done), backend "
              << summary_->backend;
    steps_.run_pass(pass, selected_);
    VerifyPassOutputs(pass);
    // Every pass before this one is complete (its job array succeeded):
    // nothing reads the states of the pass before the last.
    resume_->RemoveStates(pass.index - 2, selected_);
  }
  if (pass.index + 1 == static_cast<int>(schedule.size())) EndRunIfComplete();
  summary_->seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  LOG(INFO) << StringPrintf("dvp_patch_match_stereo %s finished %d problems in %.1f s",
                            what.c_str(), summary_->num_problems - summary_->num_skipped,
                            summary_->seconds);
}

// selected_: the problems of the shard or the listed images, in the order of
// patch-match.cfg; a listed image that is no problem's reference is an error.
void ShardedPassRunner::SelectProblems() {
  const ShardSelection selection = options_.Selection();
  std::vector<std::string> names;
  for (size_t i = 0; i < run_.problems.size(); ++i) {
    names.push_back(workspace_.ImageName(run_.problems[i].ref_image_idx));
    selected_[i] = selection.Selects(i, names.back());
  }
  const std::vector<std::string> unknown = selection.UnknownNames(names);
  if (!unknown.empty()) {
    throw std::invalid_argument("--DvpPatchMatchStereo.image_names: " + unknown.front() +
                                " is no problem's reference image in " +
                                workspace_.ConfigPath() + ".");
  }
}

// What was done before the run, from the run's manifest, which the first
// shard of pass 0 writes. False when there is nothing to do: the run has
// ended.
bool ShardedPassRunner::PlanOnePass(const SchedulePass& pass) {
  const ProcessLock plan(workspace_.PlanLockPath(), "dvp_patch_match_stereo", LockMode::kWait);
  const std::string manifest = resume_->Checkpoints().ReadManifest();
  if (resume_->IsThisRun(manifest)) {
    resume_->ReadDoneBeforeFrom(manifest);
    return true;
  }
  if (pass.index > 0) {
    // No run in progress: it has ended (its states are removed), or never began.
    if (AllSelectedFinished()) {
      LOG(INFO) << "The run has ended: the maps of these problems exist; nothing to do.";
      return false;
    }
    throw std::runtime_error(
        "Pass " + std::to_string(pass.index) + " reads the states of pass " +
        std::to_string(pass.index - 1) + " of a run with these options, and " +
        resume_->Checkpoints().Dir() +
        (manifest.empty() ? " holds no run" : " holds a run with other options or problems") +
        ". Run the passes from 0 with the same options.");
  }
  summary_->num_problems = static_cast<int>(run_.problems.size());
  summary_->num_skipped = resume_->FindFinishedProblems();
  if (summary_->num_skipped == summary_->num_problems) {
    LOG(INFO) << "All " << summary_->num_problems << " problems have their outputs already; "
              << "nothing to do.";
    return false;
  }
  if (!manifest.empty()) resume_->ForgetMapsOfOtherRun(manifest);
  resume_->StartOver();
  *summary_ = DvpRunSummary();  // counted again for this shard
  return true;
}

bool ShardedPassRunner::AllSelectedFinished() const {
  for (size_t i = 0; i < run_.problems.size(); ++i) {
    if (selected_[i] &&
        !workspace_.CheckMaps(run_.problems[i].ref_image_idx, run_.output_type).empty()) {
      return false;
    }
  }
  return true;
}

bool ShardedPassRunner::HasStateAfter(size_t problem_idx, int pass) const {
  const std::string& name = workspace_.ImageName(run_.problems[problem_idx].ref_image_idx);
  for (const SchedulePass& later : run_.schedule) {
    if (later.index > pass && ExistsFile(resume_->Checkpoints().StatePath(name, later.index))) {
      return true;
    }
  }
  return false;
}

// The states after `previous` of the selected problems (their planes) and
// of the problems of their source images (their depths) are there: a pass
// of a shard must not start before every shard of the pass before ended.
void ShardedPassRunner::CheckStatesFor(const SchedulePass& previous) const {
  std::vector<bool> read(workspace_.GetModel().NumImages(), false);
  for (int idx : ImagesOf(run_.problems, selected_)) read[idx] = true;
  for (size_t i = 0; i < run_.problems.size(); ++i) {
    const int r = run_.problems[i].ref_image_idx;
    if (resume_->DoneBefore(i) || !read[r]) continue;
    const std::string state =
        resume_->Checkpoints().StatePath(workspace_.ImageName(r), previous.index);
    if (!ExistsFile(state)) {
      throw std::runtime_error("The state of " + workspace_.ImageName(r) + " after pass " +
                               std::to_string(previous.index) + " (" + state +
                               ") is missing: run every shard of pass " +
                               std::to_string(previous.index) + " first.");
    }
  }
}

void ShardedPassRunner::VerifyPassOutputs(const SchedulePass& pass) const {
  for (size_t i = 0; i < run_.problems.size(); ++i) {
    if (!selected_[i]) continue;
    const int r = run_.problems[i].ref_image_idx;
    // The final pass's states may be gone already (EndRunIfComplete of
    // another shard); its maps are its record.
    const std::string state = resume_->Checkpoints().StatePath(workspace_.ImageName(r), pass.index);
    const bool final_pass = pass.index == run_.schedule.back().index;
    std::string why = final_pass || ExistsFile(state) ? "" : state + " is missing";
    if (why.empty() && pass.write_maps) why = workspace_.CheckMaps(r, MapTypeOf(pass));
    ThrowIfOutputBroken(why);
  }
}

// The last shard of the final pass to end removes the run's states (and
// what killed tasks left): a later run starts afresh, as after a single process.
void ShardedPassRunner::EndRunIfComplete() {
  const ProcessLock plan(workspace_.PlanLockPath(), "dvp_patch_match_stereo", LockMode::kWait);
  if (!resume_->InProgress()) return;
  const int last = run_.schedule.back().index;
  for (size_t i = 0; i < run_.problems.size(); ++i) {
    const std::string& name = workspace_.ImageName(run_.problems[i].ref_image_idx);
    if (!resume_->DoneBefore(i) && !ExistsFile(resume_->Checkpoints().StatePath(name, last))) {
      return;
    }
  }
  resume_->Checkpoints().RemoveAll();
  workspace_.RemoveTemporariesOfDeadRuns();
  LOG(INFO) << "Every problem has finished the final pass: the run is complete.";
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
