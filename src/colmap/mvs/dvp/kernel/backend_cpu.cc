// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The CPU backend: the pass schedule as OpenMP loops over the shared
// per-pixel code. It is the fallback for machines without CUDA and the
// reference the CUDA backend is compared with.
#include <algorithm>
#include <stdexcept>

#include "colmap/mvs/dvp/kernel/anchor_blocks.h"
#include "colmap/mvs/dvp/kernel/area_count_tables.h"
#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/kernel/cpu_isa.h"
#include "colmap/mvs/dvp/kernel/pass_schedule.h"
#include "colmap/mvs/dvp/kernel/pixel_update.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define DVP_CPU_HAS_AVX2_LOOPS 1
#endif

// One step of a pass on a span of a row of pixels.
enum class PixelStep { kInit, kClassify, kSearchAnchors, kShareAnchors, kUpdate, kFilter };

struct RowStep {
  PixelStep step = PixelStep::kInit;
  const PassContext* ctx = nullptr;
  bool random_init = false;   // kInit
  uint8_t* reliable = nullptr;  // kClassify writes it
  float* depth = nullptr;       // kFilter writes it
};

// The per-pixel code of a step over the pixels [x0, x1) of row y (kUpdate:
// its checkerboard colour only, the pixels whose x + y has the colour's
// parity). Inlined into the two compiled copies below.
__attribute__((always_inline)) inline void RunStepOnRow(const RowStep& s, int y, int x0,
                                                        int x1) {
  const PassContext& ctx = *s.ctx;
  switch (s.step) {
    case PixelStep::kInit:
      for (int x = x0; x < x1; ++x) InitPixel(ctx, x, y, s.random_init);
      break;
    case PixelStep::kClassify:
      // Classification reads planes and masks only, never the flags it writes.
      for (int x = x0; x < x1; ++x) {
        s.reliable[PixelIndex(ctx, x, y)] = ClassifyReliable(ctx, x, y) ? 1 : 0;
      }
      break;
    case PixelStep::kSearchAnchors:
      for (int x = x0; x < x1; ++x) SearchAnchorsStep(ctx, x, y);
      break;
    case PixelStep::kShareAnchors:
      for (int x = x0; x < x1; ++x) ShareAnchorsStep(ctx, x, y);
      break;
    case PixelStep::kUpdate:
      for (int x = x0 + ((x0 + y + ctx.params.color) & 1); x < x1; x += 2) {
        UpdatePixel(ctx, x, y);
      }
      break;
    case PixelStep::kFilter:
      for (int x = x0; x < x1; ++x) s.depth[PixelIndex(ctx, x, y)] = FilteredDepth(ctx, x, y);
      break;
  }
}

// The compiled copies: `flatten` inlines the whole shared per-pixel code
// into each, so the AVX2 copy holds its own AVX2 build of every function
// it calls. The functions' out-of-line copies stay baseline, so no AVX2
// instruction is reachable from the baseline copy.
using RowFunction = void (*)(const RowStep&, int, int, int);

__attribute__((flatten)) void RunStepOnRowBaseline(const RowStep& s, int y, int x0, int x1) {
  RunStepOnRow(s, y, x0, x1);
}

#if DVP_CPU_HAS_AVX2_LOOPS
__attribute__((target("avx2"), flatten)) void RunStepOnRowAvx2(const RowStep& s, int y, int x0,
                                                              int x1) {
  RunStepOnRow(s, y, x0, x1);
}
#endif

RowFunction RowFunctionFor(CpuIsa isa) {
  if (!CpuIsaSupported(isa)) {
    throw std::invalid_argument("the CPU backend's " + CpuIsaName(isa) +
                                " loops cannot run on this CPU or were not built");
  }
#if DVP_CPU_HAS_AVX2_LOOPS
  if (isa == CpuIsa::kAvx2) return RunStepOnRowAvx2;
#endif
  return RunStepOnRowBaseline;
}

// The areas' reliable counts take at most this many int32 entries a pixel
// (AreaCountTables picks coarser tiles where more areas would need more).
constexpr int64_t kAreaCountEntriesPerPixel = 2;

