// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The CPU backend: the pass schedule as OpenMP loops over the shared
// per-pixel code. It is the fallback for machines without CUDA and the
// reference the CUDA backend is compared with.
#include <algorithm>
#include <stdexcept>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/kernel/pass_schedule.h"
#include "colmap/mvs/dvp/kernel/pixel_update.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

class CpuExecutor {
 public:
  CpuExecutor(const PassProblem& problem, int num_threads) : num_threads_(num_threads) {
    CheckPassInputSizes(problem);
    const HostImage& ref = *problem.ref_image;
    width_ = ref.width;
    height_ = ref.height;
    AllocateState(problem);
    BindSources(problem.sources);
    ctx_.ref = ImageView{ref.data.data(), ref.width, ref.height};
    ctx_.K = problem.K;
    BindState();
    if (problem.labels != nullptr && !problem.labels->Empty()) {
      ctx_.state.labels = problem.labels->data.data();
    }
    if (problem.area_planes != nullptr && !problem.area_planes->empty()) {
      ctx_.state.area_planes = problem.area_planes->data();
    }
    if (problem.prior_inverse_depth != nullptr && !problem.prior_inverse_depth->Empty()) {
      ctx_.state.prior_inverse_depth = problem.prior_inverse_depth->data.data();
    }
  }

  void Init(const KernelParams& params, bool random_init) {
    ctx_.params = params;
    ForAllPixels([&](int x, int y) { InitPixel(ctx_, x, y, random_init); });
  }
  void Classify(const KernelParams& params) {
    ctx_.params = params;
    // Classification reads planes and masks only, never the flags it writes.
    ForAllPixels([&](int x, int y) {
      reliable_[PixelIndex(ctx_, x, y)] = ClassifyReliable(ctx_, x, y) ? 1 : 0;
    });
  }
  void SearchAnchors(const KernelParams& params) {
    ctx_.params = params;
    CountReliable();
    ForAllPixels([&](int x, int y) { dvp::SearchAnchors(ctx_, x, y); });
  }
  void Update(const KernelParams& params) {
    ctx_.params = params;
    const int color = params.color;
#pragma omp parallel for schedule(dynamic, 2) num_threads(num_threads_)
    for (int y = 0; y < height_; ++y) {
      for (int x = (y + color) % 2; x < width_; x += 2) UpdatePixel(ctx_, x, y);
    }
  }
  void Filter(const KernelParams& params) {
    ctx_.params = params;
    ForAllPixels([&](int x, int y) { depth_[PixelIndex(ctx_, x, y)] = FilteredDepth(ctx_, x, y); });
  }

  PassResult TakeResult() {
    PassResult result;
    result.planes = std::move(planes_);
    result.costs = std::move(costs_);
    result.filtered_depth = std::move(depth_);
    result.reliable = std::move(reliable_);
    result.num_anchors = std::move(num_anchors_);
    result.anchor_planes = std::move(anchor_planes_);
    return result;
  }

 private:
  // The per-pixel state at its start: the initial planes (unless random),
  // no cost, view, anchor or anchor plane yet, every pixel reliable.
  void AllocateState(const PassProblem& problem) {
    const size_t n = static_cast<size_t>(width_) * height_;
    planes_.resize(n);
    if (!problem.random_init && problem.init_planes != nullptr) planes_ = *problem.init_planes;
    costs_.assign(n, kMaxCost);
    masks_.assign(n, 0);
    reliable_.assign(n, 1);
    anchors_.assign(n * 2 * kNumAnchors, 0);
    anchor_masks_.assign(n * kNumAnchors, 0);
    num_anchors_.assign(n, 0);
    anchor_planes_.assign(n, Plane());
    for (auto& p : anchor_planes_) p.depth = -1;
    depth_.assign(n, 0);
  }

  // The sources' views over the problem's images, with their bilinear quads.
  void BindSources(const std::vector<PassSource>& sources) {
    views_.resize(sources.size());
    bilinear_quads_.resize(sources.size());
    for (size_t j = 0; j < sources.size(); ++j) {
      const PassSource& s = sources[j];
      SourceView& v = views_[j];
      v.image = ImageView{s.image->data.data(), s.image->width, s.image->height};
      v.bilinear_quads = MakeBilinearQuads(v.image, &bilinear_quads_[j]);
      v.K = s.K;
      v.src_from_ref = s.src_from_ref;
      v.ref_from_src = s.ref_from_src;
      if (s.depth != nullptr && !s.depth->Empty()) {
        v.depth = ImageView{s.depth->data.data(), s.depth->width, s.depth->height};
      }
    }
    ctx_.views = views_.data();
    ctx_.num_views = static_cast<int>(views_.size());
  }

  void BindState() {
    ctx_.state.planes = planes_.data();
    ctx_.state.costs = costs_.data();
    ctx_.state.view_masks = masks_.data();
    ctx_.state.reliable = reliable_.data();
    ctx_.state.anchors = anchors_.data();
    ctx_.state.anchor_masks = anchor_masks_.data();
    ctx_.state.num_anchors = num_anchors_.data();
    ctx_.state.anchor_planes = anchor_planes_.data();
  }

  template <class F>
  void ForAllPixels(F f) {
#pragma omp parallel for schedule(dynamic, 2) num_threads(num_threads_)
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) f(x, y);
    }
  }

  // The summed-area table of the reliable flags that Classify wrote.
  void CountReliable() {
    const int stride = width_ + 1;
    reliable_counts_.assign(static_cast<size_t>(stride) * (height_ + 1), 0);
    for (int y = 0; y < height_; ++y) {
      int32_t row = 0;
      for (int x = 0; x < width_; ++x) {
        row += reliable_[PixelIndex(ctx_, x, y)];
        reliable_counts_[(y + 1) * stride + x + 1] = reliable_counts_[y * stride + x + 1] + row;
      }
    }
    ctx_.state.reliable_counts = reliable_counts_.data();
  }

  int num_threads_;
  int width_ = 0, height_ = 0;
  std::vector<Plane> planes_;
  std::vector<float> costs_;
  std::vector<uint32_t> masks_;
  std::vector<uint8_t> reliable_;
  std::vector<int32_t> reliable_counts_;
  std::vector<int16_t> anchors_;
  std::vector<uint32_t> anchor_masks_;
  std::vector<uint8_t> num_anchors_;
  std::vector<Plane> anchor_planes_;
  std::vector<float> depth_;
  std::vector<SourceView> views_;
  std::vector<std::vector<float>> bilinear_quads_;
  PassContext ctx_;
};

class CpuBackend : public Backend {
 public:
  explicit CpuBackend(int num_threads) : num_threads_(num_threads) {
#ifdef _OPENMP
    if (num_threads_ <= 0) num_threads_ = omp_get_max_threads();
#else
    num_threads_ = 1;
#endif
  }
  std::string Name() const override { return "cpu"; }
  PassResult RunPass(const PassProblem& problem) override {
    CpuExecutor exec(problem, num_threads_);
    RunPassSchedule(&exec, problem.params, problem.random_init);
    return exec.TakeResult();
  }

 private:
  int num_threads_;
};

}  // namespace

std::unique_ptr<Backend> CreateCpuBackend(int num_threads) {
  return std::make_unique<CpuBackend>(num_threads);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
