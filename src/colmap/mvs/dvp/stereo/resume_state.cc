// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/resume_state.h"

#include <stdexcept>

#include "colmap/util/logging.h"
#include "colmap/util/misc.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// A run's manifest: its fingerprint, then a line per problem that was
// finished before the run began.
std::string DoneBeforeLine(const std::string& image_name) {
  return "done before: " + image_name + "\n";
}

bool ListedDoneBefore(const std::string& manifest, const std::string& image_name) {
  return manifest.find("\n" + DoneBeforeLine(image_name)) != std::string::npos;
}

// Everything the run's maps depend on besides the input files
// (RunFingerprint): the settings, the schedule, the priors read and the
// problems by name.
std::string FingerprintOf(const DvpWorkspace& workspace, const StereoRun& run,
                          const DvpPatchMatchOptions& options) {
  std::vector<std::string> problems;
  for (const StereoProblem& p : run.problems) {
    std::string line = workspace.ImageName(p.ref_image_idx) + ":";
    for (int src : p.src_image_idxs) line += " " + workspace.ImageName(src);
    problems.push_back(line);
  }
  const RunSettings& settings = run.settings;
  const bool priors = settings.reads_labels || settings.reads_prior_depth;
  return RunFingerprint(settings.kernel, run.num_scales, options.geom_consistency,
                        options.num_geom_passes, options.max_image_size,
                        settings.init_from_prior_depth, priors ? workspace.PriorsDir() : "",
                        problems);
}

}  // namespace

ResumeState::ResumeState(const DvpWorkspace& workspace, const StereoRun& run,
                         const DvpPatchMatchOptions& options)
    : workspace_(workspace),
      run_(run),
      fingerprint_(FingerprintOf(workspace, run, options)),
      overwrite_(options.overwrite),
      checkpoints_(workspace.ResumeDir()),
      finished_(run.problems.size(), false),
      done_before_(run.problems.size(), false) {}

bool ResumeState::IsThisRun(const std::string& manifest) const {
  return manifest.rfind(fingerprint_, 0) == 0;
}

bool ResumeState::InProgress() const { return IsThisRun(checkpoints_.ReadManifest()); }

int ResumeState::FindFinishedProblems() {
  finished_.assign(run_.problems.size(), false);
  for (size_t i = 0; i < run_.problems.size(); ++i) {
    if (overwrite_) continue;
    const int r = run_.problems[i].ref_image_idx;
    const std::string why = workspace_.CheckMaps(r, run_.output_type);
    finished_[i] = why.empty();
    if (!finished_[i] && (ExistsFile(workspace_.DepthMapPath(r, run_.output_type)) ||
                          ExistsFile(workspace_.NormalMapPath(r, run_.output_type)))) {
      LOG(WARNING) << why << "; recomputing " << workspace_.ImageName(r) << ".";
    }
  }
  return NumFinished();
}

int ResumeState::NumFinished() const {
  int num = 0;
  for (const bool finished : finished_) num += finished;
  return num;
}

// Resumes when the manifest is this run's and the states are intact: the
// problems it lists as done before still finished, the maps of the passes
// before the one it resumes at still there, the states of the pass before
// loadable.
int ResumeState::PlanResume(const std::vector<ViewInfo>& views) {
  const std::string manifest = checkpoints_.ReadManifest();
  first_pass_ = 0;
  if (!overwrite_ && IsThisRun(manifest)) {
    ReadDoneBeforeFrom(manifest);
    bool intact = true;
    for (size_t i = 0; i < run_.problems.size(); ++i) {
      intact = intact && (!done_before_[i] || finished_[i]);
    }
    first_pass_ = LastCompletePass() + 1;
    intact = intact && MapsOfPassesBeforeExist(first_pass_);
    if (intact && (first_pass_ == 0 || StatesOfPassAreIntact(first_pass_ - 1, views))) {
      LOG(INFO) << "Resuming an interrupted run at pass " << first_pass_ << " of "
                << run_.schedule.size() << " from the states in " << checkpoints_.Dir() << ".";
      return first_pass_;
    }
    LOG(WARNING) << "The pass states in " << checkpoints_.Dir()
                 << " are incomplete; starting the run over.";
  } else if (!manifest.empty()) {
    ForgetMapsOfOtherRun(manifest);
  }
  StartOver();
  return -1;
}

