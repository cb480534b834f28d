// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The CUDA backend: thin launchers of the shared per-pixel code, one thread a
// pixel. Device-only tuning belongs here, behind the shared core.
#include <cuda_runtime.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "colmap/mvs/dvp/kernel/anchor_blocks.h"
#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/kernel/device_memory.h"
#include "colmap/mvs/dvp/kernel/pass_schedule.h"
#include "colmap/mvs/dvp/kernel/pixel_update.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Kernels take these by value, and a kernel argument is copied to the device
// byte for byte: one with a non-trivial member (COLMAP 3.10's GpuMat holds a
// shared_ptr) is undefined behaviour, which upstream blamed for empty maps on
// Blackwell cards (COLMAP #4161).
static_assert(std::is_trivially_copyable<PassContext>::value,
              "PassContext is a kernel argument: keep it trivially copyable");
static_assert(std::is_trivially_copyable<SourceView>::value,
              "SourceView is copied to the device: keep it trivially copyable");

// The errors that say what became of the device, by what the controller
// advises for them; other errors (an invalid argument: a bug) are plain.
bool IsKernelFault(cudaError_t err) {
  switch (err) {
    case cudaErrorIllegalAddress:
    case cudaErrorMisalignedAddress:
    case cudaErrorIllegalInstruction:
    case cudaErrorInvalidPc:
    case cudaErrorHardwareStackError:
    case cudaErrorAssert:
    case cudaErrorLaunchFailure:
    case cudaErrorLaunchTimeout:
      return true;
    default:
      return false;
  }
}

bool IsDeviceLost(cudaError_t err) {
  switch (err) {
    case cudaErrorECCUncorrectable:
    case cudaErrorDevicesUnavailable:
    case cudaErrorNoDevice:
    case cudaErrorDeviceUninitialized:
    case cudaErrorContextIsDestroyed:
    case cudaErrorSystemNotReady:
    case cudaErrorUnknown:
      return true;
    default:
      return false;
  }
}

void Check(cudaError_t err, const char* what) {
  if (err == cudaSuccess) return;
  std::ostringstream msg;
  msg << "CUDA error in " << what << ": " << cudaGetErrorString(err) << " ("
      << cudaGetErrorName(err) << ")";
  if (err == cudaErrorMemoryAllocation) throw DeviceError(DeviceFault::kOutOfMemory, msg.str());
  if (IsKernelFault(err)) throw DeviceError(DeviceFault::kKernelFault, msg.str());
  if (IsDeviceLost(err)) throw DeviceError(DeviceFault::kDeviceLost, msg.str());
  throw std::runtime_error(msg.str());
}

template <class T>
class DeviceBuffer {
 public:
  DeviceBuffer() = default;
  explicit DeviceBuffer(size_t n) { Allocate(n); }
  ~DeviceBuffer() {
    if (ptr_ != nullptr) cudaFree(ptr_);
  }
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;
  void Allocate(size_t n) {
    size_ = n;
    Check(cudaMalloc(&ptr_, sizeof(T) * (n > 0 ? n : 1)), "cudaMalloc");
  }
  void Upload(const T* host, size_t n) {
    Check(cudaMemcpy(ptr_, host, sizeof(T) * n, cudaMemcpyHostToDevice), "upload");
  }
  void Download(T* host, size_t n) const {
    Check(cudaMemcpy(host, ptr_, sizeof(T) * n, cudaMemcpyDeviceToHost), "download");
  }
  void Fill(const T& value) {
    std::vector<T> host(size_, value);
    Upload(host.data(), size_);
  }
  T* get() const { return ptr_; }
  size_t bytes() const { return ptr_ == nullptr ? 0 : sizeof(T) * (size_ > 0 ? size_ : 1); }

 private:
  T* ptr_ = nullptr;
  size_t size_ = 0;
};

constexpr int kBlockX = 16;
constexpr int kBlockY = 8;

__global__ void InitKernel(PassContext ctx, bool random_init) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x;
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x < ctx.ref.width && y < ctx.ref.height) InitPixel(ctx, x, y, random_init);
}

__global__ void ClassifyKernel(PassContext ctx) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x;
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x < ctx.ref.width && y < ctx.ref.height) {
    ctx.state.reliable[PixelIndex(ctx, x, y)] = ClassifyReliable(ctx, x, y) ? 1 : 0;
  }
}

