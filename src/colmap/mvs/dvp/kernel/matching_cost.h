// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The photometric matching cost: 1 - NCC with bilateral-weighted covariance
// (as in COLMAP), over a patch of the reference image warped into a source
// image by the plane-induced homography.
//
// The reference side of a patch (its mean, variance and weight sum) does not
// depend on the hypothesis or the view, so it is computed once per pixel
// update into a RefPatch and reused for every hypothesis and source view.
// On a GPU the samples themselves are not stored: PatchCost re-reads them
// from the reference image and recomputes their bilateral weights. A GPU
// reserves a kernel's whole stack frame for every thread it could hold
// resident, and nine stored 36-sample patches per pixel made up 2.9 KB of a
// 5 KB frame (1.4 GB reserved on an H100); the re-reads hit the cache that
// the neighbouring threads' patches share. A CPU thread has one frame, so
// the host stores them (RefSamples): the recomputation, an expf and three
// branches per sample, was a third of the CPU backend's instructions, and
// it is paid for every hypothesis in every view. Both paths compute the
// same weights and sum them in the same order, so their costs are equal.
#pragma once

#include <cstdint>
#include <vector>

#if !defined(__CUDACC__) && defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif

#include "colmap/mvs/dvp/kernel/pixel_math.h"
#include "colmap/mvs/dvp/kernel/prior_surface.h"

