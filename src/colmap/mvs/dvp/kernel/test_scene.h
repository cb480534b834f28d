// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Test-only: analytic scenes rendered by ray casting, for the kernel tests.
#pragma once

#include <cmath>
#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace testing {

// A textured plane n . X + c = 0 in the reference frame; the texture is a
// sum of sines over the plane's 3D points (textureless when amplitude 0).
struct TexturedPlane {
  Vec3 n = MakeVec3(0, 0, -1);
  float c = 2.0f;  // z = 2 for the default plane
  float amplitude = 0.35f;
  // When poster_max_x > poster_min_x, only the rectangle x in [poster_min_x,
  // poster_max_x], y in [poster_min_y, poster_max_y] of the plane carries
  // the texture: a poster on a plain wall.
  float poster_min_x = 0, poster_max_x = 0, poster_min_y = 0, poster_max_y = 0;
  // Only the poster exists (a board in front of something): rays that miss
  // it miss the plane.
  bool poster_only = false;
  bool OnPoster(Vec3 X) const {
    return X.x >= poster_min_x && X.x <= poster_max_x && X.y >= poster_min_y &&
           X.y <= poster_max_y;
  }
  float Texture(Vec3 X) const {
    if (poster_max_x > poster_min_x && !OnPoster(X)) return 0.5f;
    return 0.5f + amplitude * (0.5f * std::sin(23.0f * X.x + 3.0f * X.y) +
                               0.3f * std::sin(31.0f * X.y - 7.0f * X.x + 1.0f) +
                               0.2f * std::sin(57.0f * (X.x + X.y)));
  }
};

inline Intrinsics TestIntrinsics(int width, int height) {
  return Intrinsics{0.9f * width, 0.9f * width, 0.5f * width, 0.5f * height};
}

// Depth of the plane n . X + c = 0 along pixel (x, y)'s ray.
inline float PlaneDepth(const Intrinsics& K, Vec3 n, float c, int x, int y) {
  return -c / Dot(n, PixelRay(K, static_cast<float>(x), static_cast<float>(y)));
}

// Camera at reference-frame position `centre`, axes parallel to the
// reference camera's.
inline Rigid TranslatedCamera(Vec3 centre) {
  Rigid r;
  r.t = -centre;
  return r;
}

// The pose of a camera at `centre` (TranslatedCamera) both ways, as a
// pass's source (PassSource) or the kernel's view of it (SourceView) has
// it; its image is the caller's.
template <typename Source>
Source TranslatedSource(const Intrinsics& K, Vec3 centre) {
  Source s;
  s.K = K;
  s.src_from_ref = TranslatedCamera(centre);
  s.ref_from_src = TranslatedCamera(-centre);
  return s;
}

// Pass sources from cameras at `centres`, each with the image that
// `render(cam_from_ref)` gives; the images are kept in *images, which the
// sources point into.
template <typename Render>
std::vector<PassSource> RenderedSources(const Intrinsics& K, const std::vector<Vec3>& centres,
                                        const Render& render, std::vector<HostImage>* images) {
  std::vector<PassSource> sources;
  images->clear();
  for (const Vec3& c : centres) {
    sources.push_back(TranslatedSource<PassSource>(K, c));
    images->push_back(render(sources.back().src_from_ref));
  }
  for (size_t j = 0; j < sources.size(); ++j) sources[j].image = &(*images)[j];
  return sources;
}

// Renders the plane as seen by a camera with cam_from_ref `T`; pixels whose
// ray misses the plane get 0.
inline HostImage RenderPlane(const TexturedPlane& plane, const Intrinsics& K, const Rigid& T,
                             int width, int height, HostImage* depth = nullptr) {
  HostImage img;
  img.width = width;
  img.height = height;
  img.data.assign(static_cast<size_t>(width) * height, 0.0f);
  if (depth) *depth = img;
  // Inverse transform: X_ref = R^T (X_cam - t).
  Mat3 Rt;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) Rt.m[3 * i + k] = T.R.m[3 * k + i];
  const Vec3 centre = -(Rt * T.t);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Vec3 dir = Rt * PixelRay(K, static_cast<float>(x), static_cast<float>(y));
      const float denom = Dot(plane.n, dir);
      if (std::fabs(denom) < 1e-9f) continue;
      const float s = -(plane.c + Dot(plane.n, centre)) / denom;
      if (s <= 0) continue;
      const Vec3 X = centre + s * dir;
      if (plane.poster_only && !plane.OnPoster(X)) continue;
      img.data[y * width + x] = plane.Texture(X);
      if (depth) depth->data[y * width + x] = s;  // ray has z = 1 in camera frame
    }
  }
  return img;
}

