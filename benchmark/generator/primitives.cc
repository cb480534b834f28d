// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/primitives.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace colmap {
namespace dvp_bench {
namespace {

// Directions this close to parallel to a slab or plane count as parallel.
constexpr double kParallelEps = 1e-14;

bool IntersectSlabs(const Eigen::Vector3d& o,
                    const Eigen::Vector3d& d,
                    const Eigen::Vector3d& h,
                    double* t_near,
                    int* axis_near,
                    double* t_far,
                    int* axis_far) {
  *t_near = -std::numeric_limits<double>::infinity();
  *t_far = std::numeric_limits<double>::infinity();
  *axis_near = -1;
  *axis_far = -1;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d(i)) < kParallelEps) {
      if (std::abs(o(i)) > h(i)) {
        return false;
      }
      continue;
    }
    const double inv = 1.0 / d(i);
    double t1 = (-h(i) - o(i)) * inv;
    double t2 = (h(i) - o(i)) * inv;
    if (t1 > t2) {
      std::swap(t1, t2);
    }
    if (t1 > *t_near) {
      *t_near = t1;
      *axis_near = i;
    }
    if (t2 < *t_far) {
      *t_far = t2;
      *axis_far = i;
    }
  }
  return *t_near <= *t_far;
}

// A ray in a shape's local frame, and the range of t it looks in.
struct LocalRay {
  Eigen::Vector3d o;
  Eigen::Vector3d d;
  double t_min;
  double t_max;
};

bool IntersectBoxLocal(const Shape& s, const LocalRay& ray, ShapeHit* hit,
                       Eigen::Vector3d* n) {
  const Eigen::Vector3d& o = ray.o;
  const Eigen::Vector3d& d = ray.d;
  double t_near, t_far;
  int axis_near, axis_far;
  if (!IntersectSlabs(o, d, s.half_size, &t_near, &axis_near, &t_far,
                      &axis_far)) {
    return false;
  }
  if (s.type == ShapeType::kBox) {
    if (axis_near < 0 || t_near <= ray.t_min || t_near >= ray.t_max) {
      return false;
    }
    const bool moving_negative = d(axis_near) < 0.0;
    hit->t = t_near;
    hit->face = 2 * axis_near + (moving_negative ? 1 : 0);
    *n = Eigen::Vector3d::Zero();
    (*n)(axis_near) = moving_negative ? 1.0 : -1.0;
  } else {
    if (axis_far < 0 || t_far <= ray.t_min || t_far >= ray.t_max) {
      return false;
    }
    const bool moving_positive = d(axis_far) > 0.0;
    hit->t = t_far;
    hit->face = 2 * axis_far + (moving_positive ? 1 : 0);
    *n = Eigen::Vector3d::Zero();
    (*n)(axis_far) = moving_positive ? -1.0 : 1.0;
  }
  return true;
}

bool IntersectQuadLocal(const Shape& s, const LocalRay& ray, ShapeHit* hit,
                        Eigen::Vector3d* n) {
  const Eigen::Vector3d& o = ray.o;
  const Eigen::Vector3d& d = ray.d;
  if (std::abs(d.z()) < kParallelEps) {
    return false;
  }
  const double t = -o.z() / d.z();
  if (t <= ray.t_min || t >= ray.t_max) {
    return false;
  }
  const double x = o.x() + t * d.x();
  const double y = o.y() + t * d.y();
  if (std::abs(x) > s.half_size.x() || std::abs(y) > s.half_size.y()) {
    return false;
  }
  hit->t = t;
  hit->face = 0;
  *n = Eigen::Vector3d(0.0, 0.0, d.z() > 0.0 ? -1.0 : 1.0);
  return true;
}

bool IntersectCylinderLocal(const Shape& s, const LocalRay& ray, ShapeHit* hit,
                            Eigen::Vector3d* n) {
  const Eigen::Vector3d& o = ray.o;
  const Eigen::Vector3d& d = ray.d;
  const double r = s.half_size.x();
  const double hl = s.half_size.z();
  bool found = false;
  double best = ray.t_max;

  // A ray enters a convex solid only once, either through the side or a cap.
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-18) {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / a;
      const double z = o.z() + t * d.z();
      if (t > ray.t_min && t < best && std::abs(z) <= hl) {
        best = t;
        found = true;
        hit->face = 0;
        *n = Eigen::Vector3d(o.x() + t * d.x(), o.y() + t * d.y(), 0.0) / r;
      }
    }
  }
  if (std::abs(d.z()) >= kParallelEps) {
    // Entering through the -z cap needs d.z > 0, through the +z cap d.z < 0.
    const double cap_z = d.z() > 0.0 ? -hl : hl;
    const double t = (cap_z - o.z()) / d.z();
    if (t > ray.t_min && t < best) {
      const double x = o.x() + t * d.x();
      const double y = o.y() + t * d.y();
      if (x * x + y * y <= r * r) {
        best = t;
        found = true;
        hit->face = d.z() > 0.0 ? 1 : 2;
        *n = Eigen::Vector3d(0.0, 0.0, d.z() > 0.0 ? -1.0 : 1.0);
      }
    }
  }
  if (found) {
    hit->t = best;
  }
  return found;
}

