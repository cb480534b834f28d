// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/compact_sparse_model.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <functional>
#include <unordered_map>
#include <utility>

#include "colmap/mvs/dvp/util/sparse_model.h"
#include "colmap/mvs/dvp/util/sparse_model_errors.h"
#include "colmap/sensor/models.h"
#include "colmap/util/endian.h"
#include "colmap/util/logging.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

using RowMajor3f = Eigen::Matrix<float, 3, 3, Eigen::RowMajor>;

// The smallest entries of COLMAP's binary files (what each file's counts
// are checked against, so that a corrupt count fails before it allocates).
constexpr size_t kMinCameraBytes = 4 + 4 + 8 + 8;
constexpr size_t kMinImageBytes = 4 + 7 * 8 + 4 + 1 + 8;
constexpr size_t kPoint2DBytes = 8 + 8 + 8;  // x, y, point3D_id
constexpr size_t kPoint2DIdOffset = 16;
constexpr size_t kMinPoint3DBytes = 8 + 3 * 8 + 3 + 8 + 8;
constexpr size_t kTrackElementBytes = 4 + 4;  // image_id, point2D_idx

// A binary file of a sparse model, read with every read checked: COLMAP's
// readers take the bytes after the end of a truncated file as data.
class BinaryFile {
 public:
  explicit BinaryFile(std::string path) : path_(std::move(path)), file_(path_, std::ios::binary) {
    if (!file_) ThrowUnreadable(path_, "it cannot be opened");
    file_.seekg(0, std::ios::end);
    size_ = static_cast<size_t>(file_.tellg());
    file_.seekg(0);
  }

  template <typename T>
  T Read() {
    T value;
    ReadBytes(reinterpret_cast<char*>(&value), sizeof(T));
    return LittleEndianToNative(value);
  }

  void ReadBytes(char* data, size_t size) {
    if (!file_.read(data, static_cast<std::streamsize>(size))) Fail("it ends inside an entry");
  }

  // A count of entries of at least `entry_bytes` each, checked against what
  // the rest of the file can hold.
  size_t ReadCount(size_t entry_bytes, const char* what) {
    const uint64_t count = Read<uint64_t>();
    const size_t remaining = Remaining();
    if (count > remaining / entry_bytes) {
      Fail("it says " + std::to_string(count) + " " + what + " follow, but only " +
           std::to_string(remaining) + " bytes do");
    }
    return static_cast<size_t>(count);
  }

  size_t Remaining() { return size_ - static_cast<size_t>(file_.tellg()); }

  // A '\0'-terminated string.
  std::string ReadName() {
    std::string name;
    if (!std::getline(file_, name, '\0') || file_.eof()) Fail("it ends inside an image name");
    return name;
  }

  void ExpectEnd() {
    if (file_.peek() != std::ifstream::traits_type::eof()) Fail("it has bytes after its last entry");
  }

  [[noreturn]] void Fail(const std::string& why) const { ThrowUnreadable(path_, why); }

 private:
  std::string path_;
  std::ifstream file_;
  size_t size_ = 0;
};

struct CameraEntry {
  size_t width = 0, height = 0;
  RowMajor3f K;
  double focal_x = 0, focal_y = 0, principal_x = 0, principal_y = 0;
};

std::unordered_map<camera_t, CameraEntry> ReadCameras(const std::string& path) {
  BinaryFile file(path);
  std::unordered_map<camera_t, CameraEntry> cameras;
  const size_t num_cameras = file.ReadCount(kMinCameraBytes, "cameras");
  for (size_t i = 0; i < num_cameras; ++i) {
    Camera camera;
    camera.camera_id = file.Read<camera_t>();
    camera.model_id = static_cast<CameraModelId>(file.Read<int>());
    if (!ExistsCameraModelWithId(camera.model_id)) {
      file.Fail("camera " + std::to_string(camera.camera_id) + " has no known camera model");
    }
    camera.width = file.Read<uint64_t>();
    camera.height = file.Read<uint64_t>();
    camera.params.resize(CameraModelNumParams(camera.model_id));
    for (double& param : camera.params) param = file.Read<double>();
    if (!camera.VerifyParams()) {
      file.Fail("camera " + std::to_string(camera.camera_id) + " has invalid parameters");
    }
    const CameraEntry entry{camera.width,          camera.height,
                            camera.CalibrationMatrix().cast<float>(),
                            camera.FocalLengthX(), camera.FocalLengthY(),
                            camera.PrincipalPointX(), camera.PrincipalPointY()};
    if (!cameras.emplace(camera.camera_id, entry).second) {
      file.Fail("camera " + std::to_string(camera.camera_id) + " is listed twice");
    }
  }
  file.ExpectEnd();
  return cameras;
}

