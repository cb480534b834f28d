// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// What one PatchMatch pass over one reference image sees: the reference and
// source views at the current scale, the per-pixel state, and the parameters.
// Plain structs of pointers, so that the same struct describes device memory
// (CUDA backend) and host memory (CPU backend).
#pragma once

#include <cstdint>

#include "colmap/mvs/dvp/kernel/matching_cost.h"
#include "colmap/mvs/dvp/kernel/area_reliable_counts.h"
#include "colmap/mvs/dvp/kernel/pixel_math.h"

namespace colmap {
namespace mvs {
namespace dvp {

// Source views per problem: the view masks are 32-bit, one bit a view.
constexpr int kMaxSourceViews = 32;
// |S|: anchors per unreliable pixel, one per 45-degree sector.
constexpr int kNumAnchors = 8;
// The adaptive checkerboard's regions: one candidate each.
constexpr int kNumPropagationCandidates = 8;

struct SourceView {
  ImageView image;
  // The CPU backend's copy of `image` in the layout its PatchCost samples
  // with one load a sample and without clamping (MakeBilinearQuads);
  // data == nullptr: none (the CUDA backend).
  ImageView bilinear_quads;
  Intrinsics K;
  Rigid src_from_ref;
  Rigid ref_from_src;
  // The source's depth map at this scale (geometric passes and visibility
  // restoration), data == nullptr when there is none.
  ImageView depth;
};

// Structure-of-arrays state of every reference pixel.
struct PixelState {
  Plane* planes = nullptr;
  float* costs = nullptr;
  // Views with a positive view-selection weight at the last update.
  uint32_t* view_masks = nullptr;
  uint8_t* reliable = nullptr;
  // Summed-area table of `reliable`, (width + 1) x (height + 1) entries:
  // entry (x, y) counts the reliable pixels above and left of pixel (x, y).
  // It lets the anchor search skip windows without a reliable pixel;
  // nullptr: none, every window is scanned (the CUDA backend).
  const int32_t* reliable_counts = nullptr;
  // The same per homogeneous area, over tiles, for the anchor search of a
  // pixel that only its own area may anchor; no tables: none (CUDA).
  AreaReliableCounts area_reliable_counts;
  // kNumAnchors (x, y) pairs per pixel, and how many are set. int16, to
  // keep the update's memory traffic low: sides up to kMaxAnchorCoordinate.
  int16_t* anchors = nullptr;
  // The view masks of those anchors when they were found (S''_ij needs the
  // anchors' visibility; a snapshot keeps the red-black updates race-free).
  uint32_t* anchor_masks = nullptr;
  uint8_t* num_anchors = nullptr;
  // Plane fitted through the anchors' current 3D points (depth <= 0: none).
  Plane* anchor_planes = nullptr;
  // Homogeneous-area labels of the depth-edge aligned prior (-1: boundary),
  // nullptr when no prior is used.
  const float* labels = nullptr;
  // The plane of each pixel's homogeneous area in the aligned monocular
  // depth (depth <= 0: none), nullptr when the planar prior is off.
  const Plane* area_planes = nullptr;
  // 1 / the prior's coarse depth at this scale (<= 0: none), nullptr when
  // prior-depth patches are off.
  const float* prior_inverse_depth = nullptr;
};

// Policies for an anchor whose patch leaves a source image. The default is
// APD's, which scored clearly higher on the full-size GPU benchmark;
// skipping scored higher at 480 px, so the others stay selectable (numbers
// in benchmark/RESULTS.md; the README names the choice, "Where the paper
// is ambiguous").
enum AnchorOutsideSource : int {
  kAnchorOutsideMaxCost = 0,        // it costs kMaxCost, as any patch outside (APD)
  kAnchorOutsideSkipPerPlane = 1,   // left out of the mean for that hypothesis
  kAnchorOutsideSkipByCurrent = 2,  // left out of the view for all hypotheses of
                                    // the update, decided by the current plane
};

// The final filter's consistent-view minimum of the paper's code (APD-MVS),
// kept by the paper configuration (stereo/run_settings.h).
constexpr int kPaperFilterMinConsistentViews = 1;
// The final filter's cost limit of the paper's configuration (this
// project's value before the suite chose 1.5).
constexpr float kPaperFilterMaxCost = 0.8f;

// An angle option's radians, as a float: COLMAP's DegToRad (double). The
// defaults below and ResolveRunSettings both convert with it.
constexpr float RadiansFromDegrees(double deg) {
  return static_cast<float>(deg * 0.0174532925199432954743716805978692718032360839843750);
}

// The parameters of a pass. Their fields, defaults and options come from
// one table, kernel_params.inc; only the per-pass fields are declared here.
struct KernelParams {
  // Set per pass by the controller, not options.
  int pass_index = 0;  // distinct per pass, for the random streams
  int iteration = 0;   // iteration within the pass
  int color = 0;       // red-black checkerboard colour being updated
  bool geometric = false;

#define DVP_OPTION(type, name, default_value, min, max, unit, help) type name = default_value;
#define DVP_ANGLE(name, default_deg, min_deg, max_deg, help) \
  float name = RadiansFromDegrees(default_deg);
#define DVP_FIXED(type, name, value, help) type name = value;
#include "colmap/mvs/dvp/kernel/kernel_params.inc"
};

// The per-pass fields above: not parameters, and in no fingerprint (the
// schedule fixes them).
constexpr int kNumPerPassParams = 4;

// Calls visit(name, field) for each field of KernelParams but the per-pass
// ones, in the table's order; field(params) is the field's reference.
template <typename Visit>
void VisitKernelParams(Visit&& visit) {
#define DVP_KERNEL_FIELD(name) visit(#name, [](auto& params) -> auto& { return params.name; });
#define DVP_OPTION(type, name, default_value, min, max, unit, help) DVP_KERNEL_FIELD(name)
#define DVP_ANGLE(name, default_deg, min_deg, max_deg, help) DVP_KERNEL_FIELD(name)
#define DVP_FIXED(type, name, value, help) DVP_KERNEL_FIELD(name)
#include "colmap/mvs/dvp/kernel/kernel_params.inc"
#undef DVP_KERNEL_FIELD
}

struct PassContext {
  ImageView ref;
  Intrinsics K;
  const SourceView* views = nullptr;
  int num_views = 0;
  PixelState state;
  KernelParams params;
};

DVP_HD PixelOffset PixelIndex(const PassContext& ctx, int x, int y) {
  return RowMajorOffset(x, y, ctx.ref.width);
}

// Where pixel idx's anchors start in PixelState::anchors ((x, y) pairs) and
// in PixelState::anchor_masks.
DVP_HD PixelOffset AnchorCoordinatesOffset(PixelOffset idx) { return 2 * kNumAnchors * idx; }
DVP_HD PixelOffset AnchorMasksOffset(PixelOffset idx) { return kNumAnchors * idx; }

// Anchor positions are int16 (PixelState::anchors): a reference image's
// sides must not pass this.
constexpr int kMaxAnchorCoordinate = 32767;

// PatchCost of a patch in source view `view`: on its padded copy where the
// backend keeps one (the host; the GPU has none, and one inlined cost keeps
// its stack frame as it was).
DVP_HD float SourcePatchCost(const PatchSampling& sampling, const RefPatch& patch,
                             const SourceView& view, const Homography& H) {
#if DVP_STORE_REF_SAMPLES
  if (view.bilinear_quads.data != nullptr) {
    return PatchCost(sampling, patch, view.bilinear_quads, H, true);
  }
#endif
  return PatchCost(sampling, patch, view.image, H);
}

// Whether a pixel takes the deformable cost: unreliable, with enough
// anchors. The kernel decides by it and the progress line counts by it.
DVP_HD bool IsDeformable(const KernelParams& p, bool reliable, int num_anchors) {
  return p.use_anchors && !reliable && num_anchors >= p.min_anchors;
}

DVP_HD bool InImage(const PassContext& ctx, int x, int y) {
  return x >= 0 && y >= 0 && x < ctx.ref.width && y < ctx.ref.height;
}

DVP_HD float LabelAt(const PassContext& ctx, int x, int y) {
  return ctx.state.labels ? ctx.state.labels[PixelIndex(ctx, x, y)] : -1.0f;
}

// The labels that pixel (x, y)'s own patch is confined to, or nullptr.
DVP_HD const float* PatchLabels(const PassContext& ctx) {
  return ctx.params.area_aware_patches ? ctx.state.labels : nullptr;
}

// The coarse inverse depth that every patch keeps to, or nullptr.
DVP_HD const float* PatchPriorDepth(const PassContext& ctx) {
  return ctx.params.prior_depth_patches ? ctx.state.prior_inverse_depth : nullptr;
}

// Random streams: one per (pass, iteration, step kind).
enum class RngStream : uint32_t { kInit = 0, kUpdate = 1, kAnchors = 2 };
DVP_HD Rng PixelRng(const PassContext& ctx, int x, int y, RngStream stream) {
  const uint32_t s = (static_cast<uint32_t>(ctx.params.pass_index) * 64u +
                      static_cast<uint32_t>(ctx.params.iteration) * 4u +
                      static_cast<uint32_t>(stream)) * 2u + static_cast<uint32_t>(ctx.params.color);
  // The low 32 bits, as before offsets were 64-bit: the same draws.
  return Rng::ForPixel(ctx.params.seed, static_cast<uint32_t>(PixelIndex(ctx, x, y)), s);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