__global__ void AnchorKernel(PassContext ctx) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x;
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x < ctx.ref.width && y < ctx.ref.height) SearchAnchorsStep(ctx, x, y);
}

__global__ void ShareAnchorsKernel(PassContext ctx) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x;
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x < ctx.ref.width && y < ctx.ref.height) ShareAnchorsStep(ctx, x, y);
}

// Threads cover one checkerboard colour: thread column i of row y is pixel
// x = 2 i + ((y + colour) mod 2).
__global__ void UpdateKernel(PassContext ctx) {
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  const int x = 2 * (blockIdx.x * blockDim.x + threadIdx.x) + ((y + ctx.params.color) & 1);
  if (x < ctx.ref.width && y < ctx.ref.height) UpdatePixel(ctx, x, y);
}

__global__ void FilterKernel(PassContext ctx, float* depth) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x;
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x < ctx.ref.width && y < ctx.ref.height) {
    depth[PixelIndex(ctx, x, y)] = FilteredDepth(ctx, x, y);
  }
}

class CudaExecutor {
 public:
  explicit CudaExecutor(const PassProblem& problem) {
    CheckPassInputSizes(problem);
    size_t free_bytes = 0, total_bytes = 0;
    Check(cudaMemGetInfo(&free_bytes, &total_bytes), "cudaMemGetInfo");
    CheckPassFits(PassDeviceBytes(problem), free_bytes);
    const HostImage& ref = *problem.ref_image;
    width_ = ref.width;
    height_ = ref.height;
    const size_t n = static_cast<size_t>(width_) * height_;
    ref_.Allocate(n);
    ref_.Upload(ref.data.data(), n);
    AllocateState(problem, n);
    UploadPriors(problem, n);
    UploadSources(problem.sources);
    ctx_.ref = ImageView{ref_.get(), width_, height_};
    ctx_.K = problem.K;
    BindState();
  }

  void Init(const KernelParams& params, bool random_init) {
    ctx_.params = params;
    InitKernel<<<Grid(width_), Block()>>>(ctx_, random_init);
    Sync("init");
  }
  void Classify(const KernelParams& params) {
    ctx_.params = params;
    ClassifyKernel<<<Grid(width_), Block()>>>(ctx_);
    Sync("classify");
  }
  void SearchAnchors(const KernelParams& params) {
    ctx_.params = params;
    AnchorKernel<<<Grid(width_), Block()>>>(ctx_);
    Sync("anchor search");
  }
  void ShareAnchors(const KernelParams& params) {
    ctx_.params = params;
    ShareAnchorsKernel<<<Grid(width_), Block()>>>(ctx_);
    Sync("anchor sharing");
  }
  void Update(const KernelParams& params) {
    ctx_.params = params;
    UpdateKernel<<<Grid((width_ + 1) / 2), Block()>>>(ctx_);
    Sync("update");
  }
  void Filter(const KernelParams& params) {
    ctx_.params = params;
    FilterKernel<<<Grid(width_), Block()>>>(ctx_, depth_.get());
    Sync("filter");
  }

  PassResult TakeResult() {
    PassResult result;
    result.planes = DownloadAll(planes_);
    result.costs = DownloadAll(costs_);
    result.filtered_depth = DownloadAll(depth_);
    result.reliable = DownloadAll(reliable_);
    result.num_anchors = DownloadAll(num_anchors_);
    result.anchor_planes = DownloadAll(anchor_planes_);
    result.device_bytes = DeviceBytes();
    return result;
  }

  size_t DeviceBytes() const {
    size_t bytes = ref_.bytes() + planes_.bytes() + costs_.bytes() + masks_.bytes() +
                   reliable_.bytes() + anchors_.bytes() + anchor_masks_.bytes() +
                   num_anchors_.bytes() + anchor_planes_.bytes() + depth_.bytes() +
                   labels_.bytes() + area_planes_.bytes() + prior_inverse_depth_.bytes() +
                   views_.bytes();
    for (const auto& b : src_images_) bytes += b ? b->bytes() : 0;
    for (const auto& b : src_depths_) bytes += b ? b->bytes() : 0;
    return bytes;
  }

