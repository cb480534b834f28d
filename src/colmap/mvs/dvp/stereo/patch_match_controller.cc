// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/patch_match_controller.h"

#if defined(__linux__)
#include <malloc.h>
#endif

#include <algorithm>
#include <chrono>
#include <iostream>
#include <stdexcept>
#include <utility>

#include "colmap/mvs/dvp/kernel/fitted_normals.h"
#include "colmap/mvs/dvp/stereo/problem_order.h"
#include "colmap/mvs/dvp/stereo/sharded_pass_runner.h"
#include "colmap/mvs/dvp/stereo/work_queue.h"
#include "colmap/util/logging.h"
#include "colmap/util/misc.h"
#include "colmap/util/string.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// COLMAP's patch_match_stereo default.
constexpr double kMinTriangulationAngleDeg = 1.0;
// Hands the heap pages that a problem freed back to the system. glibc keeps
// them otherwise: a 200-image run held 45 MB of RSS for a live heap that
// peaked at 12 MB (heaptrack), and the excess grew with the problems of the
// geometric pass until the caches' bound no longer bounded the process.
void ReturnFreedMemory() {
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// What to do about a fault of the device, by its kind. Every fault ends the
// run as a kill would: the pass states kept so far let a rerun resume.
std::string DeviceFaultAdvice(DeviceFault fault, int width, int height, size_t num_sources) {
  switch (fault) {
    case DeviceFault::kOutOfMemory:
      return StringPrintf(
          "The GPU's memory does not hold this problem: lower "
          "--DvpPatchMatchStereo.max_image_size (the image is %dx%d at this scale), list fewer "
          "source images for it in stereo/patch-match.cfg (it has %zu), or choose a GPU with "
          "more memory (--DvpPatchMatchStereo.gpu_index); then rerun, which resumes.",
          width, height, num_sources);
    case DeviceFault::kKernelFault:
      return "A kernel faulted on the GPU (a bug, or a failing card) and the GPU's context is "
             "lost for this process: rerun, which resumes; if it recurs on this image, try "
             "another GPU (--DvpPatchMatchStereo.gpu_index) and report it with this message.";
    case DeviceFault::kDeviceLost:
      return "The GPU is lost (an ECC error, a reset, or it became unavailable): rerun, which "
             "resumes, with --DvpPatchMatchStereo.gpu_index naming another GPU if this one "
             "stays unusable.";
  }
  return "";
}

// The kernel keeps anchor positions in int16 (kernel/pass_context.h); a
// wider reference would wrap them into other pixels. Before any work, from
// the model's working sizes.
void CheckReferenceSize(const DvpWorkspace& workspace, int image_idx) {
  const Image& image = workspace.GetModel().GetImage(image_idx);
  if (std::max(image.GetWidth(), image.GetHeight()) <= static_cast<size_t>(kMaxAnchorCoordinate)) {
    return;
  }
  throw std::runtime_error(StringPrintf(
      "Image %s is %dx%d at its working size, but a reference image's sides may be at most %d "
      "pixels (the kernel keeps anchor positions in 16 bits). Pass "
      "--DvpPatchMatchStereo.max_image_size %d (or less).",
      workspace.ImageName(image_idx).c_str(), static_cast<int>(image.GetWidth()),
      static_cast<int>(image.GetHeight()), kMaxAnchorCoordinate, kMaxAnchorCoordinate));
}

}  // namespace

DvpPatchMatchController::DvpPatchMatchController(const DvpPatchMatchOptions& options,
                                                 std::string workspace_path,
                                                 std::string workspace_format,
                                                 std::string config_path,
                                                 BackendFactory make_backends)
    : options_(options),
      workspace_path_(std::move(workspace_path)),
      workspace_format_(std::move(workspace_format)),
      config_path_(std::move(config_path)),
      make_backends_(std::move(make_backends)) {
  run_.output_type = options.geom_consistency ? MapType::kGeometric : MapType::kPhotometric;
}

DvpRunSummary DvpPatchMatchController::Run() {
  const auto start = std::chrono::steady_clock::now();
  options_.Check();
  ReadWorkspace();
  ResolveSettings();
  ReadProblems();
  run_.images = ImagesOf(run_.problems);
  ChooseNumScales();
  run_.schedule = MakeSchedule(run_.num_scales, options_.geom_consistency,
                               options_.num_geom_passes);
  if (options_.list_passes) {
    ListPasses(run_, std::cout);
    return summary_;
  }
  resume_ = std::make_unique<ResumeState>(*workspace_, run_, options_);
  // A run of one pass checks the final maps only where it needs them.
  if (options_.pass >= 0) return RunOnePass(start);
  return RunAllPasses(start);
}

