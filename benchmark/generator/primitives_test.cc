// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/primitives.h"

#include "benchmark/generator/random.h"

#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace colmap {
namespace dvp_bench {
namespace {

Eigen::Matrix3d RandomRotation(Rng* rng) {
  Eigen::Quaterniond q(rng->Normal(0, 1), rng->Normal(0, 1), rng->Normal(0, 1),
                       rng->Normal(0, 1));
  return q.normalized().toRotationMatrix();
}

// Point-in-solid test, written apart from the intersection code.
bool InsideSolid(const Shape& shape, const Eigen::Vector3d& world) {
  const Eigen::Vector3d p = shape.ToLocal(world);
  const Eigen::Vector3d& h = shape.half_size;
  switch (shape.type) {
    case ShapeType::kBox:
      return (p.cwiseAbs().array() < h.array()).all();
    case ShapeType::kCylinder:
      return std::hypot(p.x(), p.y()) < h.x() && std::abs(p.z()) < h.z();
    case ShapeType::kSphere:
      return p.norm() < h.x();
    default:
      return false;
  }
}

std::vector<Shape> TestShapes(Rng* rng) {
  return {
      Shape::Box(Eigen::Vector3d(0.1, -0.2, 0.3), RandomRotation(rng),
                 Eigen::Vector3d(0.4, 0.2, 0.7)),
      Shape::Quad(Eigen::Vector3d(-0.1, 0.2, 0.0), RandomRotation(rng), 0.5,
                  0.3),
      Shape::Cylinder(Eigen::Vector3d(0.0, 0.1, -0.1), RandomRotation(rng),
                      0.25, 0.6),
      Shape::Sphere(Eigen::Vector3d(0.2, 0.0, 0.1), 0.45),
  };
}

// Intersection and the closest-surface queries are separate code; a hit
// must lie on the face it reports, with the normal that face has there.
TEST(Primitives, HitsLieOnTheirFaceWithItsNormal) {
  Rng rng(7, Stream::kLayout);
  for (const Shape& shape : TestShapes(&rng)) {
    int num_hits = 0;
    for (int i = 0; i < 4000; ++i) {
      const Eigen::Vector3d origin =
          shape.center + 3.0 * Eigen::Vector3d(rng.Normal(0, 1),
                                               rng.Normal(0, 1),
                                               rng.Normal(0, 1))
                                   .normalized();
      const Eigen::Vector3d target =
          shape.center + 0.5 * Eigen::Vector3d(rng.Uniform(-1, 1),
                                               rng.Uniform(-1, 1),
                                               rng.Uniform(-1, 1));
      const Ray ray{origin, (target - origin).normalized()};
      ShapeHit hit;
      if (!IntersectShape(shape, ray, 0.0, 1e9, &hit)) {
        continue;
      }
      ++num_hits;
      const Eigen::Vector3d p = ray.origin + hit.t * ray.direction;
      ASSERT_LT(DistanceToFace(shape, hit.face, p), 1e-9)
          << ShapeTypeName(shape.type) << " face " << hit.face;
      Eigen::Vector3d expected = FaceNormal(shape, hit.face, p);
      if (shape.type == ShapeType::kQuad && expected.dot(ray.direction) > 0) {
        expected = -expected;
      }
      ASSERT_GT(hit.normal.dot(expected), 1.0 - 1e-9);
      // Seen from outside, the surface faces the ray.
      ASSERT_LT(hit.normal.dot(ray.direction), 0.0);
      // The hit is where the ray enters the solid: the first crossing.
      if (shape.type != ShapeType::kQuad) {
        for (double s = 0.0; s < hit.t - 1e-6; s += hit.t / 50.0) {
          ASSERT_FALSE(InsideSolid(shape, ray.origin + s * ray.direction));
        }
        ASSERT_TRUE(
            InsideSolid(shape, ray.origin + (hit.t + 1e-6) * ray.direction));
      }
    }
    EXPECT_GT(num_hits, 1000) << ShapeTypeName(shape.type);
  }
}

TEST(Primitives, RaysLeavingTheRoomHitItsInsideFaces) {
  const Shape room =
      Shape::Room(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4.0, 3.0, 2.5));
  Rng rng(11, Stream::kLayout);
  std::vector<int> face_count(6, 0);
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d origin(rng.Uniform(0.2, 3.8), rng.Uniform(0.2, 2.8),
                                 rng.Uniform(0.2, 2.3));
    const Ray ray{origin, Eigen::Vector3d(rng.Normal(0, 1), rng.Normal(0, 1),
                                          rng.Normal(0, 1))
                              .normalized()};
    ShapeHit hit;
    ASSERT_TRUE(IntersectShape(room, ray, 0.0, 1e9, &hit));
    const Eigen::Vector3d p = ray.origin + hit.t * ray.direction;
    ASSERT_LT(DistanceToFace(room, hit.face, p), 1e-9);
    ASSERT_GT(hit.normal.dot(FaceNormal(room, hit.face, p)), 1.0 - 1e-12);
    ASSERT_LT(hit.normal.dot(ray.direction), 0.0);
    ++face_count[hit.face];
  }
  for (int f = 0; f < 6; ++f) {
    EXPECT_GT(face_count[f], 50) << "face " << f;
  }
}

TEST(Primitives, SolidsAreNotHitFromInside) {
  const Shape box = Shape::Box(Eigen::Vector3d::Zero(),
                               Eigen::Matrix3d::Identity(),
                               Eigen::Vector3d(1, 1, 1));
  ShapeHit hit;
  EXPECT_FALSE(IntersectShape(box, Ray{Eigen::Vector3d(0.2, 0.1, 0.0),
                                       Eigen::Vector3d::UnitX()},
                              0.0, 1e9, &hit));
  EXPECT_TRUE(IntersectShape(box, Ray{Eigen::Vector3d(-3, 0.1, 0.0),
                                      Eigen::Vector3d::UnitX()},
                             0.0, 1e9, &hit));
  EXPECT_NEAR(hit.t, 2.0, 1e-12);
  EXPECT_EQ(hit.face, 0);
  // t_max bounds the search.
  EXPECT_FALSE(IntersectShape(box, Ray{Eigen::Vector3d(-3, 0.1, 0.0),
                                       Eigen::Vector3d::UnitX()},
                              0.0, 1.9, &hit));
}

}  // namespace
}  // namespace dvp_bench
}  // namespace colmap
