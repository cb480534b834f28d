// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The controller of `colmap dvp_patch_match_stereo`, in the shape of
// COLMAP's PatchMatchController: read the workspace, read the problems,
// run the coarse-to-fine schedule of passes over all problems on the chosen
// backends, process one problem of a pass at a time. Every file goes
// through DvpWorkspace, the pass states of a resumable run through
// PassCheckpoints.
//
// Resume: a problem whose final maps pass DvpWorkspace::CheckMaps is
// finished; others are (re)computed, with a warning naming a map that
// failed the check. A run killed part way resumes from the pass states it
// saved (same fingerprint), and then writes the maps an uninterrupted run
// writes, byte for byte. Problems finished before a run began (no states:
// an earlier run, another configuration) lend their final depth maps to
// the others as source depths in every pass.
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/stereo/pass_checkpoint.h"
#include "colmap/mvs/dvp/stereo/patch_match_options.h"
#include "colmap/mvs/dvp/stereo/problem_config.h"
#include "colmap/mvs/dvp/stereo/views.h"
#include "colmap/mvs/dvp/stereo/workers.h"
#include "colmap/mvs/dvp/stereo/workspace.h"

namespace colmap {
namespace mvs {
namespace dvp {

struct DvpRunSummary {
  int num_problems = 0;
  int num_skipped = 0;  // outputs existed already (resume)
  int resumed_from_pass = -1;  // the first pass this run computed, if it resumed
  int num_scales = 0;
  std::string backend;
  double seconds = 0;
};

class DvpPatchMatchController {
 public:
  DvpPatchMatchController(const DvpPatchMatchOptions& options, std::string workspace_path,
                          std::string workspace_format, std::string config_path,
                          BackendFactory make_backends);

  // Runs the whole workspace. Throws std::runtime_error with a message that
  // names the offending file and the fix for bad input.
  DvpRunSummary Run();

 private:
  // One pass of the schedule over every unfinished problem.
  struct Pass {
    int index = 0;  // distinct per pass, for the random streams
    int scale = 0;
    bool geometric = false;
    const char* name = "";
    bool write_maps = false;  // at the finest scale, the last pass of its type
  };
  // The latest pass of one problem at the current scale.
  struct ProblemState {
    std::vector<Plane> planes;
    HostImage depth_image;  // unfiltered depth (the source depth of others)
  };
  static MapType MapTypeOf(const Pass& pass);
  static void SetDepthImage(const HostImage& gray, ProblemState* st);

  void ReadWorkspace();
  void ReadProblems();
  void FindFinishedProblems();
  void CreateWorkers();
  void FindInvolvedImages();
  void ChooseNumScales();
  void BuildSchedule();
  std::string Fingerprint() const;
  void PlanResume();
  void ForgetMapsOfOtherRun(const std::string& manifest);
  void StartOver();
  void ReadDoneBeforeFrom(const std::string& manifest);
  int LastCompletePass() const;
  bool MapsOfPassesBeforeExist(int first_pass) const;
  bool LoadStatesOf(int pass);
  bool LoadState(size_t problem_idx, const Pass& pass);
  void ReadViews(const std::vector<int>& images);
  bool IsRead(int image_idx) const { return !views_[image_idx].scales.empty(); }
  void ReadDoneDepths();
  void CheckPriorsExist() const;
  void RunSchedule();
  void SetScale(int scale);
  void RunPass(const Pass& pass);
  bool ResumeProblem(size_t problem_idx, const Pass& pass);
  void VerifyOutputs() const;
  const HostImage* LatestDepth(int image_idx) const;
  std::vector<HostImage> SnapshotSourceDepths(int scale) const;
  void ProcessProblem(size_t worker, size_t problem_idx, const Pass& pass,
                      const std::vector<HostImage>& source_depths);
  KernelParams ProblemParams(const StereoProblem& problem, const Pass& pass) const;
  std::vector<Plane> InitialPlanes(size_t problem_idx, const Pass& pass, bool* random_init) const;
  // One pass, of one shard (sharded_pass.cc).
  DvpRunSummary PrintSchedule() const;
  DvpRunSummary RunOnePass(std::chrono::steady_clock::time_point start);
  void SelectProblems();
  bool PlanOnePass(const Pass& pass);
  bool AllSelectedFinished() const;
  bool HasStateAfter(size_t problem_idx, int pass) const;
  std::vector<int> ImagesOfSelected() const;
  void LoadStatesFor(const Pass& previous);
  void VerifyPassOutputs(const Pass& pass) const;
  void RemoveStatesOfSelected(int pass) const;
  void EndRunIfComplete();
  void LogPass(size_t worker, size_t problem_idx, const Pass& pass, const KernelParams& params,
               const PassResult& result, double seconds);

  const DvpPatchMatchOptions options_;
  const std::string workspace_path_;
  const std::string workspace_format_;
  const std::string config_path_;
  const BackendFactory make_backends_;
  const MapType output_type_;

  std::unique_ptr<DvpWorkspace> workspace_;
  std::vector<StereoProblem> problems_;
  std::vector<bool> finished_;     // final maps exist and pass the check
  std::vector<bool> done_before_;  // finished before this run began (no pass states)
  std::vector<bool> selected_;     // the problems this process runs (a shard's, or all)
  std::vector<Pass> schedule_;
  std::unique_ptr<PassCheckpoints> checkpoints_;
  int first_pass_ = 0;  // the first pass to run (> 0 when resuming)
  std::vector<std::pair<float, float>> depth_ranges_;
  std::vector<int> involved_;  // every reference and source image, sorted
  std::vector<ViewInfo> views_;
  std::vector<ProblemState> states_;
  // Final depths of finished problems at the current scale.
  std::vector<HostImage> done_depth_at_scale_;
  std::vector<std::unique_ptr<Backend>> backends_;
  int num_scales_ = 0;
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