  // One value per pixel of the reference image, copied to the host.
  template <class T>
  std::vector<T> DownloadAll(const DeviceBuffer<T>& buffer) const {
    const size_t n = static_cast<size_t>(width_) * height_;
    std::vector<T> host(n);
    buffer.Download(host.data(), n);
    return host;
  }

 private:
  // The per-pixel state at its start: the initial planes (unless random),
  // no view, anchor or anchor plane yet, every pixel reliable.
  void AllocateState(const PassProblem& problem, size_t n) {
    planes_.Allocate(n);
    if (!problem.random_init && problem.init_planes != nullptr) {
      planes_.Upload(problem.init_planes->data(), n);
    } else {
      planes_.Fill(Plane());
    }
    costs_.Allocate(n);
    masks_.Allocate(n);
    masks_.Fill(0u);
    reliable_.Allocate(n);
    reliable_.Fill(1);
    anchors_.Allocate(n * 2 * kNumAnchors);
    anchor_masks_.Allocate(n * kNumAnchors);
    num_anchors_.Allocate(n);
    num_anchors_.Fill(0);
    anchor_planes_.Allocate(n);
    Plane none;
    none.depth = -1;
    anchor_planes_.Fill(none);
    depth_.Allocate(n);
  }

  // The prior's maps the problem has: labels, area planes, inverse depth.
  void UploadPriors(const PassProblem& problem, size_t n) {
    if (problem.labels != nullptr && !problem.labels->Empty()) {
      labels_.Allocate(n);
      labels_.Upload(problem.labels->data.data(), n);
      ctx_.state.labels = labels_.get();
    }
    if (problem.area_planes != nullptr && !problem.area_planes->empty()) {
      area_planes_.Allocate(n);
      area_planes_.Upload(problem.area_planes->data(), n);
      ctx_.state.area_planes = area_planes_.get();
    }
    if (problem.prior_inverse_depth != nullptr && !problem.prior_inverse_depth->Empty()) {
      prior_inverse_depth_.Allocate(n);
      prior_inverse_depth_.Upload(problem.prior_inverse_depth->data.data(), n);
      ctx_.state.prior_inverse_depth = prior_inverse_depth_.get();
    }
  }

  // The sources' images and depths on the device, and their views.
  void UploadSources(const std::vector<PassSource>& sources) {
    const size_t num_views = sources.size();
    src_images_.resize(num_views);
    src_depths_.resize(num_views);
    std::vector<SourceView> views(num_views);
    for (size_t j = 0; j < num_views; ++j) {
      const PassSource& s = sources[j];
      const size_t ns = static_cast<size_t>(s.image->width) * s.image->height;
      src_images_[j] = std::make_unique<DeviceBuffer<float>>(ns);
      src_images_[j]->Upload(s.image->data.data(), ns);
      SourceView& v = views[j];
      v.image = ImageView{src_images_[j]->get(), s.image->width, s.image->height};
      v.K = s.K;
      v.src_from_ref = s.src_from_ref;
      v.ref_from_src = s.ref_from_src;
      if (s.depth != nullptr && !s.depth->Empty()) {
        const size_t nd = static_cast<size_t>(s.depth->width) * s.depth->height;
        src_depths_[j] = std::make_unique<DeviceBuffer<float>>(nd);
        src_depths_[j]->Upload(s.depth->data.data(), nd);
        v.depth = ImageView{src_depths_[j]->get(), s.depth->width, s.depth->height};
      }
    }
    views_.Allocate(num_views);
    views_.Upload(views.data(), num_views);
    ctx_.views = views_.get();
    ctx_.num_views = static_cast<int>(num_views);
  }

  void BindState() {
    ctx_.state.planes = planes_.get();
    ctx_.state.costs = costs_.get();
    ctx_.state.view_masks = masks_.get();
    ctx_.state.reliable = reliable_.get();
    ctx_.state.anchors = anchors_.get();
    ctx_.state.anchor_masks = anchor_masks_.get();
    ctx_.state.num_anchors = num_anchors_.get();
    ctx_.state.anchor_planes = anchor_planes_.get();
  }

