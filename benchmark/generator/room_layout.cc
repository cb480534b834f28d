// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/room_layout.h"

#include "benchmark/generator/random.h"
#include "colmap/util/logging.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace colmap {
namespace dvp_bench {
namespace {

// Posters stand off their wall by this much, so that the two surfaces never
// meet in the depth test.
constexpr double kPosterOffset = 0.004;
constexpr int kMaxPlacementTries = 400;

Eigen::Matrix3d RotZ(const double angle) {
  Eigen::Matrix3d r;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

struct Wall {
  int index = 0;
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();     // at floor level
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // into the room
  Eigen::Vector3d along = Eigen::Vector3d::Zero();   // normal x up
  double length = 0.0;
};

struct Rect2 {
  Eigen::Vector2d min;
  Eigen::Vector2d max;
  bool Overlaps(const Rect2& other) const {
    return min.x() < other.max.x() && other.min.x() < max.x() &&
           min.y() < other.max.y() && other.min.y() < max.y();
  }
};

// A stretch of wall that posters must keep clear of, up to a height.
struct WallObstacle {
  int wall = 0;
  double s_min = 0.0;
  double s_max = 0.0;
  double z_max = 0.0;
};

// Where furniture stands along a wall.
struct Anchor {
  int wall = 0;
  double s = 0.0;
};

struct PosterSpan {
  int wall = 0;
  double s_min = 0.0;
  double s_max = 0.0;
};

class RoomBuilder {
 public:
  explicit RoomBuilder(const SceneOptions& options)
      : options_(options), rng_(options.seed, Stream::kLayout) {}

  Scene Build() {
    if (options_.layout == "tiny") {
      BuildTiny();
    } else if (options_.layout == "corridor") {
      BuildCorridor();
    } else if (options_.layout == "sparse") {
      BuildSparse();
    } else {
      BuildFurnished(options_.preset == "large");
    }
    return std::move(scene_);
  }

 private:
  void BuildTiny() {
    MakeRoom(rng_.UniformVector(Eigen::Vector3d(4.0, 3.4, 2.5),
                                Eigen::Vector3d(4.4, 3.8, 2.5)));
    const Wall back = GetWall(3);
    const double box_s = rng_.Uniform(-0.3, 0.3);
    const int box = AddWallBox("box_0", back, box_s, 0.70, 0.50, 0.60,
                               rng_.Uniform(-0.15, 0.15), 0.08);
    AddSphereOn(box, "sphere_0");
    const double side = rng_.Uniform() < 0.5 ? -1.0 : 1.0;
    const double poster_s = box_s + side * rng_.Uniform(0.85, 1.05);
    const double poster_z = rng_.Uniform(1.3, 1.5);
    AddPoster("poster_0", back, poster_s, poster_z, 0.30, 0.24);
    const double ramp_s = box_s - side * rng_.Uniform(0.95, 1.1);
    const double ramp_tilt = rng_.Uniform(45.0, 55.0) * M_PI / 180.0;
    THROW_CHECK(TryAddRamp("ramp", back, ramp_s, 0.9, 0.45, ramp_tilt));
    // All tiny views look at the box, so each sees every textured object.
    scene_.interests.clear();
    Interest(box, 0.8, back.normal);
    // Light off to the poster's side, so the box and the ramp throw their
    // shadows sideways onto the visible floor and wall.
    const double light_s = box_s + side * rng_.Uniform(0.9, 1.2);
    const double light_d = rng_.Uniform(1.1, 1.5);
    SetLight(WallPoint(back, light_s, light_d, scene_.room_max.z() - 0.4));
  }

  void BuildFurnished(const bool large) {
    if (large) {
      MakeRoom(rng_.UniformVector(Eigen::Vector3d(6.5, 5.5, 2.8),
                                  Eigen::Vector3d(7.5, 6.5, 2.8)));
    } else {
      MakeRoom(rng_.UniformVector(Eigen::Vector3d(5.6, 4.6, 2.6),
                                  Eigen::Vector3d(6.4, 5.4, 2.8)));
    }
    const int num_boxes = large ? 4 : 3;
    const int num_posters = large ? 5 : 3;
    const int num_spheres = large ? 2 : 1;
    const int wall0 = rng_.UniformInt(0, 3);

    PlaceTable(GetWall(wall0));
    std::vector<int> boxes;
    for (int i = 0; i < num_boxes; ++i) {
      boxes.push_back(PlaceWallBox(i, GetWall((wall0 + 1 + i) % 4)));
    }
    for (int i = 0; i < num_spheres; ++i) {
      AddSphereOn(boxes[i], "sphere_" + std::to_string(i));
    }
    PlaceRamp(GetWall((wall0 + 2) % 4));
    PlacePole(GetWall((wall0 + 3) % 4));
    PlaceColumn();
    for (int i = 0; i < num_posters; ++i) {
      PlacePoster(i, anchors_[i % anchors_.size()]);
    }
    SetCentralLight();
  }

  // A nearly bare room: what PatchMatch must solve from the walls alone,
  // plus the cases where planar priors can hurt (a sphere and a cylinder
  // resting on a table, a board standing in front of a plain wall, the
  // table's shadow on the floor).
  void BuildSparse() {
    MakeRoom(rng_.UniformVector(Eigen::Vector3d(5.0, 4.2, 2.6),
                                Eigen::Vector3d(6.0, 5.0, 2.7)));
    const int wall0 = rng_.UniformInt(0, 3);
    const int table = PlaceTable(GetWall(wall0));
    AddCurvedObjectsOn(table);
    PlaceStandingBoard(GetWall((wall0 + 1) % 4));
    const Wall poster_wall = GetWall((wall0 + 2) % 4);
    const double s = rng_.Uniform(-0.25, 0.25) * poster_wall.length;
    PlacePoster(0, {poster_wall.index, s});
    PosterInterest(poster_wall);
    SetCentralLight();
  }

  // A long narrow room seen along its axis: posters on both long walls, one
  // box, and a board standing in front of the far wall.
  void BuildCorridor() {
    MakeRoom(rng_.UniformVector(Eigen::Vector3d(7.5, 2.6, 2.5),
                                Eigen::Vector3d(8.5, 2.9, 2.6)));
    const int side = rng_.UniformInt(2, 3);
    PlaceWallBox(0, GetWall(side));
    PlaceStandingBoard(GetWall(1));
    for (int i = 0; i < 4; ++i) {
      const Wall wall = GetWall(2 + (i % 2));
      const double s = (i < 2 ? -0.25 : 0.25) * wall.length +
                       rng_.Uniform(-0.5, 0.5);
      PlacePoster(i, {wall.index, s});
    }
    SetCentralLight();
  }

  void SetCentralLight() {
    const Eigen::Vector3d& lo = scene_.room_min;
    const Eigen::Vector3d& hi = scene_.room_max;
    Eigen::Vector3d light = lo + (hi - lo).cwiseProduct(rng_.UniformVector(
                                     Eigen::Vector3d(0.35, 0.35, 0.0),
                                     Eigen::Vector3d(0.65, 0.65, 0.0)));
    light.z() = hi.z() - 0.45;
    SetLight(light);
  }

  // A position along the wall, uniform between its ends less `margin`.
  double AlongWall(const Wall& wall, const double margin) {
    return rng_.Uniform(-0.5 * wall.length + margin, 0.5 * wall.length - margin);
  }

  // As AlongWall; false, and nothing drawn, where the wall is shorter than
  // twice the margin.
  bool DrawAlongWall(const Wall& wall, const double margin, double* s) {
    if (wall.length < 2.0 * margin) {
      return false;
    }
    *s = AlongWall(wall, margin);
    return true;
  }

  // A textured board on the floor, well in front of a plain wall: a large
  // depth jump whose background has no texture.
  void PlaceStandingBoard(const Wall& wall) {
    for (int attempt = 0; attempt < kMaxPlacementTries; ++attempt) {
      const double width = rng_.Uniform(0.7, 1.0);
      const double height = rng_.Uniform(1.0, 1.4);
      const double d = rng_.Uniform(0.6, 1.0);
      const double margin = 0.5 * width + 0.3;
      double s;
      if (!DrawAlongWall(wall, margin, &s)) {
        continue;
      }
      const Shape shape = Shape::Box(
          WallPoint(wall, s, d, 0.5 * height),
          WallFrame(wall, rng_.Uniform(-0.25, 0.25)),
          0.5 * Eigen::Vector3d(width, 0.03, height));
      if (!Reserve(shape)) {
        continue;
      }
      const int board = Add("standing_board", "furniture", shape,
                            AddMaterial(TexturedMaterial("standing_board")));
      Interest(board, 0.8, wall.normal);
      return;
    }
    PlacementFailed("the standing board");
  }

  // A sphere and a cylinder resting on the table top.
  void AddCurvedObjectsOn(const int table) {
    const Shape& top = scene_.objects[table].shape;
    const Eigen::Vector3d surface =
        top.center + top.rotation.col(2) * top.half_size.z();
    const double radius = rng_.Uniform(0.12, 0.17);
    const double sphere_x = rng_.Uniform(0.2, 0.5) * top.half_size.x();
    Add("table_sphere", "curved",
        Shape::Sphere(surface + top.rotation.col(0) * sphere_x +
                          Eigen::Vector3d(0, 0, radius),
                      radius),
        AddMaterial(TexturedMaterial("table_sphere")));
    const double can_radius = rng_.Uniform(0.06, 0.09);
    const double can_half_height = rng_.Uniform(0.1, 0.15);
    const double can_x = -rng_.Uniform(0.3, 0.6) * top.half_size.x();
    Add("table_cylinder", "curved",
        Shape::Cylinder(surface + top.rotation.col(0) * can_x +
                            Eigen::Vector3d(0, 0, can_half_height),
                        Eigen::Matrix3d::Identity(), can_radius,
                        can_half_height),
        AddMaterial(TexturedMaterial("table_cylinder")));
  }

  // The last poster on `wall` as a place to look at: views of it see
  // mostly plain wall.
  void PosterInterest(const Wall& wall) {
    const SceneObject& poster = scene_.objects.back();
    InterestPoint interest;
    interest.object_name = poster.name;
    interest.aim = poster.shape.center;
    interest.facing = wall.normal;
    scene_.interests.push_back(interest);
  }

  void MakeRoom(const Eigen::Vector3d& size) {
    scene_.room_min = Eigen::Vector3d::Zero();
    scene_.room_max = size;
    const double jitter = rng_.Uniform(0.96, 1.04);
    const int wall = AddMaterial(PlainMaterial(
        "wall_paint", Eigen::Vector3d(0.80, 0.78, 0.74) * jitter));
    const int floor = AddMaterial(
        PlainMaterial("floor", Eigen::Vector3d(0.46, 0.41, 0.36) * jitter));
    const int ceiling = AddMaterial(
        PlainMaterial("ceiling_paint", Eigen::Vector3d(0.86, 0.86, 0.85)));
    SceneObject room;
    room.name = "room";
    room.role = "room";
    room.shape = Shape::Room(scene_.room_min, scene_.room_max);
    room.face_materials = {wall, wall, wall, wall, floor, ceiling};
    scene_.AddObject(std::move(room));
  }

  // Walls 0..3 are the room faces -x, +x, -y, +y.
  Wall GetWall(const int index) const {
    const Eigen::Vector3d& hi = scene_.room_max;
    Wall wall;
    wall.index = index;
    switch (index) {
      case 0:
        wall.mid = Eigen::Vector3d(0.0, 0.5 * hi.y(), 0.0);
        wall.normal = Eigen::Vector3d::UnitX();
        wall.length = hi.y();
        break;
      case 1:
        wall.mid = Eigen::Vector3d(hi.x(), 0.5 * hi.y(), 0.0);
        wall.normal = -Eigen::Vector3d::UnitX();
        wall.length = hi.y();
        break;
      case 2:
        wall.mid = Eigen::Vector3d(0.5 * hi.x(), 0.0, 0.0);
        wall.normal = Eigen::Vector3d::UnitY();
        wall.length = hi.x();
        break;
      default:
        wall.mid = Eigen::Vector3d(0.5 * hi.x(), hi.y(), 0.0);
        wall.normal = -Eigen::Vector3d::UnitY();
        wall.length = hi.x();
        break;
    }
    wall.along = wall.normal.cross(Eigen::Vector3d::UnitZ());
    return wall;
  }

  static Eigen::Vector3d WallPoint(const Wall& wall,
                                   const double s,
                                   const double d,
                                   const double z) {
    return wall.mid + s * wall.along + d * wall.normal + z * Eigen::Vector3d::UnitZ();
  }

  // Local x along the wall, local y into the room, local z up; proper.
  static Eigen::Matrix3d WallFrame(const Wall& wall, const double yaw) {
    Eigen::Matrix3d frame;
    frame.col(0) = wall.along;
    frame.col(1) = wall.normal;
    frame.col(2) = Eigen::Vector3d::UnitZ();
    return RotZ(yaw) * frame;
  }

  int AddMaterial(Material material) {
    material.seed = Hash(options_.seed, static_cast<uint64_t>(Stream::kTextures),
                         scene_.materials.size());
    scene_.materials.push_back(std::move(material));
    return static_cast<int>(scene_.materials.size()) - 1;
  }

  Material PlainMaterial(const std::string& name,
                         const Eigen::Vector3d& color) const {
    Material m;
    m.name = name;
    m.pattern = Pattern::kPlain;
    m.color_a = color;
    m.amplitude = options_.texture_strength;
    m.textureless = true;
    return m;
  }

  Eigen::Vector3d RandomColor(const double lo, const double hi) {
    return rng_.UniformVector(lo, hi);
  }

  Material TexturedMaterial(const std::string& name) {
    Material m;
    m.name = name;
    const int kind = rng_.UniformInt(0, 2);
    m.color_a = RandomColor(0.05, 0.35);
    m.color_b = RandomColor(0.55, 0.92);
    m.amplitude = rng_.Uniform(0.2, 0.35);
    if (kind == 0) {
      m.pattern = Pattern::kNoise;
      m.period = rng_.Uniform(0.10, 0.22);
    } else if (kind == 1) {
      m.pattern = Pattern::kWood;
      m.period = rng_.Uniform(0.025, 0.05);
    } else {
      m.pattern = Pattern::kTiles;
      m.period = rng_.Uniform(0.05, 0.10);
    }
    return m;
  }

  Material PosterMaterial(const std::string& name,
                          const double half_width,
                          const double half_height) {
    Material m;
    m.name = name;
    m.pattern = Pattern::kPoster;
    m.color_a = RandomColor(0.3, 0.9);
    m.period = 0.06;
    m.amplitude = 0.3;
    const int num_shapes = rng_.UniformInt(18, 32);
    for (int i = 0; i < num_shapes; ++i) {
      PosterShape shape;
      shape.kind = static_cast<PosterShape::Kind>(rng_.UniformInt(0, 2));
      shape.center.x() = rng_.Uniform(-half_width, half_width);
      shape.center.y() = rng_.Uniform(-half_height, half_height);
      const double scale = std::min(half_width, half_height);
      shape.half_size.x() = rng_.Uniform(0.05, 0.35) * scale;
      shape.half_size.y() = rng_.Uniform(0.05, 0.35) * scale;
      shape.color = RandomColor(0.03, 0.9);
      m.shapes.push_back(shape);
    }
    return m;
  }

  Rect2 Footprint(const Shape& shape, const double clearance) const {
    Eigen::Vector3d lo, hi;
    shape.WorldBounds(&lo, &hi);
    return {lo.head<2>() - Eigen::Vector2d::Constant(clearance),
            hi.head<2>() + Eigen::Vector2d::Constant(clearance)};
  }

  // Things may touch the walls (the ramp leans on one), hence the tolerance.
  bool InsideRoom(const Rect2& rect) const {
    constexpr double kTolerance = 1e-3;
    return rect.min.x() >= scene_.room_min.x() - kTolerance &&
           rect.min.y() >= scene_.room_min.y() - kTolerance &&
           rect.max.x() <= scene_.room_max.x() + kTolerance &&
           rect.max.y() <= scene_.room_max.y() + kTolerance;
  }

  // Claims the floor area of `shape` if nothing stands there yet.
  bool Reserve(const Shape& shape) {
    const Rect2 rect = Footprint(shape, 0.08);
    for (const Rect2& other : footprints_) {
      if (rect.Overlaps(other)) {
        return false;
      }
    }
    const Rect2 tight = Footprint(shape, 0.0);
    if (!InsideRoom(tight)) {
      return false;
    }
    footprints_.push_back(rect);
    return true;
  }

  int Add(const std::string& name,
          const std::string& role,
          const Shape& shape,
          const int material) {
    SceneObject object;
    object.name = name;
    object.role = role;
    object.shape = shape;
    object.face_materials.assign(shape.NumFaces(), material);
    scene_.AddObject(std::move(object));
    return static_cast<int>(scene_.objects.size()) - 1;
  }

  [[noreturn]] void PlacementFailed(const std::string& what) const {
    LOG(FATAL_THROW) << "Could not place " << what << " in the "
                     << options_.preset << " room for seed " << options_.seed
                     << "; run again with another --seed.";
    throw;  // unreachable: LOG(FATAL_THROW) throws
  }

  // Box standing on the floor with its back `gap` from the wall.
  int AddWallBox(const std::string& name,
                 const Wall& wall,
                 const double s,
                 const double size_along,
                 const double size_depth,
                 const double size_up,
                 const double yaw,
                 const double gap) {
    const Eigen::Vector3d center =
        WallPoint(wall, s, gap + 0.5 * size_depth, 0.5 * size_up);
    const Shape shape = Shape::Box(
        center, WallFrame(wall, yaw),
        0.5 * Eigen::Vector3d(size_along, size_depth, size_up));
    THROW_CHECK(Reserve(shape)) << name;
    return Add(name, "furniture", shape, AddMaterial(TexturedMaterial(name)));
  }

  int PlaceWallBox(const int index, const Wall& wall) {
    const std::string name = "box_" + std::to_string(index);
    for (int attempt = 0; attempt < kMaxPlacementTries; ++attempt) {
      const double sx = rng_.Uniform(0.5, 1.0);
      const double sy = rng_.Uniform(0.35, 0.6);
      const double sz = rng_.Uniform(0.45, 1.3);
      const double margin = 0.5 * sx + 0.2;
      double s;
      if (!DrawAlongWall(wall, margin, &s)) {
        continue;
      }
      const double gap = rng_.Uniform(0.03, 0.25);
      const double yaw = rng_.Uniform(-0.2, 0.2);
      const Shape shape = Shape::Box(
          WallPoint(wall, s, gap + 0.5 * sy, 0.5 * sz), WallFrame(wall, yaw),
          0.5 * Eigen::Vector3d(sx, sy, sz));
      if (!Reserve(shape)) {
        continue;
      }
      const int object =
          Add(name, "furniture", shape, AddMaterial(TexturedMaterial(name)));
      Interest(object, std::clamp(sz, 0.9, 1.1), wall.normal);
      anchors_.push_back({wall.index, s});
      return object;
    }
    PlacementFailed(name);
  }

  void AddSphereOn(const int box, const std::string& name) {
    const Shape& base = scene_.objects[box].shape;
    const double radius =
        std::min(0.22, 0.8 * std::min(base.half_size.x(), base.half_size.y()));
    const Eigen::Vector3d top =
        base.center + base.rotation.col(2) * base.half_size.z();
    // Resting on the top face; the contact point is a single point.
    Add(name, "curved", Shape::Sphere(top + Eigen::Vector3d(0, 0, radius), radius),
        AddMaterial(TexturedMaterial(name)));
  }

  void AddPoster(const std::string& name,
                 const Wall& wall,
                 const double s,
                 const double z,
                 const double half_width,
                 const double half_height) {
    Eigen::Matrix3d frame;
    // Local x along the wall, local y up, local z (the normal) into the
    // room; x = -along keeps the frame right-handed.
    frame.col(0) = -wall.along;
    frame.col(1) = Eigen::Vector3d::UnitZ();
    frame.col(2) = wall.normal;
    THROW_CHECK_GT(frame.determinant(), 0.0);
    const int material =
        AddMaterial(PosterMaterial(name, half_width, half_height));
    Add(name, "poster",
        Shape::Quad(WallPoint(wall, s, kPosterOffset, z), frame, half_width,
                    half_height),
        material);
    poster_spans_.push_back({wall.index, s - half_width, s + half_width});
  }

  // Posters hang above furniture where they can, as in real rooms, so the
  // views at the furniture see them too.
  void PlacePoster(const int index, const Anchor& anchor) {
    const std::string name = "poster_" + std::to_string(index);
    const Wall wall = GetWall(anchor.wall);
    for (int attempt = 0; attempt < kMaxPlacementTries; ++attempt) {
      const double hw = rng_.Uniform(0.25, 0.45);
      const double hh = rng_.Uniform(0.2, 0.38);
      const double z = rng_.Uniform(1.35, 1.75);
      const double margin = hw + 0.2;
      if (wall.length < 2.0 * margin) {
        continue;
      }
      const double s = attempt < kMaxPlacementTries / 2
                           ? anchor.s + rng_.Uniform(-0.5, 0.5)
                           : AlongWall(wall, margin);
      bool free = std::abs(s) <= 0.5 * wall.length - margin &&
                  z + hh < scene_.room_max.z() - 0.1;
      for (const PosterSpan& span : poster_spans_) {
        if (span.wall == wall.index && s - hw < span.s_max + 0.15 &&
            span.s_min - 0.15 < s + hw) {
          free = false;
        }
      }
      for (const WallObstacle& obstacle : wall_obstacles_) {
        if (obstacle.wall == wall.index && s - hw < obstacle.s_max &&
            obstacle.s_min < s + hw && z - hh < obstacle.z_max + 0.05) {
          free = false;
        }
      }
      if (!free) {
        continue;
      }
      AddPoster(name, wall, s, z, hw, hh);
      return;
    }
    PlacementFailed(name);
  }

  // A board leaning against the wall at `tilt` from the floor. Returns false
  // (adding nothing) where its floor area is taken.
  bool TryAddRamp(const std::string& name,
                  const Wall& wall,
                  const double s,
                  const double length,
                  const double width,
                  const double tilt) {
    const double thickness = 0.025;
    Eigen::Matrix3d frame;
    frame.col(0) = wall.along;
    // Up the slope, towards the wall.
    frame.col(1) = (-std::cos(tilt) * wall.normal +
                    std::sin(tilt) * Eigen::Vector3d::UnitZ());
    // along x slope points down into the wall: the board's back side.
    frame.col(2) = frame.col(0).cross(frame.col(1));
    // The back face's lower edge rests on the floor and its upper edge on
    // the wall; the centre is half a thickness in front of that line.
    const Eigen::Vector3d center =
        WallPoint(wall, s, 0.5 * length * std::cos(tilt),
                  0.5 * length * std::sin(tilt)) -
        0.5 * thickness * frame.col(2);
    const Shape shape = Shape::Box(
        center, frame, 0.5 * Eigen::Vector3d(width, length, thickness));
    if (!Reserve(shape)) {
      return false;
    }
    const int object =
        Add(name, "slanted", shape, AddMaterial(TexturedMaterial(name)));
    wall_obstacles_.push_back({wall.index, s - 0.5 * width - 0.05,
                               s + 0.5 * width + 0.05,
                               length * std::sin(tilt) + 0.05});
    Interest(object, 0.9, wall.normal);
    return true;
  }

  void PlaceRamp(const Wall& wall) {
    for (int attempt = 0; attempt < kMaxPlacementTries; ++attempt) {
      const double length = rng_.Uniform(1.0, 1.2);
      const double width = rng_.Uniform(0.5, 0.7);
      const double tilt = rng_.Uniform(35.0, 55.0) * M_PI / 180.0;
      const double margin = 0.5 * width + 0.2;
      const double s = AlongWall(wall, margin);
      if (TryAddRamp("ramp", wall, s, length, width, tilt)) {
        return;
      }
    }
    PlacementFailed("the ramp");
  }

  int PlaceTable(const Wall& wall) {
    for (int attempt = 0; attempt < kMaxPlacementTries; ++attempt) {
      const double sx = rng_.Uniform(1.0, 1.4);
      const double sy = rng_.Uniform(0.6, 0.8);
      const double height = 0.75;
      const double top_thickness = 0.04;
      const double margin = 0.5 * sx + 0.3;
      const double s = AlongWall(wall, margin);
      // Far enough from the wall that the wall shows between the legs.
      const double gap = rng_.Uniform(0.25, 0.6);
      const Eigen::Matrix3d frame = WallFrame(wall, rng_.Uniform(-0.1, 0.1));
      const Eigen::Vector3d base = WallPoint(wall, s, gap + 0.5 * sy, 0.0);
      const Shape top = Shape::Box(
          base + Eigen::Vector3d(0, 0, height - 0.5 * top_thickness), frame,
          0.5 * Eigen::Vector3d(sx, sy, top_thickness));
      if (!Reserve(top)) {
        continue;
      }
      const int table = Add("table_top", "furniture", top,
                            AddMaterial(TexturedMaterial("table_top")));
      const int leg_material = AddMaterial(TexturedMaterial("table_legs"));
      const double leg = 0.035;
      const double leg_height = height - top_thickness;
      for (int i = 0; i < 4; ++i) {
        const double lx = (i & 1 ? 1.0 : -1.0) * (0.5 * sx - 0.06);
        const double ly = (i & 2 ? 1.0 : -1.0) * (0.5 * sy - 0.06);
        const Eigen::Vector3d center =
            base + frame * Eigen::Vector3d(lx, ly, 0.5 * leg_height);
        Add("table_leg_" + std::to_string(i), "thin",
            Shape::Box(center, frame,
                       0.5 * Eigen::Vector3d(leg, leg, leg_height)),
            leg_material);
      }
      // Something standing on the table: an occluder in front of the wall.
      const double ix = rng_.Uniform(0.15, 0.3);
      const double iy = rng_.Uniform(0.1, 0.25);
      const double iz = rng_.Uniform(0.08, 0.22);
      const double item_x = rng_.Uniform(-0.3, 0.3) * (sx - ix);
      const double item_y = rng_.Uniform(-0.3, 0.3) * (sy - iy);
      const double item_yaw = rng_.Uniform(-0.6, 0.6);
      const Eigen::Vector3d item_center =
          base + frame * Eigen::Vector3d(item_x, item_y, height + 0.5 * iz);
      const int item_material = AddMaterial(TexturedMaterial("table_item"));
      Add("table_item", "furniture",
          Shape::Box(item_center, frame * RotZ(item_yaw),
                     0.5 * Eigen::Vector3d(ix, iy, iz)),
          item_material);
      Interest(table, 0.9, wall.normal);
      anchors_.push_back({wall.index, s});
      return table;
    }
    PlacementFailed("the table");
  }

  void PlacePole(const Wall& wall) {
    for (int attempt = 0; attempt < kMaxPlacementTries; ++attempt) {
      const double s = rng_.Uniform(-0.5 * wall.length + 0.4,
                                    0.5 * wall.length - 0.4);
      const double d = rng_.Uniform(0.3, 0.6);
      const double height = rng_.Uniform(1.5, 1.8);
      const Eigen::Vector3d foot = WallPoint(wall, s, d, 0.0);
      const Shape base = Shape::Cylinder(foot + Eigen::Vector3d(0, 0, 0.01),
                                         Eigen::Matrix3d::Identity(), 0.14,
                                         0.01);
      if (!Reserve(base)) {
        continue;
      }
      const int material = AddMaterial(TexturedMaterial("pole"));
      Add("pole_base", "furniture", base, material);
      const int pole = Add(
          "pole", "thin",
          Shape::Cylinder(foot + Eigen::Vector3d(0, 0, 0.02 + 0.5 * height),
                          Eigen::Matrix3d::Identity(), 0.016, 0.5 * height),
          material);
      Interest(pole, 1.0, wall.normal);
      return;
    }
    PlacementFailed("the pole");
  }

  void PlaceColumn() {
    const Eigen::Vector3d& hi = scene_.room_max;
    for (int attempt = 0; attempt < kMaxPlacementTries; ++attempt) {
      const double radius = rng_.Uniform(0.15, 0.22);
      const Wall wall = GetWall(rng_.UniformInt(0, 3));
      const double d = rng_.Uniform(0.5, 1.0) + radius;
      const double s = rng_.Uniform(-0.5 * wall.length + 0.8,
                                    0.5 * wall.length - 0.8);
      const Eigen::Vector3d foot = WallPoint(wall, s, d, 0.0);
      // Floor to ceiling; its caps sit inside the floor and the ceiling.
      const Shape shape = Shape::Cylinder(
          foot + Eigen::Vector3d(0, 0, 0.5 * hi.z()),
          Eigen::Matrix3d::Identity(), radius, 0.5 * hi.z() + 0.01);
      if (!Reserve(shape)) {
        continue;
      }
      const int column =
          Add("column", "curved", shape, AddMaterial(TexturedMaterial("column")));
      Eigen::Vector3d to_center = 0.5 * (scene_.room_min + hi) - foot;
      to_center.z() = 0.0;
      Interest(column, 1.1, to_center.normalized());
      return;
    }
    PlacementFailed("the column");
  }

  void Interest(const int object,
                const double aim_height,
                const Eigen::Vector3d& facing) {
    InterestPoint interest;
    interest.object_name = scene_.objects[object].name;
    interest.aim = scene_.objects[object].shape.center;
    interest.aim.z() = aim_height;
    interest.facing = facing;
    scene_.interests.push_back(interest);
  }

  void SetLight(const Eigen::Vector3d& position) {
    const Eigen::Vector3d extent = scene_.room_max - scene_.room_min;
    scene_.light.position = position;
    scene_.light.falloff_radius = 0.8;
    scene_.light.ambient = options_.ambient;
    // About 0.7 irradiance on a wall half a room away.
    scene_.light.intensity =
        0.9 * (0.25 * (extent.x() * extent.x() + extent.y() * extent.y()) +
               scene_.light.falloff_radius * scene_.light.falloff_radius);
  }

  SceneOptions options_;
  Rng rng_;
  Scene scene_;
  std::vector<Rect2> footprints_;
  std::vector<PosterSpan> poster_spans_;
  std::vector<Anchor> anchors_;
  std::vector<WallObstacle> wall_obstacles_;
};

}  // namespace

Scene BuildRoomScene(const SceneOptions& options) {
  return RoomBuilder(options).Build();
}

}  // namespace dvp_bench
}  // namespace colmap