namespace colmap {
namespace mvs {
namespace dvp {

// Largest number of samples of one patch (n1 x n1 <= this).
constexpr int kMaxPatchSamples = 36;
constexpr float kMaxCost = 2.0f;
// Below this weighted variance a patch carries no texture: its NCC is noise.
constexpr float kMinVariance = 1e-5f;

// What every patch of one pixel update shares: the image the samples are
// read from, the bilateral weights' constants, and the homogeneous-area
// labels (nullptr: none). Kept once per pixel, not once per patch: a
// deformable pixel holds nine patches in the update kernel's stack frame.
struct PatchSampling {
  ImageView ref;
  float inv_2sc2 = 0, inv_2ss2 = 0;
  const float* labels = nullptr;
  // Prior-depth patches: the surface of the pixel being updated, which its
  // own patch keeps to (prior.w == nullptr: off).
  PriorSurface prior;
};

DVP_HD PatchSampling MakePatchSampling(const ImageView& ref, float sigma_color,
                                       float sigma_spatial, const float* labels = nullptr) {
  PatchSampling s;
  s.ref = ref;
  s.inv_2sc2 = 1.0f / (2.0f * sigma_color * sigma_color);
  s.inv_2ss2 = 1.0f / (2.0f * sigma_spatial * sigma_spatial);
  s.labels = labels;
  return s;
}

// Prior-depth patches for the pixel (x, y): its own patch will keep to its
// surface in the coarse inverse depth w (ref's size).
DVP_HD void KeepPatchToPriorSurface(PatchSampling* s, const float* w, float tolerance, float fx,
                                    int x, int y) {
  s->prior.w = w;
  s->prior.width = s->ref.width;
  s->prior.tolerance = tolerance;
  SetSurfaceCentre(&s->prior, s->ref.height, x, y, kMaxSurfaceTan / fx);
}

#if !defined(__CUDACC__)
// The host keeps each patch's samples (see the top of this file). The CUDA
// translation unit never sees that path, its host side included.
#define DVP_STORE_REF_SAMPLES 1
#endif

// Samples are processed in groups of this many, one group a vector.
constexpr int kSampleLanes = 4;
static_assert(kMaxPatchSamples % kSampleLanes == 0, "whole groups");

// The samples of one reference patch that carry weight, in the order
// PatchCost visits them (row by row): pixel coordinates, bilateral weight,
// weight times intensity. Structure of arrays, padded to whole groups with
// copies of the last sample of weight 0 (they add exact zeros to the sums
// and lie where that sample lies), so that the host compiler vectorises
// every step of PatchCostOfSamples but the gathers.
struct RefSamples {
  int num = 0;     // samples that carry weight
  int padded = 0;  // num rounded up to whole groups
  alignas(16) float u[kMaxPatchSamples];
  alignas(16) float v[kMaxPatchSamples];
  alignas(16) float w[kMaxPatchSamples];
  alignas(16) float wr[kMaxPatchSamples];
};

struct RefPatch {
  int x = 0, y = 0;  // patch centre (integer pixel)
  int16_t n1 = 0;    // samples per row (and per column)
  int16_t step = 1;  // pixels between samples
  bool valid = false;  // false: textureless or outside the image
  // Prior-depth patches: the patch is the sampling's prior centre's own and
  // keeps to its surface. (Beside `valid`, in its padding: nine patches sit
  // in the update kernel's stack frame.)
  bool on_prior_surface = false;
  // Area-aware patches: with labels, samples of another homogeneous area
  // (label >= 0 and != label) weigh nothing, so a plain pixel beside an
  // occluding edge does not borrow the foreground's texture.
  float label = -1.0f;
  float centre = 0;  // intensity at the centre, for the colour weight
  float sum_w = 0;
  float mean = 0;
  float var = 0;
#if DVP_STORE_REF_SAMPLES
  RefSamples samples;
#endif
};

// Bilateral weight of the reference sample at offset (ox, oy) with
// intensity r; 0 outside the reference image. Gather and cost both call it,
// so the weights PatchCost recomputes are exactly the ones summed here.
DVP_HD float RefSample(const PatchSampling& s, const RefPatch& patch, int ox, int oy, float* r) {
  const int px = patch.x + ox, py = patch.y + oy;
  if (px < 0 || py < 0 || px >= s.ref.width || py >= s.ref.height) return 0.0f;
  if (s.labels != nullptr && patch.label >= 0) {
    const float l = s.labels[RowMajorOffset(px, py, s.ref.width)];
    if (l >= 0 && l != patch.label) return 0.0f;
  }
  if (patch.on_prior_surface && OffPriorSurface(s.prior, px, py)) return 0.0f;
  *r = At(s.ref, px, py);
  const float dc = *r - patch.centre;
  return expf(-dc * dc * s.inv_2sc2 - static_cast<float>(ox * ox + oy * oy) * s.inv_2ss2);
}

// Prepares the patch centred at integer pixel (x, y); with the sampling's
// labels, only samples of area `label` (and of no area) count, and with its
// prior surface centred here only samples on that surface.
DVP_HD void GatherRefPatch(const PatchSampling& s, int x, int y, int radius, int step,
                           RefPatch* patch, float label = -1.0f) {
  const int k_max = radius / step;
  patch->label = label;
  patch->n1 = static_cast<int16_t>(2 * k_max + 1);
  patch->step = static_cast<int16_t>(step);
  patch->x = x;
  patch->y = y;
  patch->valid = false;
  if (x < 0 || y < 0 || x >= s.ref.width || y >= s.ref.height ||
      patch->n1 * patch->n1 > kMaxPatchSamples) {
    return;
  }
  patch->centre = At(s.ref, x, y);
  patch->on_prior_surface = s.prior.w0 > 0 && x == s.prior.x && y == s.prior.y;
  float sw = 0, swr = 0, swrr = 0;
  int num = 0;
  for (int iy = 0; iy < patch->n1; ++iy) {
    const int oy = (iy - k_max) * step;
    for (int ix = 0; ix < patch->n1; ++ix) {
      const int ox = (ix - k_max) * step;
      float r = 0;
      const float w = RefSample(s, *patch, ox, oy, &r);
      if (w <= 0) continue;
      sw += w;
      swr += w * r;
      swrr += w * r * r;
#if DVP_STORE_REF_SAMPLES
      RefSamples& samples = patch->samples;
      samples.u[num] = static_cast<float>(x + ox);
      samples.v[num] = static_cast<float>(y + oy);
      samples.w[num] = w;
      samples.wr[num] = w * r;
#endif
      ++num;
    }
  }
#if DVP_STORE_REF_SAMPLES
  RefSamples& samples = patch->samples;
  samples.num = num;
  samples.padded = (num + kSampleLanes - 1) / kSampleLanes * kSampleLanes;
  for (int k = num; k < samples.padded; ++k) {
    samples.u[k] = samples.u[num - 1];
    samples.v[k] = samples.v[num - 1];
    samples.w[k] = 0.0f;
    samples.wr[k] = 0.0f;
  }
#endif
  if (num < 4 || sw <= 0) return;
  patch->sum_w = sw;
  patch->mean = swr / sw;
  patch->var = swrr / sw - patch->mean * patch->mean;
  patch->valid = patch->var > kMinVariance;
}

// Whether every sample of the patch, warped by H, lands inside the source
// image. The patch's samples span a square; a homography that keeps its
// corners in front of the camera maps it to a convex quadrilateral, so the
// four corners decide it.
DVP_HD bool PatchInsideSource(const RefPatch& patch, const ImageView& src, const Homography& H) {
  const int r = (patch.n1 / 2) * patch.step;
  for (int c = 0; c < 4; ++c) {
    const float u = static_cast<float>(patch.x + ((c & 1) ? r : -r));
    const float v = static_cast<float>(patch.y + ((c & 2) ? r : -r));
    float su, sv;
    if (!ApplyHomography(H, u, v, &su, &sv) || !(su >= 0.0f && sv >= 0.0f &&
                                                su <= src.width - 1.0f &&
                                                sv <= src.height - 1.0f)) {
      return false;
    }
  }
  return true;
}

// 1 - NCC from the weighted sums of the source samples s (sum w s, sum w s^2
// and sum w r s) and the reference side of the patch.
DVP_HD float NccCost(const RefPatch& patch, float sws, float swss, float swrs) {
  const float inv_sw = 1.0f / patch.sum_w;
  const float mean_s = sws * inv_sw;
  const float var_s = swss * inv_sw - mean_s * mean_s;
  if (var_s < kMinVariance) return kMaxCost;
  const float cov = swrs * inv_sw - patch.mean * mean_s;
  const float ncc = cov / sqrtf(patch.var * var_s);
  const float cost = 1.0f - ncc;
  return cost < 0 ? 0.0f : (cost > kMaxCost ? kMaxCost : cost);
}

// PatchCost re-reading the reference samples and recomputing their weights
// (the GPU's way, see the top of this file).
DVP_HD float PatchCostRecomputed(const PatchSampling& sampling, const RefPatch& patch,
                                 const ImageView& src, const Homography& H) {
  if (!patch.valid) return kMaxCost;
  const int k_max = patch.n1 / 2;
  float sws = 0, swss = 0, swrs = 0;
  for (int iy = 0; iy < patch.n1; ++iy) {
    const int oy = (iy - k_max) * patch.step;
    const float v = static_cast<float>(patch.y + oy);
    for (int ix = 0; ix < patch.n1; ++ix) {
      const int ox = (ix - k_max) * patch.step;
      float r = 0;
      const float w = RefSample(sampling, patch, ox, oy, &r);
      if (w <= 0) continue;
      const float u = static_cast<float>(patch.x + ox);
      float su, sv, s;
      if (!ApplyHomography(H, u, v, &su, &sv) || !SampleBilinear(src, su, sv, &s)) {
        return kMaxCost;
      }
      sws += w * s;
      swss += w * s * s;
      swrs += w * r * s;
    }
  }
  return NccCost(patch, sws, swss, swrs);
}

#if DVP_STORE_REF_SAMPLES
// The CPU backend's copy of a source image for the stored-sample cost: at
// pixel (x, y), the four pixels SampleBilinear reads for a sample whose top
// left pixel it is (BilinearMix's order: (x, y), (x + 1, y), (x, y + 1),
// (x + 1, y + 1)), the last column and row standing in for the clamped
// ones. One 16-byte load then replaces a sample's four scalar gathers,
// which were a quarter of the cost's time. ImageView's data points to
// 4 * width * height floats.
inline ImageView MakeBilinearQuads(const ImageView& image, std::vector<float>* quads) {
  const int w = image.width, h = image.height;
  quads->resize(4 * static_cast<size_t>(w) * h);
  float* q = quads->data();
  for (int y = 0; y < h; ++y) {
    const int y1 = y + 1 < h ? y + 1 : y;
    for (int x = 0; x < w; ++x, q += 4) {
      const int x1 = x + 1 < w ? x + 1 : x;
      q[0] = At(image, x, y);
      q[1] = At(image, x1, y);
      q[2] = At(image, x, y1);
      q[3] = At(image, x1, y1);
    }
  }
  return ImageView{quads->data(), w, h};
}

// SampleBilinear's four pixels of each of the n samples at (su, sv), all
// inside the image, into a, b, c, d (BilinearMix's order); su and sv become
// the fractions from the top left pixel. `quads`: src is MakeBilinearQuads's
// layout (CPU backend), else a plain image whose last column and row clamp.
inline void GatherBilinearPixels(const ImageView& src, bool quads, int n, float* su, float* sv,
                                 float* a, float* b, float* c, float* d) {
  alignas(16) int top_left[kMaxPatchSamples];
  if (quads) {
    for (int k = 0; k < n; ++k) {
      const int x0 = static_cast<int>(su[k]);
      const int y0 = static_cast<int>(sv[k]);
      top_left[k] = 4 * (y0 * src.width + x0);
      su[k] -= static_cast<float>(x0);
      sv[k] -= static_cast<float>(y0);
    }
#if defined(__SSE2__)
    static_assert(kSampleLanes == 4, "one transpose a group");
    for (int k = 0; k < n; k += kSampleLanes) {  // n is whole groups
      __m128 q0 = _mm_loadu_ps(src.data + top_left[k]);
      __m128 q1 = _mm_loadu_ps(src.data + top_left[k + 1]);
      __m128 q2 = _mm_loadu_ps(src.data + top_left[k + 2]);
      __m128 q3 = _mm_loadu_ps(src.data + top_left[k + 3]);
      _MM_TRANSPOSE4_PS(q0, q1, q2, q3);
      _mm_store_ps(a + k, q0);
      _mm_store_ps(b + k, q1);
      _mm_store_ps(c + k, q2);
      _mm_store_ps(d + k, q3);
    }
#else
    for (int k = 0; k < n; ++k) {
      const float* p = src.data + top_left[k];
      a[k] = p[0];
      b[k] = p[1];
      c[k] = p[2];
      d[k] = p[3];
    }
#endif
    return;
  }
  alignas(16) int right[kMaxPatchSamples], down[kMaxPatchSamples];
  for (int k = 0; k < n; ++k) {
    const int x0 = static_cast<int>(su[k]);
    const int y0 = static_cast<int>(sv[k]);
    top_left[k] = y0 * src.width + x0;
    right[k] = x0 + 1 < src.width ? 1 : 0;  // 0 on the last column or row
    down[k] = y0 + 1 < src.height ? src.width : 0;
    su[k] -= static_cast<float>(x0);
    sv[k] -= static_cast<float>(y0);
  }
  for (int k = 0; k < n; ++k) {
    const float* p = src.data + top_left[k];
    a[k] = p[0];
    b[k] = p[right[k]];
    c[k] = p[down[k]];
    d[k] = p[down[k] + right[k]];
  }
}

// PatchCost over stored samples: the same operations per sample as
// ApplyHomography and SampleBilinear, in loops without early exits so that
// the compiler vectorises them, and the same sums in the same order (the
// padding adds zeros).
inline float PatchCostOfSamples(const RefPatch& patch, const RefSamples& rs, const ImageView& src,
                                bool quads, const Homography& H) {
  if (!patch.valid) return kMaxCost;
  // Whole groups: the compiler knows the loops need no remainder.
  const int n = rs.padded / kSampleLanes * kSampleLanes;
  const float max_u = src.width - 1.0f, max_v = src.height - 1.0f;
  alignas(16) float su[kMaxPatchSamples], sv[kMaxPatchSamples];
  int outside = 0;
  for (int k = 0; k < n; ++k) {
    const float u = rs.u[k], v = rs.v[k];
    const float z = H.h[6] * u + H.h[7] * v + H.h[8];
    const float inv_z = 1.0f / z;
    const float x = (H.h[0] * u + H.h[1] * v + H.h[2]) * inv_z;
    const float y = (H.h[3] * u + H.h[4] * v + H.h[5]) * inv_z;
    // ApplyHomography's and SampleBilinear's tests; a NaN fails both.
    outside |= !((z > 1e-8f) & (x >= 0.0f) & (y >= 0.0f) & (x <= max_u) & (y <= max_v));
    su[k] = x;
    sv[k] = y;
  }
  if (outside) return kMaxCost;
  alignas(16) float a[kMaxPatchSamples], b[kMaxPatchSamples], c[kMaxPatchSamples],
      d[kMaxPatchSamples];
  GatherBilinearPixels(src, quads, n, su, sv, a, b, c, d);
  alignas(16) float ws[kMaxPatchSamples], wss[kMaxPatchSamples], wrs[kMaxPatchSamples];
  for (int k = 0; k < n; ++k) {
    const float s = BilinearMix(su[k], sv[k], a[k], b[k], c[k], d[k]);
    ws[k] = rs.w[k] * s;
    wss[k] = ws[k] * s;
    wrs[k] = rs.wr[k] * s;
  }
  float sws = 0, swss = 0, swrs = 0;
  for (int k = 0; k < n; ++k) {  // in order: the sums of PatchCostRecomputed
    sws += ws[k];
    swss += wss[k];
    swrs += wrs[k];
  }
  return NccCost(patch, sws, swss, swrs);
}
#endif

// 1 - NCC of the reference patch against the source image, warped by H.
// Returns kMaxCost when the patch has no texture or leaves the source image.
// `quads`: src is MakeBilinearQuads's layout (host only).
DVP_HD float PatchCost(const PatchSampling& sampling, const RefPatch& patch, const ImageView& src,
                       const Homography& H, bool quads = false) {
#if DVP_STORE_REF_SAMPLES
  return PatchCostOfSamples(patch, patch.samples, src, quads, H);
#else
  return PatchCostRecomputed(sampling, patch, src, H);
#endif
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
