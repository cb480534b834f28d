// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/sparse_model.h"

#include <functional>

#include "colmap/mvs/dvp/util/sparse_model_errors.h"
#include "colmap/scene/reconstruction_io.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

void ReadPart(const std::string& path,
              const std::function<void(const std::string&)>& read) {
  try {
    read(path);
  } catch (const std::exception& e) {
    ThrowUnreadable(path, e.what());
  }
}

void CheckCount(const std::string& path, const std::string& what, size_t count) {
  const long expected = TextHeaderCount(path, what);
  if (expected >= 0 && static_cast<size_t>(expected) != count) {
    ThrowCountMismatch(path, what, expected, count);
  }
}

void CheckReferences(const Reconstruction& model, const SparseModelFiles& files) {
  if (model.NumImages() == 0) ThrowNoImages(files);
  for (const auto& [image_id, image] : model.Images()) {
    CheckImageName(files, image.Name());
    if (!model.ExistsCamera(image.CameraId())) {
      ThrowMissingCamera(files, image.Name(), image.CameraId());
    }
    for (const Point2D& point : image.Points2D()) {
      if (point.HasPoint3D() && !model.ExistsPoint3D(point.point3D_id)) {
        ThrowMissingPoint(files, image.Name(), point.point3D_id, model.NumPoints3D());
      }
    }
  }
  for (const auto& [point_id, point] : model.Points3D()) {
    for (const TrackElement& element : point.track.Elements()) {
      if (!model.ExistsImage(element.image_id)) {
        ThrowMissingImage(files, point_id, element.image_id, model.NumImages());
      }
    }
  }
}

}  // namespace

Reconstruction ReadSparseModel(const std::string& sparse_dir) {
  const SparseModelFiles files = FindSparseModelFiles(sparse_dir);
  CheckNoDisagreeingModel(files);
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
