// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The analytic room: objects, materials, the light, and the queries the
// renderer and the sparse-point selection need.
#pragma once

#include "benchmark/generator/material.h"
#include "benchmark/generator/primitives.h"

#include <string>
#include <vector>

#include <Eigen/Core>

namespace colmap {
namespace dvp_bench {

struct SceneObject {
  std::string name;
  // What the object stands for: "room", "poster", "furniture", "thin",
  // "slanted", "curved".
  std::string role;
  Shape shape;
  // Material index per face (size shape.NumFaces()).
  std::vector<int> face_materials;
  // Face f has segment id first_segment_id + f.
  int first_segment_id = 0;
};

struct PointLight {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double intensity = 1.0;
  // Irradiance is intensity * cos / (d^2 + falloff_radius^2): a point light
  // of finite size, which keeps surfaces near it from blowing out.
  double falloff_radius = 0.8;
  double ambient = 0.15;
};

// A place the walking person looks at.
struct InterestPoint {
  std::string object_name;
  Eigen::Vector3d aim = Eigen::Vector3d::Zero();
  // Horizontal unit direction from which the object is best seen.
  Eigen::Vector3d facing = Eigen::Vector3d::UnitX();
};

struct SurfacePoint {
  double t = 0.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  // World normal facing the ray origin.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  int object = -1;
  int face = -1;
  int segment_id = 0;
};

struct Scene {
  Eigen::Vector3d room_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d room_max = Eigen::Vector3d::Zero();
  std::vector<Material> materials;
  std::vector<SceneObject> objects;
  std::vector<InterestPoint> interests;
  PointLight light;

  // Appends an object and gives its faces the next free segment ids.
  void AddObject(SceneObject object);
  int NumSegments() const;
  const SceneObject& ObjectOfSegment(int segment_id, int* face) const;

  // Nearest surface along the ray with t in (t_min, t_max).
  bool Trace(const Ray& ray,
             double t_min,
             double t_max,
             SurfacePoint* surface) const;
  // Whether anything blocks the open segment from `from` to `to`.
  bool Blocked(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

  const Material& MaterialAt(const SurfacePoint& surface) const;
  Eigen::Vector3d Albedo(const SurfacePoint& surface) const;
  // Lambertian reflection of the point light (with cast shadows) plus
  // ambient light; independent of the viewer.
  Eigen::Vector3d Radiance(const SurfacePoint& surface) const;
  bool IsTextureless(const SurfacePoint& surface) const;
  // Luminance change of the albedo across 2 * step metres of surface,
  // the larger of two orthogonal tangent directions.
  double AlbedoContrast(const SurfacePoint& surface, double step) const;
};

}  // namespace dvp_bench
}  // namespace colmap
