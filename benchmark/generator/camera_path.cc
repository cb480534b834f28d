// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/camera_path.h"

#include "benchmark/generator/random.h"
#include "colmap/util/logging.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

namespace colmap {
namespace dvp_bench {
namespace {

constexpr int kMaxStationTries = 2000;
// Cameras keep this far from every object and wall, so no view starts with
// a surface right in front of the lens.
constexpr double kCameraClearance = 0.35;

Eigen::Matrix3d LookAt(const Eigen::Vector3d& center,
                       const Eigen::Vector3d& target,
                       const double roll) {
  const Eigen::Vector3d z = (target - center).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d r;
  r.row(0) = x;
  r.row(1) = y;
  r.row(2) = z;
  return Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
         r;
}

double DistanceToBox(const Eigen::Vector3d& p,
                     const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi) {
  return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
}

bool FreeCameraSpot(const Scene& scene, const Eigen::Vector3d& c) {
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(kCameraClearance);
  if ((c.array() < (scene.room_min + margin).array()).any() ||
      (c.array() > (scene.room_max - margin).array()).any()) {
    return false;
  }
  for (const SceneObject& object : scene.objects) {
    if (object.shape.type == ShapeType::kRoom) {
      continue;
    }
    Eigen::Vector3d lo, hi;
    object.shape.WorldBounds(&lo, &hi);
    if (DistanceToBox(c, lo, hi) < kCameraClearance) {
      return false;
    }
  }
  return true;
}

// The aim point is in view unless something other than its own object
// stands well in front of it.
bool SeesAim(const Scene& scene,
             const Eigen::Vector3d& c,
             const Eigen::Vector3d& aim,
             const std::string& object_name) {
  const Eigen::Vector3d delta = aim - c;
  const double distance = delta.norm();
  SurfacePoint surface;
  if (!scene.Trace(Ray{c, delta / distance}, 0.0, distance, &surface)) {
    return true;
  }
  return scene.objects[surface.object].name == object_name ||
         surface.t > distance - 0.3;
}

}  // namespace

CameraIntrinsics CameraIntrinsics::FromFov(const int width,
                                           const int height,
                                           const double fov_deg) {
  CameraIntrinsics camera;
  camera.width = width;
  camera.height = height;
  camera.fx = 0.5 * width / std::tan(0.5 * fov_deg * M_PI / 180.0);
  camera.fy = camera.fx;
  camera.cx = 0.5 * width;
  camera.cy = 0.5 * height;
  return camera;
}

Ray View::ImageRay(const CameraIntrinsics& camera,
                   const double x,
                   const double y,
                   double* depth_per_distance) const {
  const Eigen::Vector3d d_cam((x - camera.cx) / camera.fx,
                              (y - camera.cy) / camera.fy, 1.0);
  const double norm = d_cam.norm();
  if (depth_per_distance != nullptr) {
    *depth_per_distance = 1.0 / norm;
  }
  return Ray{Center(), rotation.transpose() * (d_cam / norm)};
}

bool View::Project(const CameraIntrinsics& camera,
                   const Eigen::Vector3d& world,
                   Eigen::Vector2d* xy,
                   double* depth) const {
  const Eigen::Vector3d p = rotation * world + translation;
  if (p.z() <= 1e-9) {
    return false;
  }
  *xy = Eigen::Vector2d(camera.fx * p.x() / p.z() + camera.cx,
                        camera.fy * p.y() / p.z() + camera.cy);
  *depth = p.z();
  return true;
}

std::string ViewName(const int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "view_%03d.png", index);
  return name;
}

namespace {

// Where one station stands and what it looks at.
struct StationSpot {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d aim = Eigen::Vector3d::Zero();
  // The object the station looks at; empty: no line-of-sight check.
  std::string object_name;
};

// walk and closeup: in front of an interest point.
StationSpot InterestSpot(const InterestPoint& interest,
                         const SceneOptions& options,
                         Rng* rng) {
  const bool tiny = options.preset == "tiny";
  const bool closeup = options.camera_path == "closeup";
  const double min_distance = closeup ? 1.0 : (tiny ? 2.0 : 2.2);
  const double max_distance = closeup ? 1.6 : (tiny ? 2.6 : 3.2);
  const double max_yaw =
      (closeup ? 20.0 : (tiny ? 25.0 : 35.0)) * M_PI / 180.0;
  const double yaw = rng->Uniform(-max_yaw, max_yaw);
  const Eigen::Vector3d dir =
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * interest.facing;
  StationSpot spot;
  spot.center = interest.aim + rng->Uniform(min_distance, max_distance) * dir;
  spot.center.z() = rng->Uniform(1.45, 1.7);
  spot.aim = interest.aim +
             rng->UniformVector(Eigen::Vector3d(-0.15, -0.15, -0.1),
                                Eigen::Vector3d(0.15, 0.15, 0.1));
  spot.object_name = interest.object_name;
  return spot;
}

// inward: from half a metre off a wall, across the room's middle.
StationSpot InwardSpot(const Scene& scene, Rng* rng) {
  const Eigen::Vector3d lo = scene.room_min;
  const Eigen::Vector3d hi = scene.room_max;
  const Eigen::Vector3d mid = 0.5 * (lo + hi);
  const int wall = rng->UniformInt(0, 3);
  const double d = rng->Uniform(0.45, 0.8);
  const double t = rng->Uniform(0.15, 0.85);
  StationSpot spot;
  spot.center = wall < 2 ? Eigen::Vector3d(wall == 0 ? lo.x() + d : hi.x() - d,
                                           lo.y() + t * (hi.y() - lo.y()), 0)
                         : Eigen::Vector3d(lo.x() + t * (hi.x() - lo.x()),
                                           wall == 2 ? lo.y() + d : hi.y() - d, 0);
  spot.center.z() = rng->Uniform(1.4, 1.7);
  spot.aim = mid + rng->UniformVector(Eigen::Vector3d(-0.8, -0.8, -0.5),
                                      Eigen::Vector3d(0.8, 0.8, -0.1));
  return spot;
}

// corridor: along the long (x) axis, alternately forward and back, looking
// diagonally at the walls.
StationSpot CorridorSpot(const Scene& scene,
                         const int station,
                         const int num_stations,
                         Rng* rng) {
  const Eigen::Vector3d lo = scene.room_min;
  const Eigen::Vector3d hi = scene.room_max;
  const double length = hi.x() - lo.x() - 1.6;
  const double forward = station % 2 == 0 ? 1.0 : -1.0;
  StationSpot spot;
  spot.center.x() =
      lo.x() + 0.8 + length * (station + rng->Uniform(0.0, 1.0)) / num_stations;
  spot.center.y() = 0.5 * (lo.y() + hi.y()) + rng->Uniform(-0.15, 0.15);
  spot.center.z() = rng->Uniform(1.45, 1.7);
  const double yaw = rng->Uniform(-30.0, 30.0) * M_PI / 180.0;
  const Eigen::Vector3d dir =
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
      (forward * Eigen::Vector3d::UnitX());
  spot.aim = spot.center + 3.0 * dir;
  spot.aim.z() = rng->Uniform(1.0, 1.4);
  return spot;
}

StationSpot DrawSpot(const Scene& scene,
                     const SceneOptions& options,
                     const InterestPoint& interest,
                     const int station,
                     const int num_stations,
                     Rng* rng) {
  if (options.camera_path == "inward") {
    return InwardSpot(scene, rng);
  }
  if (options.camera_path == "corridor") {
    return CorridorSpot(scene, station, num_stations, rng);
  }
  return InterestSpot(interest, options, rng);
}

// Side by side: nearest neighbours 0.3-0.42 m apart, the next ones twice
// that. False where a view would stand in an object or not see the aim.
bool PlaceStationGroup(const Scene& scene,
                       const StationSpot& spot,
                       const int station,
                       const int group,
                       Rng* rng,
                       std::vector<View>* candidates) {
  Eigen::Vector3d forward = spot.aim - spot.center;
  forward.z() = 0.0;
  forward.normalize();
  const Eigen::Vector3d lateral =
      forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const double spacing = rng->Uniform(0.3, 0.42);
  for (int k = 0; k < group; ++k) {
    const double offset = (k - 0.5 * (group - 1)) * spacing;
    const Eigen::Vector3d jitter = rng->UniformVector(
        Eigen::Vector3d(-0.04, -0.1, -0.08), Eigen::Vector3d(0.04, 0.1, 0.08));
    const Eigen::Vector3d c = spot.center + (offset + jitter.x()) * lateral +
                              jitter.y() * forward +
                              jitter.z() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d look = spot.aim + rng->UniformVector(-0.05, 0.05);
    const double roll = rng->Uniform(-2.0, 2.0) * M_PI / 180.0;
    if (!FreeCameraSpot(scene, c) ||
        (!spot.object_name.empty() &&
         !SeesAim(scene, c, look, spot.object_name))) {
      return false;
    }
    View view;
    view.station = station;
    view.rotation = LookAt(c, look, roll);
    view.translation = -view.rotation * c;
    candidates->push_back(view);
  }
  return true;
}

}  // namespace

std::vector<View> MakeCameraPath(const Scene& scene,
                                 const SceneOptions& options) {
  THROW_CHECK(!scene.interests.empty());
  Rng rng(options.seed, Stream::kCameras);

  // Walk around the room: visit the interest points in angular order.
  const Eigen::Vector3d room_center = 0.5 * (scene.room_min + scene.room_max);
  std::vector<InterestPoint> order = scene.interests;
  std::stable_sort(order.begin(), order.end(),
                   [&](const InterestPoint& a, const InterestPoint& b) {
                     const Eigen::Vector3d da = a.aim - room_center;
                     const Eigen::Vector3d db = b.aim - room_center;
                     return std::atan2(da.y(), da.x()) <
                            std::atan2(db.y(), db.x());
                   });
  const int num_interests = static_cast<int>(order.size());
  const int first = rng.UniformInt(0, num_interests - 1);

  // Groups of four on a walk; of three elsewhere, for more distinct stations.
  const int group_size = options.camera_path == "walk" ? 4 : 3;
  const int num_stations = std::max(1, options.num_views / group_size);
  std::vector<View> views;
  for (int station = 0; station < num_stations; ++station) {
    const int group = options.num_views / num_stations +
                      (station < options.num_views % num_stations ? 1 : 0);
    const InterestPoint& interest =
        order[(first + station * num_interests / num_stations) % num_interests];
    bool placed = false;
    for (int attempt = 0; attempt < kMaxStationTries && !placed; ++attempt) {
      const StationSpot spot =
          DrawSpot(scene, options, interest, station, num_stations, &rng);
      std::vector<View> candidates;
      if (PlaceStationGroup(scene, spot, station, group, &rng, &candidates)) {
        views.insert(views.end(), candidates.begin(), candidates.end());
        placed = true;
      }
    }
    if (!placed) {
      LOG(FATAL_THROW) << "Found no free camera station in front of "
                       << interest.object_name << " (preset "
                       << options.preset << ", camera path "
                       << options.camera_path << ", seed " << options.seed
                       << "); run again with another --seed or fewer "
                          "--num_views.";
    }
  }
  for (size_t i = 0; i < views.size(); ++i) {
    views[i].name = ViewName(static_cast<int>(i));
  }
  return views;
}

}  // namespace dvp_bench
}  // namespace colmap
