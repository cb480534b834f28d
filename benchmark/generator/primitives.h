// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Analytic shapes: ray intersection and closest-surface queries.
//
// Intersection (for rendering) and the surface queries (for checking the
// ground truth) are written independently of each other, so the tests can
// use one to verify the other.
#pragma once

#include <Eigen/Core>

namespace colmap {
namespace dvp_bench {

enum class ShapeType {
  kBox,       // solid box; faces 0..5 = -x, +x, -y, +y, -z, +z (local)
  kRoom,      // the same box seen from inside; normals point inwards
  kQuad,      // two-sided rectangle in the local z = 0 plane; face 0
  kCylinder,  // solid, axis = local z; faces 0 = side, 1 = -z cap, 2 = +z cap
  kSphere,    // solid; face 0
};

const char* ShapeTypeName(ShapeType type);

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // unit length
};

struct Shape {
  ShapeType type = ShapeType::kBox;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  // World from local; its columns are the local axes in world coordinates.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  // kBox/kRoom: half extents; kQuad: (half width, half height, 0);
  // kCylinder: (radius, radius, half length); kSphere: (r, r, r).
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();

  static Shape Box(const Eigen::Vector3d& center,
                   const Eigen::Matrix3d& rotation,
                   const Eigen::Vector3d& half_size);
  static Shape Room(const Eigen::Vector3d& min_corner,
                    const Eigen::Vector3d& max_corner);
  static Shape Quad(const Eigen::Vector3d& center,
                    const Eigen::Matrix3d& rotation,
                    double half_width,
                    double half_height);
  static Shape Cylinder(const Eigen::Vector3d& center,
                        const Eigen::Matrix3d& rotation,
                        double radius,
                        double half_length);
  static Shape Sphere(const Eigen::Vector3d& center, double radius);

  int NumFaces() const;
  bool IsPlanarFace(int face) const;
  // Radius of a sphere about `center` enclosing the shape.
  double BoundingRadius() const;
  Eigen::Vector3d ToLocal(const Eigen::Vector3d& world) const {
    return rotation.transpose() * (world - center);
  }
  // Axis-aligned world bounding box.
  void WorldBounds(Eigen::Vector3d* min_corner,
                   Eigen::Vector3d* max_corner) const;
};

struct ShapeHit {
  double t = 0.0;
  int face = -1;
  // World normal of the surface at the hit: outward for solids, inward for
  // the room, and for quads the side that faces the ray.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

// Nearest intersection with t in (t_min, t_max). A solid whose inside holds
// the ray origin is not hit.
bool IntersectShape(const Shape& shape,
                    const Ray& ray,
                    double t_min,
                    double t_max,
                    ShapeHit* hit);

// Euclidean distance from `x` to the (bounded) surface patch `face`.
double DistanceToFace(const Shape& shape, int face, const Eigen::Vector3d& x);

// Surface normal of `face` at its point closest to `x`, with the same
// orientation convention as ShapeHit::normal (quads: local +z).
Eigen::Vector3d FaceNormal(const Shape& shape,
                           int face,
                           const Eigen::Vector3d& x);

}  // namespace dvp_bench
}  // namespace colmap