// Every pass of the schedule over every unfinished problem, resuming a run
// killed part way.
DvpRunSummary DvpPatchMatchController::RunAllPasses(std::chrono::steady_clock::time_point start) {
  summary_.num_problems = static_cast<int>(run_.problems.size());
  summary_.num_skipped = resume_->FindFinishedProblems();
  if (summary_.num_skipped == summary_.num_problems && !resume_->InProgress()) {
    resume_->Checkpoints().RemoveAll();
    LOG(INFO) << "All " << summary_.num_problems << " problems have their outputs already; "
              << "nothing to do (--DvpPatchMatchStereo.overwrite 1 recomputes them).";
    return summary_;
  }
  // Backends: created only once there is work, so that a finished
  // workspace resumes without touching a GPU.
  CreateWorkers();
  ReadViews();
  summary_.resumed_from_pass = resume_->PlanResume(views_->Geometries());
  summary_.num_skipped = resume_->NumFinished();
  LOG(INFO) << "dvp_patch_match_stereo: " << run_.problems.size() << " problems ("
            << summary_.num_skipped << " already done), " << run_.num_scales
            << " scale(s), backend " << summary_.backend;
  RunSchedule();
  VerifyOutputs();
  resume_->Checkpoints().RemoveAll();
  summary_.num_image_loads = views_->NumImageLoads();
  summary_.seconds = SecondsSince(start);
  LOG(INFO) << StringPrintf(
      "dvp_patch_match_stereo finished %d problems in %.1f s (%d image reads for %zu images: "
      "more mean that cache_size is smaller than the images a pass reads)",
      summary_.num_problems - summary_.num_skipped, summary_.seconds, summary_.num_image_loads,
      run_.images.size());
  return summary_;
}

DvpRunSummary DvpPatchMatchController::RunOnePass(std::chrono::steady_clock::time_point start) {
  ShardedPassRunner::Steps steps;
  steps.start_workers = [this] {
    CreateWorkers();
    ReadViews();
  };
  steps.run_pass = [this](const Pass& pass, const std::vector<bool>& selected) {
    RunPass(pass, selected);
  };
  ShardedPassRunner(options_, *workspace_, run_, resume_.get(), &summary_, std::move(steps))
      .Run(start);
  return summary_;
}

void DvpPatchMatchController::ReadWorkspace() {
  workspace_ = std::make_unique<DvpWorkspace>(workspace_path_, workspace_format_, config_path_,
                                              options_.prior_path, options_.max_image_size,
                                              options_.Selection());
}

// Once, before anything reads the settings (fingerprints, passes). A
// workspace without priors runs as stock DVP would without its prior maps:
// the defaults read them, and a drop-in run before dvp_prior_extractor
// must still work.
void DvpPatchMatchController::ResolveSettings() {
  run_.settings = ResolveRunSettings(options_, workspace_->HasPriors());
  if (!run_.settings.runs_without_priors) return;
  LOG(WARNING) << "No priors in " << workspace_->PriorsDir()
               << ": running without the depth-edge aligned prior, the initialisation "
                  "from the coarse depth and the planar prior (run colmap "
                  "dvp_prior_extractor first to use them).";
}

void DvpPatchMatchController::ReadProblems() {
  std::vector<StereoProblem>& problems = run_.problems;
  problems = workspace_->ReadProblems(kMinTriangulationAngleDeg);
  const auto without_sources = [&](const StereoProblem& p) {
    if (!p.src_image_idxs.empty()) return false;
    LOG(WARNING) << "Ignoring " << workspace_->ImageName(p.ref_image_idx)
                 << ": it has no source images.";
    return true;
  };
  problems.erase(std::remove_if(problems.begin(), problems.end(), without_sources),
                 problems.end());
  for (auto& p : problems) {
    if (p.src_image_idxs.size() > static_cast<size_t>(kMaxSourceViews)) {
      LOG(WARNING) << workspace_->ImageName(p.ref_image_idx) << ": using the first "
                   << kMaxSourceViews << " of " << p.src_image_idxs.size() << " source images.";
      p.src_image_idxs.resize(kMaxSourceViews);
    }
  }
  if (problems.empty()) {
    throw std::runtime_error(workspace_->ConfigPath() + " defines no usable problems.");
  }
  for (const StereoProblem& p : problems) CheckReferenceSize(*workspace_, p.ref_image_idx);
  run_.order = CacheFriendlyOrder(problems);
}