  dim3 Block() const { return dim3(kBlockX, kBlockY); }
  dim3 Grid(int columns) const {
    return dim3((columns + kBlockX - 1) / kBlockX, (height_ + kBlockY - 1) / kBlockY);
  }
  void Sync(const char* what) {
    Check(cudaGetLastError(), what);
    // Each worker thread has its own default stream (--default-stream
    // per-thread), so two workers on one GPU (gpu_index 0,0) overlap and
    // only wait for their own work.
    Check(cudaStreamSynchronize(cudaStreamPerThread), what);
  }

  int width_ = 0, height_ = 0;
  DeviceBuffer<float> ref_;
  DeviceBuffer<Plane> planes_;
  DeviceBuffer<float> costs_;
  DeviceBuffer<uint32_t> masks_;
  DeviceBuffer<uint8_t> reliable_;
  DeviceBuffer<int16_t> anchors_;
  DeviceBuffer<uint32_t> anchor_masks_;
  DeviceBuffer<uint8_t> num_anchors_;
  DeviceBuffer<Plane> anchor_planes_;
  DeviceBuffer<float> depth_;
  DeviceBuffer<float> labels_;
  DeviceBuffer<Plane> area_planes_;
  DeviceBuffer<float> prior_inverse_depth_;
  DeviceBuffer<SourceView> views_;
  std::vector<std::unique_ptr<DeviceBuffer<float>>> src_images_;
  std::vector<std::unique_ptr<DeviceBuffer<float>>> src_depths_;
  PassContext ctx_;
};

class CudaBackend : public Backend {
 public:
  explicit CudaBackend(int gpu_index) : gpu_index_(gpu_index) {
    Check(cudaSetDevice(gpu_index_), "cudaSetDevice");
  }
  std::string Name() const override { return "cuda:" + std::to_string(gpu_index_); }
  std::string Describe() const override;
  PassResult RunPass(const PassProblem& problem) override {
    Check(cudaSetDevice(gpu_index_), "cudaSetDevice");
    // A DeviceError goes to the controller, which names the image and the fix.
    CudaExecutor exec(problem);
    RunPassSchedule(&exec, problem.params, problem.random_init);
    return exec.TakeResult();
  }

 private:
  int gpu_index_;
};

// The GPU reserves local memory for the largest stack frame of any kernel
// launched, times every thread the device could hold resident, and keeps
// it while the process lives: memory that does not shrink with the image.
std::string CudaBackend::Describe() const {
  cudaDeviceProp prop;
  Check(cudaGetDeviceProperties(&prop, gpu_index_), "cudaGetDeviceProperties");
  size_t frame = 0;
  for (const void* kernel : {reinterpret_cast<const void*>(&InitKernel),
                             reinterpret_cast<const void*>(&ClassifyKernel),
                             reinterpret_cast<const void*>(&AnchorKernel),
                             reinterpret_cast<const void*>(&UpdateKernel),
                             reinterpret_cast<const void*>(&FilterKernel)}) {
    cudaFuncAttributes attr;
    Check(cudaFuncGetAttributes(&attr, kernel), "cudaFuncGetAttributes");
    frame = std::max(frame, attr.localSizeBytes);
  }
  const size_t threads =
      static_cast<size_t>(prop.multiProcessorCount) * prop.maxThreadsPerMultiProcessor;
  std::ostringstream out;
  out << Name() << " (" << prop.name << "): largest kernel stack frame " << frame
      << " bytes, " << (frame * threads) / (1024 * 1024) << " MiB of local memory for "
      << threads << " resident threads";
  return out.str();
}

}  // namespace

int NumCudaDevices() {
  int count = 0;
  if (cudaGetDeviceCount(&count) != cudaSuccess) {
    cudaGetLastError();  // clear the sticky "no device" error
    return 0;
  }
  return count;
}

std::unique_ptr<Backend> CreateCudaBackend(int gpu_index) {
  const int count = NumCudaDevices();
  if (count == 0) {
    throw std::runtime_error(
        "No CUDA device found. Use --DvpPatchMatchStereo.backend cpu to run on the CPU.");
  }
  if (gpu_index < 0 || gpu_index >= count) {
    throw std::runtime_error("GPU index " + std::to_string(gpu_index) + " is not present: " +
                             std::to_string(count) + " CUDA device(s) found.");
  }
  return std::make_unique<CudaBackend>(gpu_index);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
