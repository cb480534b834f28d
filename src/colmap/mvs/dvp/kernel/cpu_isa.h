// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The instruction sets the CPU backend's per-pixel loops are compiled for.
// The build stays portable (x86-64 baseline, SSE2); a second copy of the
// loops for AVX2 is chosen at run time where the CPU has it. Both copies
// compute bit-identical results: AVX2 widens the vectors, and without FMA
// (not enabled) nothing is contracted, so every float operation is the
// baseline's (`CpuBackend.IsaDoesNotChangeABit`).
#pragma once

#include <string>

namespace colmap {
namespace mvs {
namespace dvp {

enum class CpuIsa {
  kBaseline,  // x86-64 (SSE2), or whatever the target's default is
  kAvx2,      // x86-64 with AVX2: 8-wide vectors
};

// The widest instruction set this build and this CPU both support.
CpuIsa DetectCpuIsa();
// Whether this build and this CPU can run the loops compiled for `isa`.
bool CpuIsaSupported(CpuIsa isa);
std::string CpuIsaName(CpuIsa isa);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