void DvpPatchMatchController::CreateWorkers() {
  backends_ = make_backends_();
  THROW_CHECK(!backends_.empty());
  for (const auto& b : backends_) {
    summary_.backend += (summary_.backend.empty() ? "" : ",") + b->Name();
    LOG(INFO) << "Worker " << b->Describe();
  }
}

void DvpPatchMatchController::ChooseNumScales() {
  int max_side = 0;
  for (int idx : run_.images) {
    const Image& image = workspace_->GetModel().GetImage(idx);
    max_side = std::max<int>(max_side, std::max(image.GetWidth(), image.GetHeight()));
  }
  run_.num_scales = NumScalesFor(options_.num_scales, max_side, options_.coarsest_max_size);
  summary_.num_scales = run_.num_scales;
}

// The image cache, and the preparation of a pass's problems that reads it
// and the resume state.
void DvpPatchMatchController::ReadViews() {
  views_ = std::make_unique<ViewStore>(*workspace_, run_, *resume_, options_.cache_size);
  builder_ = std::make_unique<PassProblemBuilder>(
      run_.settings, workspace_->GetModel().DepthRanges(), run_.num_scales, views_->Pixels(),
      views_->SourceDepths(), [this](size_t problem_idx, const Pass& pass) {
        const int ref = run_.problems[problem_idx].ref_image_idx;
        return resume_->PlanesBefore(views_->Geometry(ref), pass);
      });
}

void DvpPatchMatchController::RunSchedule() {
  const std::vector<bool> all(run_.problems.size(), true);
  for (const Pass& pass : run_.schedule) {
    if (pass.index < resume_->FirstPass()) continue;
    RunPass(pass, all);
    views_->ForgetSourceDepthsUpTo(pass.index);
    // Every problem has finished this pass: nothing reads the one before.
    resume_->RemoveStates(pass.index - 1, all);
  }
}

// Every problem of a pass reads the states of the pass before, never one of
// this pass: the order of problems and workers cannot change results.
void DvpPatchMatchController::RunPass(const Pass& pass, const std::vector<bool>& selected) {
  RunOnWorkers(run_.order.size(), backends_.size(), [&](size_t worker, size_t k) {
    const size_t i = run_.order[k];
    if (!selected[i] || resume_->DoneBefore(i) || ResumeProblem(i, pass)) return;
    ProcessProblem(worker, i, pass);
    ReturnFreedMemory();
  });
}

// A problem of the pass a run resumes at that finished it before the run
// was killed.
bool DvpPatchMatchController::ResumeProblem(size_t problem_idx, const Pass& pass) {
  if (summary_.resumed_from_pass != pass.index) return false;
  const int r = run_.problems[problem_idx].ref_image_idx;
  if (!resume_->FinishedBeforeInterruption(problem_idx, views_->Geometry(r), pass)) return false;
  std::lock_guard<std::mutex> lock(log_mutex_);
  LOG(INFO) << StringPrintf("[scale %d/%d, %s] %s: finished before the interruption",
                            run_.num_scales - pass.scale, run_.num_scales, pass.name,
                            workspace_->ImageName(r).c_str());
  return true;
}

// Every output of the run is read back: a run whose maps did not reach the
// disk intact does not end as a success.
void DvpPatchMatchController::VerifyOutputs() const {
  for (const Pass& pass : run_.schedule) {
    if (!pass.write_maps) continue;
    for (size_t i = 0; i < run_.problems.size(); ++i) {
      if (resume_->DoneBefore(i) && MapTypeOf(pass) != run_.output_type) continue;
      const int r = run_.problems[i].ref_image_idx;
      ThrowIfOutputBroken(workspace_->CheckMaps(r, MapTypeOf(pass)));
    }
  }
}