bool IntersectSphereLocal(const Shape& s, const LocalRay& ray, ShapeHit* hit,
                          Eigen::Vector3d* n) {
  const Eigen::Vector3d& o = ray.o;
  const Eigen::Vector3d& d = ray.d;
  const double r = s.half_size.x();
  const double b = o.dot(d);
  const double c = o.squaredNorm() - r * r;
  const double disc = b * b - c;
  if (disc < 0.0) {
    return false;
  }
  const double t = -b - std::sqrt(disc);
  if (t <= ray.t_min || t >= ray.t_max) {
    return false;
  }
  hit->t = t;
  hit->face = 0;
  *n = (o + t * d) / r;
  return true;
}

// Closest point of the face in local coordinates.
Eigen::Vector3d ClosestLocalPoint(const Shape& s,
                                  const int face,
                                  const Eigen::Vector3d& x) {
  const Eigen::Vector3d& h = s.half_size;
  switch (s.type) {
    case ShapeType::kBox:
    case ShapeType::kRoom: {
      const int axis = face / 2;
      const double sign = (face % 2) ? 1.0 : -1.0;
      Eigen::Vector3d q = x.cwiseMax(-h).cwiseMin(h);
      q(axis) = sign * h(axis);
      return q;
    }
    case ShapeType::kQuad:
      return Eigen::Vector3d(std::clamp(x.x(), -h.x(), h.x()),
                             std::clamp(x.y(), -h.y(), h.y()),
                             0.0);
    case ShapeType::kCylinder: {
      const double r = h.x();
      if (face == 0) {
        const double rho = std::hypot(x.x(), x.y());
        const double z = std::clamp(x.z(), -h.z(), h.z());
        if (rho == 0.0) {
          return Eigen::Vector3d(r, 0.0, z);
        }
        return Eigen::Vector3d(r * x.x() / rho, r * x.y() / rho, z);
      }
      const double cap_z = face == 1 ? -h.z() : h.z();
      const double rho = std::hypot(x.x(), x.y());
      const double scale = rho > r ? r / rho : 1.0;
      return Eigen::Vector3d(x.x() * scale, x.y() * scale, cap_z);
    }
    case ShapeType::kSphere: {
      const double norm = x.norm();
      if (norm == 0.0) {
        return Eigen::Vector3d(h.x(), 0.0, 0.0);
      }
      return x * (h.x() / norm);
    }
  }
  return x;
}

Shape MakeShape(const ShapeType type, const Eigen::Vector3d& center,
                const Eigen::Matrix3d& rotation, const Eigen::Vector3d& half_size) {
  Shape s;
  s.type = type;
  s.center = center;
  s.rotation = rotation;
  s.half_size = half_size;
  return s;
}

}  // namespace

const char* ShapeTypeName(const ShapeType type) {
  switch (type) {
    case ShapeType::kBox:
      return "box";
    case ShapeType::kRoom:
      return "room";
    case ShapeType::kQuad:
      return "quad";
    case ShapeType::kCylinder:
      return "cylinder";
    case ShapeType::kSphere:
      return "sphere";
  }
  return "unknown";
}

Shape Shape::Box(const Eigen::Vector3d& center,
                 const Eigen::Matrix3d& rotation,
                 const Eigen::Vector3d& half_size) {
  return MakeShape(ShapeType::kBox, center, rotation, half_size);
}

Shape Shape::Room(const Eigen::Vector3d& min_corner,
                  const Eigen::Vector3d& max_corner) {
  return MakeShape(ShapeType::kRoom, 0.5 * (min_corner + max_corner),
                   Eigen::Matrix3d::Identity(), 0.5 * (max_corner - min_corner));
}

Shape Shape::Quad(const Eigen::Vector3d& center,
                  const Eigen::Matrix3d& rotation,
                  const double half_width,
                  const double half_height) {
  return MakeShape(ShapeType::kQuad, center, rotation,
                   Eigen::Vector3d(half_width, half_height, 0.0));
}

