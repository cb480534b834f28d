// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/sparse_model.h"

#include <filesystem>
#include <fstream>
#include <functional>

#include "colmap/scene/reconstruction_io.h"
#include "colmap/util/logging.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

constexpr char kFix[] = " Re-run colmap image_undistorter (or restore the file).";

struct ModelFiles {
  std::string cameras, images, points;
  bool text = false;
};

ModelFiles FindModelFiles(const std::string& dir) {
  const auto path = [&dir](const char* name) { return (fs::path(dir) / name).string(); };
  ModelFiles files;
  for (const bool text : {false, true}) {
    const char* ext = text ? ".txt" : ".bin";
    files = {path((std::string("cameras") + ext).c_str()),
             path((std::string("images") + ext).c_str()),
             path((std::string("points3D") + ext).c_str()), text};
    if (fs::is_regular_file(files.cameras) && fs::is_regular_file(files.images) &&
        fs::is_regular_file(files.points)) {
      return files;
    }
  }
  THROW_CHECK(false) << "No sparse model in " << dir
                     << ": it needs cameras, images and points3D, all .bin or all .txt."
                     << kFix;
  return files;
}

void ReadPart(const std::string& path,
              const std::function<void(const std::string&)>& read) {
  try {
    read(path);
  } catch (const std::exception& e) {
    THROW_CHECK(false) << "Cannot read " << path << " (" << e.what()
                       << "): it is truncated or corrupt." << kFix;
  }
}

// The count of a text file's header line, `# Number of <what>: N`; -1 when
// the file has none.
long HeaderCount(const std::string& path, const std::string& what) {
  std::ifstream file(path);
  const std::string prefix = "# Number of " + what + ": ";
  std::string line;
  while (std::getline(file, line) && !line.empty() && line[0] == '#') {
    if (line.rfind(prefix, 0) == 0) return std::atol(line.c_str() + prefix.size());
  }
  return -1;
}

void CheckCount(const std::string& path, const std::string& what, size_t count) {
  const long expected = HeaderCount(path, what);
  THROW_CHECK(expected < 0 || static_cast<size_t>(expected) == count)
      << path << " says it holds " << expected << " " << what << " but " << count
      << " were read: the file is truncated." << kFix;
}

void CheckReferences(const Reconstruction& model, const ModelFiles& files) {
  THROW_CHECK_GT(model.NumImages(), 0) << files.images << " holds no images." << kFix;
  for (const auto& [image_id, image] : model.Images()) {
    THROW_CHECK(model.ExistsCamera(image.CameraId()))
        << files.images << ": image " << image.Name() << " refers to camera "
        << image.CameraId() << ", which " << files.cameras
        << " lacks (truncated, or from another model)." << kFix;
    for (const Point2D& point : image.Points2D()) {
      THROW_CHECK(!point.HasPoint3D() || model.ExistsPoint3D(point.point3D_id))
          << files.images << ": image " << image.Name() << " observes point "
          << point.point3D_id << ", which " << files.points << " lacks (" << files.points
          << " holds " << model.NumPoints3D() << " points: truncated or emptied?)." << kFix;
    }
  }
  for (const auto& [point_id, point] : model.Points3D()) {
    for (const TrackElement& element : point.track.Elements()) {
      THROW_CHECK(model.ExistsImage(element.image_id))
          << files.points << ": point " << point_id << " is seen by image " << element.image_id
          << ", which " << files.images << " lacks (" << model.NumImages()
          << " images read: truncated?)." << kFix;
    }
  }
}

}  // namespace

Reconstruction ReadSparseModel(const std::string& sparse_dir) {
  const ModelFiles files = FindModelFiles(sparse_dir);
  Reconstruction model;
  if (files.text) {
    ReadPart(files.cameras, [&](const std::string& p) { ReadCamerasText(model, p); });
    ReadPart(files.images, [&](const std::string& p) { ReadImagesText(model, p); });
    ReadPart(files.points, [&](const std::string& p) { ReadPoints3DText(model, p); });
    CheckCount(files.cameras, "cameras", model.NumCameras());
    CheckCount(files.images, "images", model.NumImages());
    CheckCount(files.points, "points", model.NumPoints3D());
  } else {
    ReadPart(files.cameras, [&](const std::string& p) { ReadCamerasBinary(model, p); });
    ReadPart(files.images, [&](const std::string& p) { ReadImagesBinary(model, p); });
    ReadPart(files.points, [&](const std::string& p) { ReadPoints3DBinary(model, p); });
  }
  CheckReferences(model, files);
  return model;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
