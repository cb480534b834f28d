// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/views.h"

#include "colmap/mvs/dvp/stereo/image_pyramid.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

Rigid RigidFromColmap(const float* R, const float* T) {
  Rigid r;
  for (int i = 0; i < 9; ++i) r.R.m[i] = R[i];
  r.t = MakeVec3(T[0], T[1], T[2]);
  return r;
}

Rigid Compose(const Rigid& b_from_a, const Rigid& a_from_c) {
  Rigid r;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      float s = 0;
      for (int m = 0; m < 3; ++m) s += b_from_a.R.m[3 * i + m] * a_from_c.R.m[3 * m + k];
      r.R.m[3 * i + k] = s;
    }
  r.t = b_from_a.R * a_from_c.t + b_from_a.t;
  return r;
}

}  // namespace

Rigid Inverse(const Rigid& a) {
  Rigid r;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r.R.m[3 * i + k] = a.R.m[3 * k + i];
  r.t = -(r.R * a.t);
  return r;
}

ViewInfo ReadView(const DvpWorkspace& workspace, int image_idx, int num_scales) {
  const Image& image = workspace.GetModel().images.at(image_idx);
  ViewInfo v;
  v.name = workspace.ImageName(image_idx);
  v.world_to_cam = RigidFromColmap(image.GetR(), image.GetT());
  const int w = static_cast<int>(image.GetWidth()), h = static_cast<int>(image.GetHeight());
  ImageScale s0;
  s0.gray = workspace.ReadImage(image_idx);
  s0.K = Intrinsics{image.GetK()[0], image.GetK()[4], image.GetK()[2], image.GetK()[5]};
  v.scales.push_back(std::move(s0));
  for (int s = 1; s < num_scales; ++s) {
    ImageScale next;
    next.gray = Downsample2x(v.scales.back().gray);
    next.K = ScaleIntrinsics(v.scales[0].K, w, h, next.gray.width, next.gray.height);
    v.scales.push_back(std::move(next));
  }
  return v;
}

Rigid SourceFromReference(const ViewInfo& src, const ViewInfo& ref) {
  return Compose(src.world_to_cam, Inverse(ref.world_to_cam));
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