Shape Shape::Cylinder(const Eigen::Vector3d& center,
                      const Eigen::Matrix3d& rotation,
                      const double radius,
                      const double half_length) {
  return MakeShape(ShapeType::kCylinder, center, rotation,
                   Eigen::Vector3d(radius, radius, half_length));
}

Shape Shape::Sphere(const Eigen::Vector3d& center, const double radius) {
  return MakeShape(ShapeType::kSphere, center, Eigen::Matrix3d::Identity(),
                   Eigen::Vector3d::Constant(radius));
}

int Shape::NumFaces() const {
  switch (type) {
    case ShapeType::kBox:
    case ShapeType::kRoom:
      return 6;
    case ShapeType::kCylinder:
      return 3;
    case ShapeType::kQuad:
    case ShapeType::kSphere:
      return 1;
  }
  return 0;
}

bool Shape::IsPlanarFace(const int face) const {
  switch (type) {
    case ShapeType::kCylinder:
      return face != 0;
    case ShapeType::kSphere:
      return false;
    default:
      return true;
  }
}

double Shape::BoundingRadius() const {
  switch (type) {
    case ShapeType::kSphere:
      return half_size.x();
    case ShapeType::kQuad:
      return half_size.head<2>().norm();
    case ShapeType::kCylinder:
      return std::hypot(half_size.x(), half_size.z());
    default:
      return half_size.norm();
  }
}

void Shape::WorldBounds(Eigen::Vector3d* min_corner,
                        Eigen::Vector3d* max_corner) const {
  const Eigen::Vector3d extent = rotation.cwiseAbs() * half_size;
  *min_corner = center - extent;
  *max_corner = center + extent;
}

bool IntersectShape(const Shape& shape,
                    const Ray& ray,
                    const double t_min,
                    const double t_max,
                    ShapeHit* hit) {
  // Cheap rejection by the bounding sphere; the room always contains the
  // rays, so it skips this.
  if (shape.type != ShapeType::kRoom) {
    const Eigen::Vector3d oc = ray.origin - shape.center;
    const double b = oc.dot(ray.direction);
    const double r = shape.BoundingRadius();
    const double c = oc.squaredNorm() - r * r;
    if (c > 0.0 && (b > 0.0 || b * b < c)) {
      return false;
    }
  }
  const LocalRay local{shape.ToLocal(ray.origin), shape.rotation.transpose() * ray.direction,
                       t_min, t_max};
  Eigen::Vector3d n_local;
  bool found = false;
  switch (shape.type) {
    case ShapeType::kBox:
    case ShapeType::kRoom:
      found = IntersectBoxLocal(shape, local, hit, &n_local);
      break;
    case ShapeType::kQuad:
      found = IntersectQuadLocal(shape, local, hit, &n_local);
      break;
    case ShapeType::kCylinder:
      found = IntersectCylinderLocal(shape, local, hit, &n_local);
      break;
    case ShapeType::kSphere:
      found = IntersectSphereLocal(shape, local, hit, &n_local);
      break;
  }
  if (found) {
    hit->normal = (shape.rotation * n_local).normalized();
  }
  return found;
}

double DistanceToFace(const Shape& shape,
                      const int face,
                      const Eigen::Vector3d& x) {
  const Eigen::Vector3d local = shape.ToLocal(x);
  return (local - ClosestLocalPoint(shape, face, local)).norm();
}

Eigen::Vector3d FaceNormal(const Shape& shape,
                           const int face,
                           const Eigen::Vector3d& x) {
  const Eigen::Vector3d local = shape.ToLocal(x);
  const Eigen::Vector3d q = ClosestLocalPoint(shape, face, local);
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  switch (shape.type) {
    case ShapeType::kBox:
    case ShapeType::kRoom: {
      const int axis = face / 2;
      n(axis) = (face % 2) ? 1.0 : -1.0;
      if (shape.type == ShapeType::kRoom) {
        n = -n;
      }
      break;
    }
    case ShapeType::kQuad:
      n.z() = 1.0;
      break;
    case ShapeType::kCylinder:
      if (face == 0) {
        n = Eigen::Vector3d(q.x(), q.y(), 0.0).normalized();
      } else {
        n.z() = face == 1 ? -1.0 : 1.0;
      }
      break;
    case ShapeType::kSphere:
      n = q.normalized();
      break;
  }
  return shape.rotation * n;
}

}  // namespace dvp_bench
}  // namespace colmap