// The kernel's view of `plane` from the reference camera (TestIntrinsics)
// and source cameras at `centres`: a PassContext over the images this
// object renders and holds. Not copyable: the context points into it.
struct PlaneScene {
  PlaneScene(const TexturedPlane& plane, int width, int height, const std::vector<Vec3>& centres)
      : width(width), height(height), K(TestIntrinsics(width, height)) {
    ref = RenderPlane(plane, K, Rigid(), width, height);
    for (const Vec3& c : centres) {
      views.push_back(TranslatedSource<SourceView>(K, c));
      srcs.push_back(RenderPlane(plane, K, views.back().src_from_ref, width, height));
    }
    for (size_t j = 0; j < views.size(); ++j) {
      views[j].image = ImageView{srcs[j].data.data(), width, height};
    }
    ctx.ref = ImageView{ref.data.data(), width, height};
    ctx.K = K;
    ctx.views = views.data();
    ctx.num_views = static_cast<int>(views.size());
  }
  PlaneScene(const PlaneScene&) = delete;
  PlaneScene& operator=(const PlaneScene&) = delete;

  int width, height;
  Intrinsics K;
  HostImage ref;
  std::vector<HostImage> srcs;
  std::vector<SourceView> views;
  PassContext ctx;
};

// Host buffers behind a PassContext of one reference and sources at
// `centres` (two by default): every pixel reliable at the default plane's
// true depth, no anchors yet.
struct HostContext : PlaneScene {
  HostContext(int w, int h, const TexturedPlane& plane,
              const std::vector<Vec3>& centres = {MakeVec3(-0.25f, 0, 0),
                                                  MakeVec3(0.25f, 0, 0)})
      : PlaneScene(plane, w, h, centres) {
    const size_t n = static_cast<size_t>(w) * h;
    planes.assign(n, Plane());
    for (auto& p : planes) p.depth = 2.0f;  // the true depth of the default plane
    costs.assign(n, 0.1f);
    masks.assign(n, (1u << centres.size()) - 1);
    reliable.assign(n, 1);
    anchors.assign(n * 2 * kNumAnchors, 0);
    anchor_masks.assign(n * kNumAnchors, 0);
    num_anchors.assign(n, 0);
    anchor_planes.assign(n, Plane());
    ctx.state.planes = planes.data();
    ctx.state.costs = costs.data();
    ctx.state.view_masks = masks.data();
    ctx.state.reliable = reliable.data();
    ctx.state.anchors = anchors.data();
    ctx.state.anchor_masks = anchor_masks.data();
    ctx.state.num_anchors = num_anchors.data();
    ctx.state.anchor_planes = anchor_planes.data();
    ctx.params.depth_min = 0.5f;
    ctx.params.depth_max = 10.0f;
    ctx.params.anchor_max_radius = 60;
  }
  // The prior's areas: label(x, y) per pixel; where unreliable(x, y), the
  // pixel is unreliable.
  template <typename Label, typename Unreliable>
  void SetAreas(const Label& label, const Unreliable& unreliable) {
    labels.resize(reliable.size());
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        labels[y * width + x] = label(x, y);
        if (unreliable(x, y)) reliable[y * width + x] = 0;
      }
    ctx.state.labels = labels.data();
  }
  // The column of anchor a of pixel idx.
  int AnchorX(int idx, int a) const { return anchors[idx * 2 * kNumAnchors + 2 * a]; }
  std::vector<Plane> planes, anchor_planes;
  std::vector<float> costs, labels;
  std::vector<uint32_t> masks, anchor_masks;
  std::vector<uint8_t> reliable, num_anchors;
  std::vector<int16_t> anchors;
};

// Where `front` is in front of `back` (or `back` is missing), front's
// pixel; elsewhere back's. Both come with their depths.
inline HostImage Occlude(const HostImage& front, const HostImage& front_depth,
                         const HostImage& back, const HostImage& back_depth,
                         HostImage* depth = nullptr) {
  HostImage img = back;
  if (depth) *depth = back_depth;
  for (size_t i = 0; i < img.data.size(); ++i) {
    const float f = front_depth.data[i], b = back_depth.data[i];
    if (f > 0 && (b <= 0 || f < b)) {
      img.data[i] = front.data[i];
      if (depth) depth->data[i] = f;
    }
  }
  return img;
}

// A pass over `ref` (width w) and `sources` with labels, a depth range,
// anchors reaching half the image, and five iterations: the failure-mode
// tests' problem.
inline PassProblem LabelledProblem(const HostImage* ref, const Intrinsics& K,
                                   const std::vector<PassSource>& sources,
                                   const HostImage* labels, float depth_min, float depth_max) {
  PassProblem problem;
  problem.ref_image = ref;
  problem.K = K;
  problem.sources = sources;
  problem.labels = labels;
  problem.params.depth_min = depth_min;
  problem.params.depth_max = depth_max;
  problem.params.anchor_max_radius = ref->width / 2;
  problem.params.num_iterations = 5;
  return problem;
}

}  // namespace testing
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
