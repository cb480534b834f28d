// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/scene_json.h"

#include "benchmark/generator/json_writer.h"

#include <Eigen/Geometry>

namespace colmap {
namespace dvp_bench {
namespace {

void WriteOptions(const SceneOptions& o, JsonWriter* w) {
  w->BeginObject();
  w->Key("preset");
  w->String(o.preset);
  w->Key("layout");
  w->String(o.layout);
  w->Key("camera_path");
  w->String(o.camera_path);
  w->Key("seed");
  w->Uint(o.seed);
  w->Key("width");
  w->Int(o.width);
  w->Key("height");
  w->Int(o.height);
  w->Key("num_views");
  w->Int(o.num_views);
  w->Key("points_per_view");
  w->Int(o.points_per_view);
  w->Key("texture_strength");
  w->Number(o.texture_strength);
  w->Key("noise_sigma");
  w->Number(o.noise_sigma);
  w->Key("num_sources");
  w->Int(o.num_sources);
  w->Key("fov_deg");
  w->Number(o.fov_deg);
  w->Key("supersample");
  w->Int(o.supersample);
  w->Key("keypoint_sigma");
  w->Number(o.keypoint_sigma);
  w->Key("mono_long_side");
  w->Int(o.mono_long_side);
  w->Key("gt_voxel_size");
  w->Number(o.gt_voxel_size);
  w->Key("ambient");
  w->Number(o.ambient);
  w->Key("mono_blur_px");
  w->Number(o.mono_blur_px);
  w->Key("mono_gain_distortion");
  w->Number(o.mono_gain_distortion);
  w->Key("mono_scale_drift");
  w->Number(o.mono_scale_drift);
  w->Key("mono_drop_thin");
  w->Int(o.mono_drop_thin ? 1 : 0);
  w->EndObject();
}

void WriteMaterial(const Material& m, JsonWriter* w) {
  w->BeginObject();
  w->Key("name");
  w->String(m.name);
  w->Key("pattern");
  w->String(PatternName(m.pattern));
  w->Key("textureless");
  w->Bool(m.textureless);
  w->Key("color_a");
  w->Vector(m.color_a);
  if (m.pattern != Pattern::kPlain) {
    w->Key("color_b");
    w->Vector(m.color_b);
    w->Key("period");
    w->Number(m.period);
  }
  w->Key("amplitude");
  w->Number(m.amplitude);
  w->EndObject();
}

void WriteObject(const Scene& scene, const SceneObject& object, JsonWriter* w) {
  const Shape& shape = object.shape;
  w->BeginObject();
  w->Key("name");
  w->String(object.name);
  w->Key("role");
  w->String(object.role);
  w->Key("shape");
  w->String(ShapeTypeName(shape.type));
  w->Key("center");
  w->Vector(shape.center);
  w->Key("world_from_local_rowmajor");
  std::vector<double> rotation;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      rotation.push_back(shape.rotation(r, c));
    }
  }
  w->Numbers(rotation);
  w->Key("half_size");
  w->Vector(shape.half_size);
  w->Key("segments");
  w->BeginArray();
  for (int face = 0; face < shape.NumFaces(); ++face) {
    const Material& material = scene.materials[object.face_materials[face]];
    w->BeginObject();
    w->Key("id");
    w->Int(object.first_segment_id + face);
    w->Key("face");
    w->String(FaceName(shape, face));
    w->Key("planar");
    w->Bool(shape.IsPlanarFace(face));
    w->Key("material");
    w->String(material.name);
    w->Key("textureless");
    w->Bool(material.textureless);
    w->EndObject();
  }
  w->EndArray();
  w->EndObject();
}

void WriteWaves(const std::vector<SmoothWave>& waves, JsonWriter* w) {
  w->BeginArray();
  for (const SmoothWave& wave : waves) {
    w->Numbers({wave.amplitude, wave.fu, wave.fv, wave.phase});
  }
  w->EndArray();
}

void WriteImage(const View& view,
                const int index,
                const MonoDepthMap& mono,
                const Reconstruction& sparse,
                JsonWriter* w) {
  const image_t image_id = static_cast<image_t>(index + 1);
  const Eigen::Quaterniond q(view.rotation);
  const std::string stem = view.name.substr(0, view.name.rfind('.'));
  w->BeginObject();
  w->Key("name");
  w->String(view.name);
  w->Key("image_id");
  w->Int(image_id);
  w->Key("station");
  w->Int(view.station);
  w->Key("cam_from_world_rotation_wxyz");
  w->Numbers({q.w(), q.x(), q.y(), q.z()});
  w->Key("cam_from_world_translation");
  w->Vector(view.translation);
  w->Key("center");
  w->Vector(view.Center());
  w->Key("num_points3D");
  w->Int(sparse.Image(image_id).NumPoints3D());
  w->Key("mono_depth");
  w->BeginObject();
  w->Key("file");
  w->String("mono_depth/" + stem + ".npy");
  w->Key("width");
  w->Int(mono.width);
  w->Key("height");
  w->Int(mono.height);
  w->Key("a");
  w->Number(mono.scale_a);
  w->Key("b");
  w->Number(mono.shift_b);
  w->Key("mean_inverse_depth");
  w->Number(mono.mean_inverse_depth);
  w->Key("gain_waves");
  WriteWaves(mono.gain_waves, w);
  w->Key("offset_waves");
  WriteWaves(mono.offset_waves, w);
  w->EndObject();
  w->EndObject();
}

}  // namespace

