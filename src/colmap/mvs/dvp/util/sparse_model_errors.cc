// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/sparse_model_errors.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

constexpr char kFix[] = " Re-run colmap image_undistorter (or restore the file).";

// Streams a message, then throws it with the fix appended.
class Failure {
 public:
  template <typename T>
  Failure& operator<<(const T& value) {
    message_ << value;
    return *this;
  }
  [[noreturn]] void Throw() { throw std::invalid_argument(message_.str() + kFix); }

 private:
  std::ostringstream message_;
};

}  // namespace

SparseModelFiles FindSparseModelFiles(const std::string& dir) {
  const auto path = [&dir](const std::string& name) { return (fs::path(dir) / name).string(); };
  for (const bool text : {false, true}) {
    const std::string ext = text ? ".txt" : ".bin";
    SparseModelFiles files{path("cameras" + ext), path("images" + ext), path("points3D" + ext),
                           text};
    if (fs::is_regular_file(files.cameras) && fs::is_regular_file(files.images) &&
        fs::is_regular_file(files.points)) {
      return files;
    }
  }
  (Failure() << "No sparse model in " << dir
             << ": it needs cameras, images and points3D, all .bin or all .txt.")
      .Throw();
}

void ThrowUnreadable(const std::string& path, const std::string& why) {
  (Failure() << "Cannot read " << path << " (" << why
                     << "): it is truncated or corrupt.").Throw();
}

void ThrowCountMismatch(const std::string& path, const std::string& what, long expected,
                        size_t count) {
  (Failure() << path << " says it holds " << expected << " " << what << " but " << count
             << " were read: the file is truncated.")
      .Throw();
}

void ThrowNoImages(const SparseModelFiles& files) {
  (Failure() << files.images << " holds no images.").Throw();
}

void ThrowMissingCamera(const SparseModelFiles& files, const std::string& image_name,
                        uint32_t camera_id) {
  (Failure() << files.images << ": image " << image_name << " refers to camera "
                     << camera_id << ", which " << files.cameras
                     << " lacks (truncated, or from another model).").Throw();
}

void ThrowMissingPoint(const SparseModelFiles& files, const std::string& image_name,
                       uint64_t point_id, size_t num_points) {
  (Failure() << files.images << ": image " << image_name << " observes point "
                     << point_id << ", which " << files.points << " lacks (" << files.points
                     << " holds " << num_points << " points: truncated or emptied?).").Throw();
}

void ThrowMissingImage(const SparseModelFiles& files, uint64_t point_id, uint32_t image_id,
                       size_t num_images) {
  (Failure() << files.points << ": point " << point_id << " is seen by image "
                     << image_id << ", which " << files.images << " lacks (" << num_images
                     << " images read: truncated?).").Throw();
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