class CpuExecutor {
 public:
  CpuExecutor(const PassProblem& problem, int num_threads, CpuTiles tiles, RowFunction run_row)
      : num_threads_(num_threads), tiles_(tiles), run_row_(run_row) {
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
      area_counts_.Layout(ctx_.state.labels, width_, height_,
                          kAreaCountEntriesPerPixel * static_cast<int64_t>(width_) * height_);
    }
    if (problem.area_planes != nullptr && !problem.area_planes->empty()) {
      ctx_.state.area_planes = problem.area_planes->data();
    }
    if (problem.prior_inverse_depth != nullptr && !problem.prior_inverse_depth->Empty()) {
      ctx_.state.prior_inverse_depth = problem.prior_inverse_depth->data.data();
    }
  }

  void Init(const KernelParams& params, bool random_init) {
    RowStep s = Step(params, PixelStep::kInit);
    s.random_init = random_init;
    ForAllPixels(s);
  }
  void Classify(const KernelParams& params) {
    RowStep s = Step(params, PixelStep::kClassify);
    s.reliable = reliable_.data();
    ForAllPixels(s);
  }
  void SearchAnchors(const KernelParams& params) {
    RowStep s = Step(params, PixelStep::kSearchAnchors);
    CountReliable();
    ForAllPixels(s);
  }
  // After SearchAnchors, whose reliable counts it keeps.
  void ShareAnchors(const KernelParams& params) {
    ForAllPixels(Step(params, PixelStep::kShareAnchors));
  }
  void Update(const KernelParams& params) { ForAllPixels(Step(params, PixelStep::kUpdate)); }
  void Filter(const KernelParams& params) {
    RowStep s = Step(params, PixelStep::kFilter);
    s.depth = depth_.data();
    ForAllPixels(s);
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

  RowStep Step(const KernelParams& params, PixelStep step) {
    ctx_.params = params;
    RowStep s;
    s.step = step;
    s.ctx = &ctx_;
    return s;
  }

  void ForAllPixels(const RowStep& s) {
    // A tile larger than the image is the image (and no sum below overflows).
    const int tile_w = std::min(tiles_.width, width_), tile_h = std::min(tiles_.height, height_);
    const int tiles_x = (width_ + tile_w - 1) / tile_w;
    const int tiles_y = (height_ + tile_h - 1) / tile_h;
#pragma omp parallel for schedule(dynamic, 1) num_threads(num_threads_)
    for (int t = 0; t < tiles_x * tiles_y; ++t) {
      const int x0 = (t % tiles_x) * tile_w, y0 = (t / tiles_x) * tile_h;
      const int x1 = std::min(width_, x0 + tile_w);
      const int y1 = std::min(height_, y0 + tile_h);
      for (int y = y0; y < y1; ++y) run_row_(s, y, x0, x1);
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
    area_counts_.Count(reliable_.data());
    ctx_.state.area_reliable_counts = area_counts_.View();
  }

  int num_threads_;
  CpuTiles tiles_;
  RowFunction run_row_;
  int width_ = 0, height_ = 0;
  std::vector<Plane> planes_;
  std::vector<float> costs_;
  std::vector<uint32_t> masks_;
  std::vector<uint8_t> reliable_;
  std::vector<int32_t> reliable_counts_;
  AreaCountTables area_counts_;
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
  // Refuses an ISA this CPU lacks here, not at the first pass.
  CpuBackend(int num_threads, CpuIsa isa, CpuTiles tiles)
      : num_threads_(num_threads), isa_(isa), tiles_(tiles), run_row_(RowFunctionFor(isa)) {
    if (tiles_.width < 1 || tiles_.height < 1) {
      throw std::invalid_argument("the CPU backend's tiles need at least one pixel a side");
    }
#ifdef _OPENMP
    if (num_threads_ <= 0) num_threads_ = omp_get_max_threads();
#else
    num_threads_ = 1;
#endif
  }
  std::string Name() const override { return "cpu"; }
  std::string Describe() const override {
    return "cpu (" + CpuIsaName(isa_) + ", " + std::to_string(num_threads_) + " threads)";
  }
  PassResult RunPass(const PassProblem& problem) override {
    CpuExecutor exec(problem, num_threads_, tiles_, run_row_);
    RunPassSchedule(&exec, problem.params, problem.random_init);
    return exec.TakeResult();
  }

 private:
  int num_threads_;
  CpuIsa isa_;
  CpuTiles tiles_;
  RowFunction run_row_;
};

}  // namespace

bool CpuIsaSupported(CpuIsa isa) {
  switch (isa) {
    case CpuIsa::kBaseline:
      return true;
    case CpuIsa::kAvx2:
#if DVP_CPU_HAS_AVX2_LOOPS
      // libgcc also checks that the OS saves the AVX registers (XGETBV).
      return __builtin_cpu_supports("avx2");
#else
      return false;
#endif
  }
  return false;
}

CpuIsa DetectCpuIsa() {
  return CpuIsaSupported(CpuIsa::kAvx2) ? CpuIsa::kAvx2 : CpuIsa::kBaseline;
}

std::string CpuIsaName(CpuIsa isa) { return isa == CpuIsa::kAvx2 ? "AVX2" : "baseline"; }

std::unique_ptr<Backend> CreateCpuBackend(int num_threads, CpuIsa isa, CpuTiles tiles) {
  return std::make_unique<CpuBackend>(num_threads, isa, tiles);
}

std::unique_ptr<Backend> CreateCpuBackend(int num_threads) {
  return CreateCpuBackend(num_threads, DetectCpuIsa());
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
