// The photometric matching cost: 1 - NCC with bilateral-weighted covariance
// (as in COLMAP), over a patch of the reference image warped into a source
// image by the plane-induced homography.
//
// The reference side of a patch (its samples and weights) does not depend on
// the hypothesis or the view, so it is gathered once per pixel update into a
// RefPatch and reused for every hypothesis and every source view.
#pragma once

#include "colmap/mvs/dvp/kernel/pixel_math.h"

namespace colmap {
namespace mvs {
namespace dvp {

// Largest number of samples of one patch: an 11x11 window sampled every
// other row and column has 6x6 = 36 samples at most (step 2, radius 5).
constexpr int kMaxPatchSamples = 36;
constexpr float kMaxCost = 2.0f;
// Below this weighted variance a patch carries no texture: its NCC is noise.
constexpr float kMinVariance = 1e-5f;

struct RefPatch {
  int n1 = 0;    // samples per row (and per column)
  int step = 1;  // pixels between samples
  float cx = 0, cy = 0;  // patch centre (pixel coordinates)
  // Samples row-major over the n1 x n1 grid; weight 0 marks samples that fall
  // outside the reference image.
  float value[kMaxPatchSamples];
  float weight[kMaxPatchSamples];
  float sum_w = 0;
  float mean = 0;
  float var = 0;
  bool valid = false;  // false: textureless or outside the image
};

// Gathers the reference samples of the patch centred at integer pixel (x, y).
DVP_HD void GatherRefPatch(const ImageView& ref, int x, int y, int radius, int step,
                           float sigma_color, float sigma_spatial, RefPatch* patch) {
  const int k_max = radius / step;
  patch->n1 = 2 * k_max + 1;
  patch->step = step;
  patch->cx = static_cast<float>(x);
  patch->cy = static_cast<float>(y);
  patch->valid = false;
  if (x < 0 || y < 0 || x >= ref.width || y >= ref.height ||
      patch->n1 * patch->n1 > kMaxPatchSamples) {
    return;
  }
  const float centre = At(ref, x, y);
  const float inv_2sc2 = 1.0f / (2.0f * sigma_color * sigma_color);
  const float inv_2ss2 = 1.0f / (2.0f * sigma_spatial * sigma_spatial);
  float sw = 0, swr = 0, swrr = 0;
  int num = 0;
  for (int iy = 0; iy < patch->n1; ++iy) {
    const int oy = (iy - k_max) * step;
    for (int ix = 0; ix < patch->n1; ++ix) {
      const int ox = (ix - k_max) * step;
      const int k = iy * patch->n1 + ix;
      const int px = x + ox;
      const int py = y + oy;
      if (px < 0 || py < 0 || px >= ref.width || py >= ref.height) {
        patch->value[k] = 0;
        patch->weight[k] = 0;
        continue;
      }
      const float r = At(ref, px, py);
      const float dc = r - centre;
      const float w = expf(-dc * dc * inv_2sc2 - static_cast<float>(ox * ox + oy * oy) * inv_2ss2);
      patch->value[k] = r;
      patch->weight[k] = w;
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

// 1 - NCC of the reference patch against the source image, warped by H.
// Returns kMaxCost when the patch has no texture or leaves the source image.
DVP_HD float PatchCost(const RefPatch& patch, const ImageView& src, const Homography& H) {
  if (!patch.valid) return kMaxCost;
  const int k_max = patch.n1 / 2;
  float sws = 0, swss = 0, swrs = 0;
  for (int iy = 0; iy < patch.n1; ++iy) {
    const float v = patch.cy + static_cast<float>((iy - k_max) * patch.step);
    for (int ix = 0; ix < patch.n1; ++ix) {
      const int k = iy * patch.n1 + ix;
      const float w = patch.weight[k];
      if (w <= 0) continue;
      const float u = patch.cx + static_cast<float>((ix - k_max) * patch.step);
      float su, sv, s;
      if (!ApplyHomography(H, u, v, &su, &sv) || !SampleBilinear(src, su, sv, &s)) {
        return kMaxCost;
      }
      sws += w * s;
      swss += w * s * s;
      swrs += w * patch.value[k] * s;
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
