// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "scene_io.h"

#include "colmap/mvs/dvp/util/mat_file.h"
#include "colmap/mvs/dvp/util/sparse_model.h"
#include "colmap/scene/reconstruction.h"
#include "colmap/sensor/bitmap.h"
#include "colmap/util/logging.h"
#include "colmap/util/misc.h"
#include "colmap/util/string.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <unordered_map>

namespace colmap {
namespace dvp_eval {

View::View(std::string name, Camera camera, const Rigid3d& cam_from_world)
    : name_(std::move(name)),
      camera_(std::move(camera)),
      cam_from_world_(cam_from_world),
      world_from_cam_(Inverse(cam_from_world)) {}

View View::Resized(const int width, const int height) const {
  if (width == Width() && height == Height()) return *this;
  Camera camera = camera_;
  camera.Rescale(static_cast<size_t>(width), static_cast<size_t>(height));
  return View(name_, camera, cam_from_world_);
}

Eigen::Vector3d View::PixelToWorld(const double col,
                                   const double row,
                                   const double depth) const {
  const Eigen::Vector2d normalized =
      camera_.CamFromImg(Eigen::Vector2d(col, row));
  return world_from_cam_ * (depth * normalized.homogeneous());
}

Eigen::Vector3d View::WorldToPixel(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d cam = cam_from_world_ * world;
  if (cam.z() <= 0.0) return Eigen::Vector3d(-1.0, -1.0, cam.z());
  const Eigen::Vector2d image = camera_.ImgFromCam(cam.hnormalized());
  return Eigen::Vector3d(image.x(), image.y(), cam.z());
}

Eigen::Vector3d View::Center() const { return world_from_cam_.translation; }

Eigen::Vector3d View::ViewingDirection() const {
  return world_from_cam_.rotation * Eigen::Vector3d::UnitZ();
}

SceneViews ReadSceneViews(const std::string& sparse_path) {
  THROW_CHECK(ExistsDir(sparse_path))
      << sparse_path << ": no sparse model here; give the scene or dense "
      << "workspace folder that contains sparse/.";
  // The library's checked reader: a truncated or inconsistent model is named
  // by file rather than evaluated on the part COLMAP's reader takes.
  const Reconstruction reconstruction = mvs::dvp::ReadSparseModel(sparse_path);

  std::vector<image_t> image_ids = reconstruction.RegImageIds();
  std::sort(image_ids.begin(), image_ids.end(),
            [&](const image_t a, const image_t b) {
              return reconstruction.Image(a).Name() <
                     reconstruction.Image(b).Name();
            });
  THROW_CHECK(!image_ids.empty())
      << sparse_path << ": the sparse model has no registered images.";

  SceneViews scene_views;
  std::unordered_map<image_t, int> view_of_image;
  for (const image_t image_id : image_ids) {
    const Image& image = reconstruction.Image(image_id);
    view_of_image[image_id] = static_cast<int>(scene_views.views.size());
    scene_views.views.emplace_back(image.Name(),
                                   reconstruction.Camera(image.CameraId()),
                                   image.CamFromWorld());
  }

  const size_t num_views = scene_views.views.size();
  std::vector<std::map<int, int>> shared(num_views);
  std::vector<std::vector<double>> sparse_depths(num_views);
  for (const auto& [point3D_id, point3D] : reconstruction.Points3D()) {
    std::vector<int> seen;
    for (const TrackElement& element : point3D.track.Elements()) {
      const auto it = view_of_image.find(element.image_id);
      if (it != view_of_image.end()) seen.push_back(it->second);
    }
    std::sort(seen.begin(), seen.end());
    seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
    for (const int v : seen) {
      const double z = scene_views.views[v].WorldToPixel(point3D.xyz).z();
      if (z > 0.0) sparse_depths[v].push_back(z);
    }
    for (const int a : seen) {
      for (const int b : seen) {
        if (a != b) ++shared[a][b];
      }
    }
  }
  scene_views.sparse_depth_range.assign(num_views, {0.0, 0.0});
  for (size_t v = 0; v < num_views; ++v) {
    std::vector<double>& depths = sparse_depths[v];
    if (depths.size() < 10) continue;
    std::sort(depths.begin(), depths.end());
    scene_views.sparse_depth_range[v] = {
        depths[static_cast<size_t>(0.02 * (depths.size() - 1))],
        depths[static_cast<size_t>(0.98 * (depths.size() - 1))]};
  }
  scene_views.covisible.resize(num_views);
  for (size_t v = 0; v < num_views; ++v) {
    std::vector<std::pair<int, int>> ranked;
    for (const auto& [other, count] : shared[v]) {
      ranked.emplace_back(-count, other);
    }
    std::sort(ranked.begin(), ranked.end());
    for (const auto& [negative_count, other] : ranked) {
      scene_views.covisible[v].push_back(other);
    }
  }
  return scene_views;
}

int FindView(const std::vector<View>& views, const std::string& name) {
  for (size_t i = 0; i < views.size(); ++i) {
    if (views[i].Name() == name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

// Explicit source lists of patch-match.cfg; "__auto__"/"__all__" entries
// are left out, their views fall back to the sparse model.
std::map<std::string, std::vector<std::string>> ReadExplicitSources(
    const std::string& path) {
  std::map<std::string, std::vector<std::string>> sources;
  if (path.empty() || !ExistsFile(path)) return sources;
  std::vector<std::string> lines;
  for (std::string line : ReadTextFileLines(path)) {
    StringTrim(&line);
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  }
  for (size_t i = 0; i + 1 < lines.size(); i += 2) {
    const std::string& list = lines[i + 1];
    if (StringStartsWith(list, "__auto__") ||
        StringStartsWith(list, "__all__")) {
      continue;
    }
    std::vector<std::string> names;
    for (std::string name : StringSplit(list, ",")) {
      StringTrim(&name);
      if (!name.empty()) names.push_back(name);
    }
    sources[lines[i]] = names;
  }
  return sources;
}

}  // namespace

std::vector<std::vector<int>> SelectNeighbors(
    const SceneViews& scene_views,
    const std::string& patch_match_cfg_path,
    const int num_neighbors) {
  const std::vector<View>& views = scene_views.views;
  const auto explicit_sources = ReadExplicitSources(patch_match_cfg_path);
  std::vector<std::vector<int>> neighbors(views.size());
  for (size_t v = 0; v < views.size(); ++v) {
    std::vector<int>& selected = neighbors[v];
    const auto it = explicit_sources.find(views[v].Name());
    if (it != explicit_sources.end()) {
      for (const std::string& name : it->second) {
        const int other = FindView(views, name);
        if (other >= 0 && other != static_cast<int>(v)) {
          selected.push_back(other);
        }
      }
    }
    if (selected.empty()) selected = scene_views.covisible[v];
    if (selected.empty()) {
      // No sparse points: rank by centre distance among views whose axes
      // are less than 60 degrees apart.
      std::vector<std::pair<double, int>> ranked;
      for (size_t o = 0; o < views.size(); ++o) {
        if (o == v) continue;
        if (views[v].ViewingDirection().dot(views[o].ViewingDirection()) <
            0.5) {
          continue;
        }
        ranked.emplace_back((views[v].Center() - views[o].Center()).norm(),
                            static_cast<int>(o));
      }
      std::sort(ranked.begin(), ranked.end());
      for (const auto& [distance, other] : ranked) selected.push_back(other);
    }
    if (static_cast<int>(selected.size()) > num_neighbors) {
      selected.resize(num_neighbors);
    }
  }
  return neighbors;
}

FloatMap ReadFloatMap(const std::string& path) {
  // The library's strict reader: Mat::Read does not notice a short file.
  const mvs::dvp::FloatMat mat = mvs::dvp::ReadMatFile(path, "depth/normal map");
  FloatMap map(mat.width, mat.height, mat.depth);
  std::copy(mat.data.begin(), mat.data.end(), map.GetPtr());
  return map;
}

std::optional<FloatMap> ReadFloatMapIfExists(const std::string& path) {
  if (!ExistsFile(path)) return std::nullopt;
  return ReadFloatMap(path);
}

std::optional<ByteMap> ReadMaskIfExists(const std::string& path) {
  if (!ExistsFile(path)) return std::nullopt;
  Bitmap bitmap;
  THROW_CHECK(bitmap.Read(path, /*as_rgb=*/false))
      << path << ": cannot read the mask; it must be an 8-bit PNG.";
  ByteMap mask(bitmap.Width(), bitmap.Height(), 1);
  for (int y = 0; y < bitmap.Height(); ++y) {
    for (int x = 0; x < bitmap.Width(); ++x) {
      BitmapColor<uint8_t> color;
      bitmap.GetPixel(x, y, &color);
      mask.Set(y, x, color.r);
    }
  }
  return mask;
}

}  // namespace dvp_eval
}  // namespace colmap
