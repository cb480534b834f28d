// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The interface between the controller and the two backends (CUDA, CPU):
// one PatchMatch pass over one reference image at one scale.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "colmap/mvs/dvp/kernel/cpu_isa.h"
#include "colmap/mvs/dvp/kernel/pass_context.h"

namespace colmap {
namespace mvs {
namespace dvp {

struct HostImage {
  int width = 0;
  int height = 0;
  std::vector<float> data;  // row-major; empty when absent
  bool Empty() const { return data.empty(); }
};

struct PassSource {
  const HostImage* image = nullptr;
  Intrinsics K;
  Rigid src_from_ref;
  Rigid ref_from_src;
  const HostImage* depth = nullptr;  // nullptr or empty: none
};

struct PassProblem {
  const HostImage* ref_image = nullptr;
  Intrinsics K;
  std::vector<PassSource> sources;
  const HostImage* labels = nullptr;  // nullptr or empty: no prior
  // Per pixel, its area's monocular plane (depth <= 0: none); nullptr or
  // empty: no planar prior from the monocular depth.
  const std::vector<Plane>* area_planes = nullptr;
  // 1 / the prior's coarse depth at the reference's size (<= 0: none), for
  // prior-depth patches; nullptr or empty: none.
  const HostImage* prior_inverse_depth = nullptr;
  // Initial planes (size width * height); ignored when random_init.
  const std::vector<Plane>* init_planes = nullptr;
  bool random_init = true;
  KernelParams params;
};

// Throws std::invalid_argument when a per-pixel input of the problem (the
// initial planes unless random_init, the area planes, the prior's inverse
// depth) does not have the reference image's size. Both backends check
// before they copy anything.
void CheckPassInputSizes(const PassProblem& problem);

struct PassResult {
  std::vector<Plane> planes;
  std::vector<float> costs;
  std::vector<float> filtered_depth;  // 0 = rejected by the final filter
  std::vector<uint8_t> reliable;
  std::vector<uint8_t> num_anchors;  // anchors kept (S' or S) per pixel
  std::vector<Plane> anchor_planes;  // depth <= 0: none
  // Device memory the pass's buffers took (0 on the CPU backend).
  size_t device_bytes = 0;
};

// What went wrong on a device, as the CUDA backend sorts its errors: the
// controller names the image and the fix by it. The CPU backend has none.
enum class DeviceFault {
  kOutOfMemory,  // an allocation failed: the problem is too large for the card
  kKernelFault,  // a kernel faulted (illegal address, ...): the context is lost
  kDeviceLost,   // the card is gone (ECC error, reset, unavailable)
};

class DeviceError : public std::runtime_error {
 public:
  DeviceError(DeviceFault fault, const std::string& what)
      : std::runtime_error(what), fault_(fault) {}
  DeviceFault fault() const { return fault_; }

 private:
  DeviceFault fault_;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string Name() const = 0;
  // One line for the log: the device, and on a GPU the memory that does not
  // depend on the problem (what the kernels' stack frames reserve).
  virtual std::string Describe() const { return Name(); }
  // Throws DeviceError for a fault of the device, std::exception otherwise.
  virtual PassResult RunPass(const PassProblem& problem) = 0;
};

// The tiles in which the CPU backend visits a step's pixels, a thread a
// tile, row by row inside one. Any order computes the same bits: a step
// writes only its own pixels and reads none that it writes. Tiles keep the
// source pixels that neighbouring pixels read, their patches' and their
// anchors', in cache: rows of a 768-pixel image did not.
struct CpuTiles {
  int width = 32;
  int height = 32;
};

// The CPU backend's loops for the widest instruction set this CPU has
// (DetectCpuIsa), or for `isa` (std::invalid_argument where it cannot run).
std::unique_ptr<Backend> CreateCpuBackend(int num_threads);
std::unique_ptr<Backend> CreateCpuBackend(int num_threads, CpuIsa isa,
                                          CpuTiles tiles = CpuTiles());

// Number of usable CUDA devices; 0 when built without CUDA or none present.
int NumCudaDevices();
// Throws std::runtime_error when CUDA is unavailable.
std::unique_ptr<Backend> CreateCudaBackend(int gpu_index);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
