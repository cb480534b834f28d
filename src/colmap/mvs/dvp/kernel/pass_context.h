// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// What one PatchMatch pass over one reference image sees: the reference and
// source views at the current scale, the per-pixel state, and the parameters.
// Plain structs of pointers, so that the same struct describes device memory
// (CUDA backend) and host memory (CPU backend).
#pragma once

#include <cstdint>

#include "colmap/mvs/dvp/kernel/matching_cost.h"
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
  // The CPU backend's copy of `image` in the padded layout that its
  // PatchCost samples without clamping (GatherBilinearPixels); data ==
  // nullptr: none (the CUDA backend).
  ImageView padded_image;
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
// in the README, "Where the paper is ambiguous" and the ablation tables).
enum AnchorOutsideSource : int {
  kAnchorOutsideMaxCost = 0,        // it costs kMaxCost, as any patch outside (APD)
  kAnchorOutsideSkipPerPlane = 1,   // left out of the mean for that hypothesis
  kAnchorOutsideSkipByCurrent = 2,  // left out of the view for all hypotheses of
                                    // the update, decided by the current plane
};

// The refinement's normal perturbation at iteration 0, in the degrees of
// the option normal_perturbation_deg (DvpPatchMatchOptions converts it).
constexpr float kNormalPerturbationDeg = 15.0f;
// The planar prior's normal tolerance, likewise (planar_prior_normal_sigma_deg).
constexpr float kPlanarPriorNormalSigmaDeg = 15.0f;
// The final filter's consistent-view minimum of the paper's code (APD-MVS),
// kept by DvpPatchMatchOptions::paper_configuration.
constexpr int kPaperFilterMinConsistentViews = 1;
// The final filter's cost limit of the paper's configuration (this
// project's value before the suite chose 1.5).
constexpr float kPaperFilterMaxCost = 0.8f;

// Every parameter of a pass and its default, the single home of both: the
// command's --DvpPatchMatchStereo.<name> options bind to these fields
// (names in brackets where the option's name differs).
struct KernelParams {
  // Set per pass by the controller, not options.
  int pass_index = 0;  // distinct per pass, for the random streams
  int iteration = 0;   // iteration within the pass
  int color = 0;       // red-black checkerboard colour being updated
  bool geometric = false;

  uint32_t seed = 0;
  int num_iterations = 3;  // per pass

  // Depth range; <= 0: from the sparse points, as COLMAP computes it (the
  // controller fills in the range per problem).
  float depth_min = -1.0f;
  float depth_max = -1.0f;
  // Widen that range to hold the prior's coarse depth (ours,
  // stereo/depth_range.h says why); the controller applies it.
  bool depth_range_from_prior = true;

  // Matching cost: 1 - bilateral-weighted NCC on 11x11 patches; regular
  // pixels sample every other row and column.
  int patch_radius = 5;  // [window_radius]
  int patch_step = 2;    // [window_step]
  float sigma_color = 0.2f;
  float sigma_spatial = 5.0f;

  // Deformable PatchMatch.
  bool use_anchors = true;
  bool edge_aligned_anchors = true;  // S' = anchors inside p's homogeneous area
  int centre_patch_step = 5;         // paper: centre B_p sampled every 5 px
  int anchor_patch_step = 2;         // paper: anchor B_s sampled every 2 px
  float lambda = 0.25f;
  int min_anchors = 4;
  // px at the current scale; <= 0: half the long side (the controller
  // fills it in per scale).
  int anchor_max_radius = -1;
  // What an anchor patch costs in a view where the plane warps it out of
  // the source image (the paper does not say): see AnchorOutsideSource.
  int anchor_outside_source = 0;
  int anchor_tries = 4;
  // A sector with no reliable pixel of p's own area takes the nearest
  // reliable pixel of any area (ours; the paper drops it). Off: with the
  // planar prior on, the suite scored higher without it (benchmark/
  // RESULTS.md), and it hands a plain background's pixels anchors on the
  // foreground beside it (occlusion_edge_test.cc).
  bool anchor_area_fallback = false;
  // A pixel's own patch ignores samples of other homogeneous areas (ours:
  // the depth-edge prior applied to the patch as well as to the anchors).
  bool area_aware_patches = false;
  // A pixel's own patch ignores samples that the prior's coarse depth puts
  // off its surface: more than prior_patch_tolerance (relative inverse
  // depth) from its coarse inverse depth extended by the gentler one-sided
  // slope; and a pixel of no area takes only anchors on that surface (ours,
  // kernel/prior_surface.h). Against foreground fattening where the labels
  // cannot help: they leave the pixels along a depth edge without an area.
  bool prior_depth_patches = false;
  float prior_patch_tolerance = 0.1f;

  // Planar prior (ours, after ACMP): an unreliable pixel's hypotheses pay
  // planar_prior_weight * (1 - exp(-e^2 / 2)) for their distance e from the
  // prior plane (relative depth over depth_sigma, normal angle over
  // normal_sigma), the prior plane being the anchor plane (reliable pixels
  // of p's area) or else the area's plane in the aligned monocular depth,
  // which is also tried as a hypothesis. 0 turns it off; the default is
  // the suite's choice (benchmark/RESULTS.md).
  float planar_prior_weight = 0.2f;
  float planar_prior_depth_sigma = 0.02f;
  float planar_prior_normal_sigma = kPlanarPriorNormalSigmaDeg * (kPi / 180.0f);  // radians

  // Reliability (APD-style cost-curve test).
  int reliability_samples = 21;   // depth samples of the sweep
  float reliability_range = 30;   // +- pixels along the epipolar line
  float reliable_max_cost = 0.5f;
  float reliable_margin = 0.1f;

  // View selection (ACMMP-style).
  float good_cost_base = 0.8f;
  float bad_cost = 1.2f;

  // Refinement.
  float depth_perturbation = 0.02f;  // relative; epipolar intervals replace it
  // Radians at iteration 0 [normal_perturbation_deg, in degrees].
  float normal_perturbation = kNormalPerturbationDeg * (kPi / 180.0f);

  // Cross-view prior: visibility restoration by round-trip reprojection
  // (epsilon px) and per-view anchor sets S''_ij.
  bool visibility_restoration = true;
  bool visibility_aware_anchors = true;
  float restoration_max_error = 2.0f;  // epsilon

  // Geometry-driven propagation and refinement.
  bool normal_aggregation_propagation = true;
  bool normal_aggregation_refinement = true;
  bool epipolar_depth_intervals = true;
  float interval_alpha = 1.0f;
  float interval_beta = 4.0f;
  int interval_mu = 3;

  // Geometric consistency: cost + geom_weight * min(error, geom_max_error).
  float geom_weight = 0.2f;     // [geom_consistency_regularizer]
  float geom_max_error = 3.0f;  // [geom_consistency_max_cost]

  // Final filter.
  // The cost includes the geometric term, and a textureless pixel's NCC is
  // noise, so 0.8 dropped right depth that the consistency check keeps;
  // 1.5 scored higher on all ten scenes of the CPU suite (benchmark/
  // RESULTS.md, 17 December, second session).
  float filter_max_cost = 1.5f;
  float filter_max_reproj_error = 1.0f;  // [filter_geom_consistency_max_error]
  float filter_max_rel_depth_diff = 0.01f;
  int filter_min_consistent_views = kPaperFilterMinConsistentViews;   // [filter_min_num_consistent]
};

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
  if (view.padded_image.data != nullptr) {
    return PatchCost(sampling, patch, view.padded_image, H, true);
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