struct ImageEntry {
  image_t image_id = kInvalidImageId;
  Rigid3d cam_from_world;
  camera_t camera_id = kInvalidCameraId;
  std::string name;
  // The image's keypoints as stored: x, y, point3D_id (kPoint2DBytes each).
  std::vector<char> points2D;

  size_t NumPoints2D() const { return points2D.size() / kPoint2DBytes; }
  point3D_t Point3DId(size_t k) const { return Field<point3D_t>(k, kPoint2DIdOffset); }
  // The keypoint's x (coordinate 0) or y (1).
  double Coordinate(size_t k, int c) const { return Field<double>(k, c * sizeof(double)); }

 private:
  template <typename T>
  T Field(size_t k, size_t offset) const {
    T value;
    std::memcpy(&value, points2D.data() + k * kPoint2DBytes + offset, sizeof(value));
    return LittleEndianToNative(value);
  }
};

// Calls `visit` with each image of images.bin in turn (one entry in memory).
void ForEachImage(const std::string& path, const std::function<void(const ImageEntry&)>& visit) {
  BinaryFile file(path);
  const size_t num_images = file.ReadCount(kMinImageBytes, "images");
  ImageEntry image;
  for (size_t i = 0; i < num_images; ++i) {
    image.image_id = file.Read<image_t>();
    // As ReadImagesBinary: w, x, y, z, then normalized.
    Eigen::Quaterniond& rotation = image.cam_from_world.rotation;
    rotation.w() = file.Read<double>();
    rotation.x() = file.Read<double>();
    rotation.y() = file.Read<double>();
    rotation.z() = file.Read<double>();
    rotation.normalize();
    for (int k = 0; k < 3; ++k) image.cam_from_world.translation(k) = file.Read<double>();
    image.camera_id = file.Read<camera_t>();
    image.name = file.ReadName();
    image.points2D.resize(file.ReadCount(kPoint2DBytes, "keypoints") * kPoint2DBytes);
    file.ReadBytes(image.points2D.data(), image.points2D.size());
    if (image.image_id == kInvalidImageId) file.Fail("image " + image.name + " has no valid id");
    visit(image);
  }
  file.ExpectEnd();
}

// The model's views from cameras.bin and images.bin; `view_of_image` gets
// each image id's view.
void ReadViews(const SparseModelFiles& files, bool keep_observations, CompactSparseModel* model,
               std::unordered_map<image_t, int>* view_of_image) {
  const std::unordered_map<camera_t, CameraEntry> cameras = ReadCameras(files.cameras);
  ForEachImage(files.images, [&](const ImageEntry& image) {
    CheckImageName(files, image.name);
    const auto camera = cameras.find(image.camera_id);
    if (camera == cameras.end()) ThrowMissingCamera(files, image.name, image.camera_id);
    if (!view_of_image->emplace(image.image_id, static_cast<int>(model->views.size())).second) {
      ThrowUnreadable(files.images,
                      "image id " + std::to_string(image.image_id) + " is listed twice");
    }
    CompactSparseModel::View view;
    view.name = image.name;
    view.width = camera->second.width;
    view.height = camera->second.height;
    Eigen::Map<RowMajor3f>(view.K) = camera->second.K;
    Eigen::Map<RowMajor3f>(view.R) = image.cam_from_world.rotation.toRotationMatrix().cast<float>();
    Eigen::Map<Eigen::Vector3f>(view.T) = image.cam_from_world.translation.cast<float>();
    model->views.push_back(std::move(view));
    if (keep_observations) {
      const CameraEntry& c = camera->second;
      model->view_observations.push_back({image.image_id, c.focal_x, c.focal_y, c.principal_x,
                                          c.principal_y, image.cam_from_world, {}});
    }
  });
  if (model->views.empty()) ThrowNoImages(files);
}

