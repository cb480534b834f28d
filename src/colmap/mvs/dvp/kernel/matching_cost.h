// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The photometric matching cost: 1 - NCC with bilateral-weighted covariance
// (as in COLMAP), over a patch of the reference image warped into a source
// image by the plane-induced homography.
//
// The reference side of a patch (its mean, variance and weight sum) does not
// depend on the hypothesis or the view, so it is computed once per pixel
// update into a RefPatch and reused for every hypothesis and source view.
// The samples themselves are not stored: PatchCost re-reads them from the
// reference image and recomputes their bilateral weights. A GPU reserves a
// kernel's whole stack frame for every thread it could hold resident, and
// nine stored 36-sample patches per pixel made up 2.9 KB of a 5 KB frame
// (1.4 GB reserved on an H100); the re-reads hit the cache that the
// neighbouring threads' patches share.
#pragma once

#include <cstdint>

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
      ++num;
    }
  }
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

// 1 - NCC of the reference patch against the source image, warped by H.
// Returns kMaxCost when the patch has no texture or leaves the source image.
DVP_HD float PatchCost(const PatchSampling& sampling, const RefPatch& patch, const ImageView& src,
                       const Homography& H) {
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
  const float inv_sw = 1.0f / patch.sum_w;
  const float mean_s = sws * inv_sw;
  const float var_s = swss * inv_sw - mean_s * mean_s;
  if (var_s < kMinVariance) return kMaxCost;
  const float cov = swrs * inv_sw - patch.mean * mean_s;
  const float ncc = cov / sqrtf(patch.var * var_s);
  const float cost = 1.0f - ncc;
  return cost < 0 ? 0.0f : (cost > kMaxCost ? kMaxCost : cost);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