std::string FaceName(const Shape& shape, const int face) {
  static const char* kBoxFaces[] = {"-x", "+x", "-y", "+y", "-z", "+z"};
  static const char* kRoomFaces[] = {"wall_x0", "wall_x1", "wall_y0",
                                     "wall_y1", "floor",   "ceiling"};
  static const char* kCylinderFaces[] = {"side", "bottom", "top"};
  switch (shape.type) {
    case ShapeType::kBox:
      return kBoxFaces[face];
    case ShapeType::kRoom:
      return kRoomFaces[face];
    case ShapeType::kCylinder:
      return kCylinderFaces[face];
    case ShapeType::kQuad:
      return "front";
    case ShapeType::kSphere:
      return "surface";
  }
  return "unknown";
}

std::string SceneJson(const SceneOptions& options,
                      const Scene& scene,
                      const CameraIntrinsics& camera,
                      const std::vector<View>& views,
                      const std::vector<MonoDepthMap>& mono,
                      const Reconstruction& sparse,
                      const size_t num_gt_points) {
  JsonWriter w;
  w.BeginObject();
  w.Key("generator");
  w.String("dvp_make_scene");
  w.Key("format_version");
  w.Int(1);
  w.Key("preset");
  w.String(options.preset);
  w.Key("seed");
  w.Uint(options.seed);
  w.Key("options");
  WriteOptions(options, &w);
  w.Key("units");
  w.String("metres; world z up, the room spans room.min to room.max");
  w.Key("image_size");
  w.Numbers({static_cast<double>(camera.width),
             static_cast<double>(camera.height)});
  w.Key("camera");
  w.BeginObject();
  w.Key("model");
  w.String("PINHOLE");
  w.Key("camera_id");
  w.Int(1);
  w.Key("params_fx_fy_cx_cy");
  w.Numbers({camera.fx, camera.fy, camera.cx, camera.cy});
  w.Key("pixel_convention");
  w.String(
      "COLMAP sparse-model coordinates: pixel (col, row) is centred at "
      "(col + 0.5, row + 0.5); every gt map value is for the ray through "
      "that centre");
  w.EndObject();

  w.Key("room");
  w.BeginObject();
  w.Key("min");
  w.Vector(scene.room_min);
  w.Key("max");
  w.Vector(scene.room_max);
  w.EndObject();

  w.Key("light");
  w.BeginObject();
  w.Key("position");
  w.Vector(scene.light.position);
  w.Key("intensity");
  w.Number(scene.light.intensity);
  w.Key("falloff_radius");
  w.Number(scene.light.falloff_radius);
  w.Key("ambient");
  w.Number(scene.light.ambient);
  w.Key("model");
  w.String(
      "radiance = albedo * (ambient + visible * intensity * max(0, cos) / "
      "(d^2 + falloff_radius^2)); pixel = 255 * (1 - exp(-1.2 radiance))^(1 / "
      "2.2) + noise");
  w.EndObject();

  w.Key("materials");
  w.BeginArray();
  for (const Material& material : scene.materials) {
    WriteMaterial(material, &w);
  }
  w.EndArray();

  w.Key("segment_ids");
  w.String(
      "gt/segments stores, per pixel, the id of the surface patch seen: "
      "each planar face of each object has its own id, and so does each "
      "curved surface (cylinder side, sphere; planar false); 0 = nothing");
  w.Key("num_segments");
  w.Int(scene.NumSegments());
  w.Key("objects");
  w.BeginArray();
  for (const SceneObject& object : scene.objects) {
    WriteObject(scene, object, &w);
  }
  w.EndArray();

  w.Key("mono_depth_model");
  w.String(
      "value(u, v) = a * (s * (1 + G) + mean_inverse_depth * O + noise) + b, "
      "s = Gaussian-blurred 1 / gt depth at image point ((u + 0.5) W / w, "
      "(v + 0.5) H / h); G, O = sum of amplitude * cos(2 pi (fu u' + fv v') + "
      "phase) over gain_waves / offset_waves, u' = (u + 0.5) / w, v' = (v + "
      "0.5) / h");
  w.Key("images");
  w.BeginArray();
  for (size_t i = 0; i < views.size(); ++i) {
    WriteImage(views[i], static_cast<int>(i), mono[i], sparse, &w);
  }
  w.EndArray();

  w.Key("sparse");
  w.BeginObject();
  w.Key("num_points3D");
  w.Uint(sparse.NumPoints3D());
  w.Key("num_observations");
  w.Uint(sparse.ComputeNumObservations());
  w.EndObject();

  w.Key("gt_points");
  w.BeginObject();
  w.Key("file");
  w.String("gt/points.ply");
  w.Key("num_points");
  w.Uint(num_gt_points);
  w.Key("voxel_size");
  w.Number(options.gt_voxel_size);
  w.EndObject();
  w.EndObject();
  return w.str();
}

}  // namespace dvp_bench
}  // namespace colmap
