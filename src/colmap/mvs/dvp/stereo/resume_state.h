// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The resume state of a run: what is finished, what was finished before
// the run began, and the pass a run resumes at, kept in the pass states and
// the manifest of PassCheckpoints (pass_checkpoint.h).
//
// A problem whose final maps pass DvpWorkspace::CheckMaps is finished. A
// run's manifest (run.txt) is its fingerprint, then a line per problem
// finished before the run began: those have no pass states and lend their
// final depth maps to the others as source depths in every pass. A run
// killed part way resumes from the states it saved when the manifest is
// this run's (same fingerprint) and the states are intact; else it starts
// over, and the maps that another run left unlisted are recomputed.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "colmap/mvs/dvp/stereo/pass_checkpoint.h"
#include "colmap/mvs/dvp/stereo/patch_match_options.h"
#include "colmap/mvs/dvp/stereo/stereo_run.h"
#include "colmap/mvs/dvp/stereo/views.h"
#include "colmap/mvs/dvp/stereo/workspace.h"

namespace colmap {
namespace mvs {
namespace dvp {

// The states' sizes come from the views' geometry (views.h: a reference's
// working size at the pass's scale), which the callers hold.
class ResumeState {
 public:
  // The workspace and the run outlive the state; `options` give the
  // fingerprint and overwrite.
  ResumeState(const DvpWorkspace& workspace, const StereoRun& run,
              const DvpPatchMatchOptions& options);

  const PassCheckpoints& Checkpoints() const { return checkpoints_; }
  // Whether `manifest` (PassCheckpoints::ReadManifest) is this run's.
  bool IsThisRun(const std::string& manifest) const;
  // Whether the manifest on disk is this run's: the run is in progress.
  bool InProgress() const;

  // Checks every problem's final maps (none are finished with overwrite);
  // names, with a warning, a map that exists but fails the check. Returns
  // the number of finished problems.
  int FindFinishedProblems();
  int NumFinished() const;

  // The plan of a whole run (after FindFinishedProblems): resumes the run
  // on disk, or starts over and records this run. Returns the pass it
  // resumes at, or -1 when it starts over. `views`: every image's
  // geometry, by image index.
  int PlanResume(const std::vector<ViewInfo>& views);
  // The first pass to run (> 0 when resuming).
  int FirstPass() const { return first_pass_; }
  bool DoneBefore(size_t problem_idx) const { return done_before_[problem_idx]; }

  // The steps of a sharded pass's plan (sharded_pass_runner.h).
  void ReadDoneBeforeFrom(const std::string& manifest);
  // What the run of `manifest` (another one) finished is of its options:
  // only what it found done stays finished.
  void ForgetMapsOfOtherRun(const std::string& manifest);
  // A new run: no states, and a manifest of what was finished before it.
  void StartOver();

  // The planes of the problem of `ref` after `pass`, or false when its
  // state is missing or not of the reference's size at the pass's scale.
  bool LoadState(const ViewInfo& ref, const SchedulePass& pass, std::vector<Plane>* planes) const;
  // The planes of the problem of `ref` after the pass before `pass`, which
  // it ran; throws naming the state when it is missing or damaged.
  std::vector<Plane> PlanesBefore(const ViewInfo& ref, const SchedulePass& pass) const;
  // Whether the problem finished `pass` before the run was killed: its
  // state, and its maps if the pass writes maps.
  bool FinishedBeforeInterruption(size_t problem_idx, const ViewInfo& ref,
                                  const SchedulePass& pass) const;
  // Removes the states after `pass` (none when < 0) of the problems that
  // `of` marks.
  void RemoveStates(int pass, const std::vector<bool>& of) const;

 private:
  const std::string& NameOf(size_t problem_idx) const;
  int LastCompletePass() const;
  bool MapsOfPassesBeforeExist(int first_pass) const;
  bool StatesOfPassAreIntact(int pass, const std::vector<ViewInfo>& views) const;

  const DvpWorkspace& workspace_;
  const StereoRun& run_;
  const std::string fingerprint_;
  const bool overwrite_;
  const PassCheckpoints checkpoints_;
  std::vector<bool> finished_;     // final maps exist and pass the check
  std::vector<bool> done_before_;  // finished before this run began (no pass states)
  int first_pass_ = 0;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