// Each point's id and its index in the model, sorted by id.
using PointIndex = std::vector<std::pair<point3D_t, uint32_t>>;

// The model's points and tracks from points3D.bin; returns their index
// (each id once).
PointIndex ReadPoints(const SparseModelFiles& files,
                      const std::unordered_map<image_t, int>& view_of_image,
                      bool keep_observations, CompactSparseModel* model) {
  BinaryFile file(files.points);
  const size_t num_points = file.ReadCount(kMinPoint3DBytes, "points");
  PointIndex point_ids;
  point_ids.reserve(num_points);
  model->xyz.reserve(3 * num_points);
  model->track_begin.reserve(num_points + 1);
  // The rest of the file, less the points' fixed parts, is track elements:
  // reserved at once, the largest array is never copied as it grows.
  model->track_views.reserve(
      (file.Remaining() - std::min(file.Remaining(), num_points * kMinPoint3DBytes)) /
      kTrackElementBytes);
  std::vector<char> track;
  for (size_t i = 0; i < num_points; ++i) {
    const point3D_t point_id = file.Read<point3D_t>();
    point_ids.emplace_back(point_id, static_cast<uint32_t>(i));
    Eigen::Vector3d xyz;
    for (int k = 0; k < 3; ++k) xyz(k) = file.Read<double>();
    for (int k = 0; k < 3; ++k) model->xyz.push_back(static_cast<float>(xyz(k)));
    if (keep_observations) model->point_xyz.push_back(xyz);
    for (int k = 0; k < 3; ++k) file.Read<uint8_t>();  // colour
    file.Read<double>();                                // reprojection error
    track.resize(file.ReadCount(kTrackElementBytes, "track elements") * kTrackElementBytes);
    file.ReadBytes(track.data(), track.size());
    for (size_t e = 0; e < track.size(); e += kTrackElementBytes) {
      image_t image_id;
      std::memcpy(&image_id, track.data() + e, sizeof(image_id));
      image_id = LittleEndianToNative(image_id);
      const auto view = view_of_image.find(image_id);
      if (view == view_of_image.end()) {
        ThrowMissingImage(files, point_id, image_id, model->views.size());
      }
      model->track_views.push_back(view->second);
    }
    model->track_begin.push_back(model->track_views.size());
  }
  file.ExpectEnd();
  std::sort(point_ids.begin(), point_ids.end());
  const auto twice = std::adjacent_find(
      point_ids.begin(), point_ids.end(),
      [](const auto& a, const auto& b) { return a.first == b.first; });
  if (twice != point_ids.end()) {
    ThrowUnreadable(files.points, "point id " + std::to_string(twice->first) + " is listed twice");
  }
  return point_ids;
}

CompactSparseModel ReadBinaryModel(const SparseModelFiles& files, bool keep_observations) {
  CompactSparseModel model;
  std::unordered_map<image_t, int> view_of_image;
  ReadViews(files, keep_observations, &model, &view_of_image);
  const PointIndex point_ids = ReadPoints(files, view_of_image, keep_observations, &model);
  // Second pass: the points an image observes are known only now.
  size_t view = 0;
  ForEachImage(files.images, [&](const ImageEntry& image) {
    for (size_t k = 0; k < image.NumPoints2D(); ++k) {
      const point3D_t id = image.Point3DId(k);
      if (id == kInvalidPoint3DId) continue;
      const auto it = std::lower_bound(point_ids.begin(), point_ids.end(),
                                       std::make_pair(id, uint32_t{0}));
      if (it == point_ids.end() || it->first != id) {
        ThrowMissingPoint(files, image.name, id, point_ids.size());
      }
      if (keep_observations) {
        model.view_observations[view].observations.push_back(
            {image.Coordinate(k, 0), image.Coordinate(k, 1), it->second});
      }
    }
    ++view;
  });
  return model;
}

