// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/scene.h"

#include "colmap/util/logging.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace colmap {
namespace dvp_bench {
namespace {

// Offsets secondary rays off their surface; far below the 1e-4 m accuracy
// the ground truth promises and far above double rounding at room scale.
constexpr double kSurfaceEps = 1e-7;

}  // namespace

void Scene::AddObject(SceneObject object) {
  THROW_CHECK_EQ(object.face_materials.size(),
                 static_cast<size_t>(object.shape.NumFaces()))
      << object.name;
  for (const int m : object.face_materials) {
    THROW_CHECK(m >= 0 && m < static_cast<int>(materials.size()))
        << object.name;
  }
  object.first_segment_id = NumSegments() + 1;
  objects.push_back(std::move(object));
}

int Scene::NumSegments() const {
  if (objects.empty()) {
    return 0;
  }
  return objects.back().first_segment_id + objects.back().shape.NumFaces() - 1;
}

const SceneObject& Scene::ObjectOfSegment(const int segment_id,
                                          int* face) const {
  for (const SceneObject& object : objects) {
    const int f = segment_id - object.first_segment_id;
    if (f >= 0 && f < object.shape.NumFaces()) {
      *face = f;
      return object;
    }
  }
  LOG(FATAL_THROW) << "No object has segment id " << segment_id;
  return objects.front();
}

bool Scene::Trace(const Ray& ray,
                  const double t_min,
                  const double t_max,
                  SurfacePoint* surface) const {
  double best = t_max;
  bool found = false;
  ShapeHit hit;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (IntersectShape(objects[i].shape, ray, t_min, best, &hit)) {
      best = hit.t;
      found = true;
      surface->object = static_cast<int>(i);
      surface->face = hit.face;
      surface->normal = hit.normal;
    }
  }
  if (found) {
    surface->t = best;
    surface->point = ray.origin + best * ray.direction;
    surface->segment_id =
        objects[surface->object].first_segment_id + surface->face;
  }
  return found;
}

bool Scene::Blocked(const Eigen::Vector3d& from,
                    const Eigen::Vector3d& to) const {
  const Eigen::Vector3d delta = to - from;
  const double length = delta.norm();
  const Ray ray{from, delta / length};
  ShapeHit hit;
  for (const SceneObject& object : objects) {
    if (IntersectShape(object.shape, ray, kSurfaceEps, length - kSurfaceEps,
                       &hit)) {
      return true;
    }
  }
  return false;
}

const Material& Scene::MaterialAt(const SurfacePoint& surface) const {
  const SceneObject& object = objects[surface.object];
  return materials[object.face_materials[surface.face]];
}

Eigen::Vector3d Scene::Albedo(const SurfacePoint& surface) const {
  const SceneObject& object = objects[surface.object];
  return EvaluateAlbedo(MaterialAt(surface),
                        object.shape.ToLocal(surface.point));
}

Eigen::Vector3d Scene::Radiance(const SurfacePoint& surface) const {
  const Eigen::Vector3d to_light = light.position - surface.point;
  const double d2 = to_light.squaredNorm();
  const double cos_theta = surface.normal.dot(to_light) / std::sqrt(d2);
  double irradiance = light.ambient;
  if (cos_theta > 0.0) {
    const Eigen::Vector3d origin = surface.point + kSurfaceEps * surface.normal;
    if (!Blocked(origin, light.position)) {
      const double r2 = light.falloff_radius * light.falloff_radius;
      irradiance += light.intensity * cos_theta / (d2 + r2);
    }
  }
  return Albedo(surface) * irradiance;
}

bool Scene::IsTextureless(const SurfacePoint& surface) const {
  return MaterialAt(surface).textureless;
}

double Scene::AlbedoContrast(const SurfacePoint& surface,
                             const double step) const {
  const Eigen::Vector3d& n = surface.normal;
  const Eigen::Vector3d helper =
      std::abs(n.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d t1 = n.cross(helper).normalized();
  const Eigen::Vector3d t2 = n.cross(t1);
  const SceneObject& object = objects[surface.object];
  const Material& material = MaterialAt(surface);
  double contrast = 0.0;
  for (const Eigen::Vector3d& t : {t1, t2}) {
    const Eigen::Vector3d a = object.shape.ToLocal(surface.point + step * t);
    const Eigen::Vector3d b = object.shape.ToLocal(surface.point - step * t);
    contrast = std::max(contrast,
                        std::abs(Luminance(EvaluateAlbedo(material, a)) -
                                 Luminance(EvaluateAlbedo(material, b))));
  }
  return contrast;
}

}  // namespace dvp_bench
}  // namespace colmap
