// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/views.h"

#include "colmap/mvs/dvp/stereo/image_pyramid.h"

#include <algorithm>

#include "colmap/util/logging.h"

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

ViewInfo ReadViewGeometry(const DvpWorkspace& workspace, int image_idx, int num_scales) {
  const Image& image = workspace.GetModel().GetImage(image_idx);
  ViewInfo v;
  v.name = workspace.ImageName(image_idx);
  v.world_to_cam = RigidFromColmap(image.GetR(), image.GetT());
  const int w = static_cast<int>(image.GetWidth()), h = static_cast<int>(image.GetHeight());
  const Intrinsics K{image.GetK()[0], image.GetK()[4], image.GetK()[2], image.GetK()[5]};
  for (int s = 0; s < num_scales; ++s) {
    ImageScale scale;
    // Downsample2x's sizes: odd last rows and columns are dropped.
    scale.gray.width = s == 0 ? w : std::max(1, v.scales.back().gray.width / 2);
    scale.gray.height = s == 0 ? h : std::max(1, v.scales.back().gray.height / 2);
    scale.K = s == 0 ? K : ScaleIntrinsics(K, w, h, scale.gray.width, scale.gray.height);
    v.scales.push_back(std::move(scale));
  }
  return v;
}

ViewInfo ReadView(const DvpWorkspace& workspace, int image_idx, int num_scales) {
  ViewInfo v = ReadViewGeometry(workspace, image_idx, num_scales);
  const int width = v.scales[0].gray.width, height = v.scales[0].gray.height;
  v.scales[0].gray = workspace.ReadImage(image_idx);
  THROW_CHECK(v.scales[0].gray.width == width && v.scales[0].gray.height == height)
      << v.name << " was read at another size than its camera's";
  for (size_t s = 1; s < v.scales.size(); ++s) {
    v.scales[s].gray = Downsample2x(v.scales[s - 1].gray);
  }
  return v;
}

Rigid SourceFromReference(const ViewInfo& src, const ViewInfo& ref) {
  return Compose(src.world_to_cam, Inverse(ref.world_to_cam));
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