void ResumeState::ReadDoneBeforeFrom(const std::string& manifest) {
  done_before_.assign(run_.problems.size(), false);
  for (size_t i = 0; i < run_.problems.size(); ++i) {
    done_before_[i] = ListedDoneBefore(manifest, NameOf(i));
  }
}

void ResumeState::ForgetMapsOfOtherRun(const std::string& manifest) {
  LOG(WARNING) << "The pass states in " << checkpoints_.Dir()
               << " are of a run with other options or problems; starting over.";
  for (size_t i = 0; i < run_.problems.size(); ++i) {
    const std::string& name = NameOf(i);
    if (!finished_[i] || ListedDoneBefore(manifest, name)) continue;
    LOG(WARNING) << "The maps of " << name << " are from that interrupted run; recomputing them.";
    finished_[i] = false;
  }
}

void ResumeState::StartOver() {
  first_pass_ = 0;
  done_before_ = finished_;
  checkpoints_.RemoveAll();
  std::string record = fingerprint_;
  for (size_t i = 0; i < run_.problems.size(); ++i) {
    if (done_before_[i]) record += DoneBeforeLine(NameOf(i));
  }
  checkpoints_.WriteManifest(record);
}

bool ResumeState::LoadState(const ViewInfo& ref, const SchedulePass& pass,
                            std::vector<Plane>* planes) const {
  const HostImage& size = ref.scales[pass.scale].gray;
  return checkpoints_.Load(ref.name, pass.index, size.width, size.height, planes);
}

std::vector<Plane> ResumeState::PlanesBefore(const ViewInfo& ref, const SchedulePass& pass) const {
  std::vector<Plane> planes;
  const SchedulePass& before = run_.schedule.at(pass.index - 1);
  if (!LoadState(ref, before, &planes)) {
    throw std::runtime_error(
        "The state " + checkpoints_.StatePath(ref.name, before.index) +
        " of the previous pass is missing or damaged (was it removed during the run?); rerun "
        "to start over.");
  }
  return planes;
}

bool ResumeState::FinishedBeforeInterruption(size_t problem_idx, const ViewInfo& ref,
                                             const SchedulePass& pass) const {
  const int r = run_.problems[problem_idx].ref_image_idx;
  if (pass.write_maps && !workspace_.CheckMaps(r, MapTypeOf(pass)).empty()) return false;
  std::vector<Plane> planes;
  return LoadState(ref, pass, &planes);
}

void ResumeState::RemoveStates(int pass, const std::vector<bool>& of) const {
  if (pass < 0) return;
  for (size_t i = 0; i < run_.problems.size(); ++i) {
    if (of[i]) checkpoints_.Remove(NameOf(i), pass);
  }
}

const std::string& ResumeState::NameOf(size_t problem_idx) const {
  return workspace_.ImageName(run_.problems[problem_idx].ref_image_idx);
}

// The last pass that every problem of the run finished, or -1.
int ResumeState::LastCompletePass() const {
  int last = -1;
  for (const SchedulePass& pass : run_.schedule) {
    bool complete = true;
    for (size_t i = 0; i < run_.problems.size() && complete; ++i) {
      complete = done_before_[i] || ExistsFile(checkpoints_.StatePath(NameOf(i), pass.index));
    }
    if (complete) last = pass.index;
  }
  return last;
}

// Whether the maps that passes before first_pass wrote still pass the check.
bool ResumeState::MapsOfPassesBeforeExist(int first_pass) const {
  for (const SchedulePass& pass : run_.schedule) {
    if (pass.index >= first_pass || !pass.write_maps) continue;
    for (size_t i = 0; i < run_.problems.size(); ++i) {
      if (done_before_[i]) continue;
      const std::string why = workspace_.CheckMaps(run_.problems[i].ref_image_idx, MapTypeOf(pass));
      if (!why.empty()) {
        LOG(WARNING) << why << ".";
        return false;
      }
    }
  }
  return true;
}

// Whether every run problem's planes after `pass` load, as that pass left them.
bool ResumeState::StatesOfPassAreIntact(int pass, const std::vector<ViewInfo>& views) const {
  std::vector<Plane> planes;
  for (size_t i = 0; i < run_.problems.size(); ++i) {
    if (done_before_[i]) continue;
    if (!LoadState(views[run_.problems[i].ref_image_idx], run_.schedule[pass], &planes)) {
      return false;
    }
  }
  return true;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