void DvpPatchMatchController::ProcessProblem(size_t worker, size_t problem_idx,
                                             const Pass& pass) {
  const auto start = std::chrono::steady_clock::now();
  const StereoProblem& problem = run_.problems[problem_idx];
  const std::unique_ptr<PreparedProblem> prepared = builder_->Build(problem_idx, problem, pass);
  const PassProblem& pp = prepared->problem;
  const HostImage& gray = *pp.ref_image;
  const PassResult result = RunOnDevice(worker, problem_idx, pass, pp);
  if (pass.write_maps) {
    const std::vector<Vec3> normals =
        NormalsToWrite(result, gray.width, gray.height, pp.K, pp.params, options_.num_threads);
    workspace_->WriteMaps(problem.ref_image_idx, MapTypeOf(pass), gray.width, gray.height,
                          result.filtered_depth, normals);
  }
  // After the maps: a saved state says that the problem finished the pass.
  resume_->Checkpoints().Save(prepared->ref->name, pass.index, gray.width, gray.height,
                              result.planes);
  LogPass(worker, problem_idx, pass, pp.params, result, SecondsSince(start));
}

// A fault of the device ends the run, named by the problem, its size and
// what to do (DeviceFaultAdvice).
PassResult DvpPatchMatchController::RunOnDevice(size_t worker, size_t problem_idx,
                                                const Pass& pass, const PassProblem& pp) const {
  try {
    return backends_[worker]->RunPass(pp);
  } catch (const DeviceError& e) {
    const StereoProblem& problem = run_.problems[problem_idx];
    const HostImage& gray = *pp.ref_image;
    throw std::runtime_error(StringPrintf(
        "[scale %d/%d, %s] %s (%dx%d, %zu sources) failed on %s: %s. %s",
        run_.num_scales - pass.scale, run_.num_scales, pass.name,
        workspace_->ImageName(problem.ref_image_idx).c_str(), gray.width, gray.height,
        problem.src_image_idxs.size(), backends_[worker]->Name().c_str(), e.what(),
        DeviceFaultAdvice(e.fault(), gray.width, gray.height, problem.src_image_idxs.size())
            .c_str()));
  }
}

// One progress line per problem and pass. The deformable share shows how
// far the prior's areas let the anchor search reach.
void DvpPatchMatchController::LogPass(size_t worker, size_t problem_idx, const Pass& pass,
                                      const KernelParams& params, const PassResult& result,
                                      double seconds) {
  size_t num_reliable = 0, num_valid = 0, num_deformable = 0;
  for (uint8_t r : result.reliable) num_reliable += r;
  for (size_t k = 0; k < result.num_anchors.size(); ++k) {
    num_deformable += IsDeformable(params, result.reliable[k], result.num_anchors[k]);
  }
  for (float d : result.filtered_depth) num_valid += d > 0;
  const StereoProblem& problem = run_.problems[problem_idx];
  const ViewInfo& ref = views_->Geometry(problem.ref_image_idx);
  const HostImage& gray = ref.scales[pass.scale].gray;
  std::lock_guard<std::mutex> lock(log_mutex_);
  const double n = static_cast<double>(result.planes.size());
  const std::string device_memory =
      result.device_bytes > 0
          ? StringPrintf(", %.1f MiB on the device", result.device_bytes / (1024.0 * 1024.0))
          : "";
  LOG(INFO) << StringPrintf(
      "[scale %d/%d, %s] %s (%dx%d, %d sources) on %s: %.2f s, %.0f%% reliable, "
      "%.0f%% deformable, %.0f%% kept%s",
      run_.num_scales - pass.scale, run_.num_scales, pass.name, ref.name.c_str(), gray.width,
      gray.height, static_cast<int>(problem.src_image_idxs.size()),
      backends_[worker]->Name().c_str(), seconds, 100.0 * num_reliable / n,
      100.0 * num_deformable / n, 100.0 * num_valid / n, device_memory.c_str());
}

DvpRunSummary RunDvpPatchMatch(const DvpPatchMatchOptions& options,
                               const std::string& workspace_path,
                               const std::string& workspace_format,
                               const std::string& config_path) {
  return RunDvpPatchMatch(options, workspace_path, workspace_format, config_path,
                          [&options] { return CreateBackends(options); });
}

DvpRunSummary RunDvpPatchMatch(const DvpPatchMatchOptions& options,
                               const std::string& workspace_path,
                               const std::string& workspace_format,
                               const std::string& config_path,
                               const BackendFactory& make_backends) {
  DvpPatchMatchController controller(options, workspace_path, workspace_format, config_path,
                                     make_backends);
  return controller.Run();
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
