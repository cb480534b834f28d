// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/sparse_model.h"

#include "benchmark/generator/random.h"
#include "benchmark/generator/renderer.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace colmap {
namespace dvp_bench {
namespace {

struct Candidate {
  Eigen::Vector3d point;
  Eigen::Vector3ub color;
  std::vector<std::pair<int, Eigen::Vector2d>> observations;  // view, xy
};

std::vector<Candidate> SampleCandidates(const Scene& scene,
                                        const CameraIntrinsics& camera,
                                        const std::vector<View>& views,
                                        const int view_index,
                                        const SparseOptions& options) {
  Rng rng(options.seed, Stream::kSparse, static_cast<uint64_t>(view_index));
  const View& view = views[view_index];
  std::vector<Candidate> candidates;
  const int max_draws = 30 * options.points_per_view;
  for (int draw = 0; draw < max_draws &&
                     static_cast<int>(candidates.size()) <
                         options.points_per_view;
       ++draw) {
    const double x = rng.Uniform(0.0, camera.width);
    const double y = rng.Uniform(0.0, camera.height);
    SurfacePoint surface;
    if (!scene.Trace(view.ImageRay(camera, x, y, nullptr), 0.0, 1e30,
                     &surface) ||
        scene.IsTextureless(surface) ||
        scene.AlbedoContrast(surface, 0.005) < options.min_albedo_contrast) {
      continue;
    }
    Candidate candidate;
    candidate.point = surface.point;
    const Eigen::Vector3d radiance = scene.Radiance(surface);
    for (int c = 0; c < 3; ++c) {
      candidate.color(c) = static_cast<uint8_t>(
          std::clamp(std::round(255.0 * ToneMap(radiance(c))), 0.0, 255.0));
    }
    for (int j = 0; j < static_cast<int>(views.size()); ++j) {
      Eigen::Vector2d xy;
      if (PointVisibleInView(scene, camera, views[j], surface.point,
                             surface.normal, options, &xy)) {
        candidate.observations.emplace_back(j, xy);
      }
    }
    if (static_cast<int>(candidate.observations.size()) >=
        options.min_track_length) {
      candidates.push_back(std::move(candidate));
    }
  }
  return candidates;
}

}  // namespace

bool PointVisibleInView(const Scene& scene,
                        const CameraIntrinsics& camera,
                        const View& view,
                        const Eigen::Vector3d& point,
                        const Eigen::Vector3d& normal,
                        const SparseOptions& options,
                        Eigen::Vector2d* xy) {
  double depth;
  if (!view.Project(camera, point, xy, &depth)) {
    return false;
  }
  const double b = options.border_px;
  if (xy->x() < b || xy->y() < b || xy->x() > camera.width - b ||
      xy->y() > camera.height - b) {
    return false;
  }
  const Eigen::Vector3d center = view.Center();
  const Eigen::Vector3d delta = point - center;
  const double distance = delta.norm();
  const Eigen::Vector3d direction = delta / distance;
  if (std::abs(direction.dot(normal)) <
      std::cos(options.max_view_angle_deg * M_PI / 180.0)) {
    return false;
  }
  SurfacePoint surface;
  if (!scene.Trace(Ray{center, direction}, 0.0, distance * (1.0 + 1e-6),
                   &surface)) {
    return false;
  }
  return surface.t > distance * (1.0 - 1e-6) - 1e-6;
}

Reconstruction BuildSparseModel(const Scene& scene,
                                const CameraIntrinsics& camera,
                                const std::vector<View>& views,
                                const SparseOptions& options) {
  const int num_views = static_cast<int>(views.size());
  std::vector<std::vector<Candidate>> per_view(num_views);
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < num_views; ++i) {
    per_view[i] = SampleCandidates(scene, camera, views, i, options);
  }

  // Observations are numbered per image in candidate order, so the model
  // is the same for every thread count.
  Rng noise(options.seed, Stream::kSparse, 0xffffffffULL);
  std::vector<std::vector<Point2D>> points2D(num_views);
  for (auto& candidates : per_view) {
    for (Candidate& candidate : candidates) {
      for (auto& [j, xy] : candidate.observations) {
        if (options.keypoint_sigma > 0.0) {
          xy += noise.Normal2(options.keypoint_sigma);
        }
        Point2D point2D;
        point2D.xy = xy;
        points2D[j].push_back(point2D);
      }
    }
  }

  Reconstruction reconstruction;
  Camera colmap_camera = Camera::CreateFromModelId(
      1, CameraModelId::kPinhole, camera.fx, camera.width, camera.height);
  colmap_camera.params = {camera.fx, camera.fy, camera.cx, camera.cy};
  reconstruction.AddCamera(colmap_camera);
  for (int i = 0; i < num_views; ++i) {
    Image image;
    image.SetImageId(static_cast<image_t>(i + 1));
    image.SetName(views[i].name);
    image.SetCameraId(1);
    image.CamFromWorld() = Rigid3d(Eigen::Quaterniond(views[i].rotation),
                                   views[i].translation);
    image.SetPoints2D(points2D[i]);
    reconstruction.AddImage(std::move(image));
    reconstruction.RegisterImage(static_cast<image_t>(i + 1));
  }

  std::vector<point2D_t> next_index(num_views, 0);
  for (const auto& candidates : per_view) {
    for (const Candidate& candidate : candidates) {
      Track track;
      for (const auto& [j, xy] : candidate.observations) {
        track.AddElement(static_cast<image_t>(j + 1), next_index[j]++);
      }
      reconstruction.AddPoint3D(candidate.point, std::move(track),
                                candidate.color);
    }
  }
  reconstruction.UpdatePoint3DErrors();
  return reconstruction;
}

}  // namespace dvp_bench
}  // namespace colmap