// The observations of CompactFromReconstruction's views, `index_of_point`
// giving each point id its index.
void AddObservations(const Reconstruction& reconstruction,
                     const std::unordered_map<point3D_t, uint32_t>& index_of_point,
                     CompactSparseModel* model) {
  for (const image_t image_id : reconstruction.RegImageIds()) {
    const Image& image = reconstruction.Image(image_id);
    const Camera& camera = reconstruction.Camera(image.CameraId());
    CompactSparseModel::ViewObservations view;
    view.image_id = image_id;
    view.focal_x = camera.FocalLengthX();
    view.focal_y = camera.FocalLengthY();
    view.principal_x = camera.PrincipalPointX();
    view.principal_y = camera.PrincipalPointY();
    view.cam_from_world = image.CamFromWorld();
    for (const Point2D& point2D : image.Points2D()) {
      if (!point2D.HasPoint3D()) continue;
      view.observations.push_back(
          {point2D.xy.x(), point2D.xy.y(), index_of_point.at(point2D.point3D_id)});
    }
    model->view_observations.push_back(std::move(view));
  }
}

}  // namespace

void TrackViews::push_back(int view) {
  THROW_CHECK_GE(view, 0);
  low_.push_back(static_cast<uint16_t>(view & 0xFFFF));
  if (view > 0xFFFF && high_.empty()) high_.assign(low_.size() - 1, 0);
  if (!high_.empty()) high_.push_back(static_cast<uint16_t>(view >> 16));
}

bool TrackViews::operator==(const TrackViews& other) const {
  if (size() != other.size()) return false;
  for (size_t e = 0; e < size(); ++e) {
    if ((*this)[e] != other[e]) return false;
  }
  return true;
}

CompactSparseModel CompactFromReconstruction(const Reconstruction& reconstruction,
                                             const SparseModelParts parts) {
  CompactSparseModel model;
  std::unordered_map<image_t, int> view_of_image;
  for (const image_t image_id : reconstruction.RegImageIds()) {
    const Image& image = reconstruction.Image(image_id);
    const Camera& camera = reconstruction.Camera(image.CameraId());
    CompactSparseModel::View view;
    view.name = image.Name();
    view.width = camera.width;
    view.height = camera.height;
    Eigen::Map<RowMajor3f>(view.K) = camera.CalibrationMatrix().cast<float>();
    Eigen::Map<RowMajor3f>(view.R) = image.CamFromWorld().rotation.toRotationMatrix().cast<float>();
    Eigen::Map<Eigen::Vector3f>(view.T) = image.CamFromWorld().translation.cast<float>();
    view_of_image.emplace(image_id, static_cast<int>(model.views.size()));
    model.views.push_back(std::move(view));
  }
  const bool keep_observations = parts == SparseModelParts::kWithObservations;
  std::unordered_map<point3D_t, uint32_t> index_of_point;
  model.xyz.reserve(3 * reconstruction.NumPoints3D());
  for (const auto& [point_id, point] : reconstruction.Points3D()) {
    if (keep_observations) {
      index_of_point.emplace(point_id, static_cast<uint32_t>(model.NumPoints()));
      model.point_xyz.push_back(point.xyz);
    }
    for (int k = 0; k < 3; ++k) model.xyz.push_back(static_cast<float>(point.xyz(k)));
    for (const TrackElement& element : point.track.Elements()) {
      model.track_views.push_back(view_of_image.at(element.image_id));
    }
    model.track_begin.push_back(model.track_views.size());
  }
  if (keep_observations) AddObservations(reconstruction, index_of_point, &model);
  return model;
}

CompactSparseModel ReadCompactSparseModel(const std::string& sparse_dir,
                                          const SparseModelParts parts) {
  const SparseModelFiles files = FindSparseModelFiles(sparse_dir);
  if (files.text) return CompactFromReconstruction(ReadSparseModel(sparse_dir), parts);
  CheckNoDisagreeingModel(files);
  return ReadBinaryModel(files, parts == SparseModelParts::kWithObservations);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
