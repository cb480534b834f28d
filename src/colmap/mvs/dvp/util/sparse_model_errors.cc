// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/sparse_model_errors.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "colmap/mvs/dvp/util/image_name.h"
#include "colmap/util/endian.h"
#include "colmap/util/logging.h"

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

long TextHeaderCount(const std::string& path, const std::string& what) {
  std::ifstream file(path);
  const std::string prefix = "# Number of " + what + ": ";
  std::string line;
  while (std::getline(file, line) && !line.empty() && line[0] == '#') {
    if (line.rfind(prefix, 0) == 0) return std::atol(line.c_str() + prefix.size());
  }
  return -1;
}

namespace {

// The entries a binary file says it holds (its first uint64), -1 if it is
// too short to say.
long BinaryCount(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  uint64_t count = 0;
  if (!file.read(reinterpret_cast<char*>(&count), sizeof(count))) return -1;
  return static_cast<long>(LittleEndianToNative(count));
}

std::string OtherFormat(const std::string& path, bool text) {
  return fs::path(path).replace_extension(text ? ".bin" : ".txt").string();
}

}  // namespace

void CheckNoDisagreeingModel(const SparseModelFiles& files) {
  const std::pair<const std::string*, const char*> parts[] = {
      {&files.cameras, "cameras"}, {&files.images, "images"}, {&files.points, "points"}};
  std::vector<std::string> both;
  bool other_newer = false;
  for (const auto& [read, what] : parts) {
    const std::string other = OtherFormat(*read, files.text);
    if (!fs::is_regular_file(other)) continue;
    const std::string& binary = files.text ? other : *read;
    const std::string& text = files.text ? *read : other;
    const long binary_count = BinaryCount(binary), text_count = TextHeaderCount(text, what);
    if (binary_count >= 0 && text_count >= 0 && binary_count != text_count) {
      throw std::invalid_argument(
          binary + " holds " + std::to_string(binary_count) + " " + what + " but " + text +
          " says " + std::to_string(text_count) + ": the sparse folder holds two models that "
          "disagree, and " + *read + " would be read. Remove (or move away) the stale one; "
          "colmap model_converter turns one format into the other.");
    }
    both.push_back(*read + " beside " + other);
    std::error_code other_error, read_error;
    const auto other_time = fs::last_write_time(other, other_error);
    const auto read_time = fs::last_write_time(*read, read_error);
    other_newer = other_newer || (!other_error && !read_error && other_time > read_time);
  }
  if (both.empty()) return;
  std::string list;
  for (const std::string& pair : both) list += (list.empty() ? "" : ", ") + pair;
  LOG(WARNING) << "The sparse folder holds a binary and a text model (" << list
               << "): reading the " << (files.text ? "text" : "binary")
               << " one. Their entry counts agree, but nothing else was compared"
               << (other_newer ? ", and the other one is newer (edited since?)" : "")
               << "; remove the model you do not mean.";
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

void CheckImageName(const SparseModelFiles& files, const std::string& image_name) {
  const std::string reason = UnsafeImageNameReason(image_name);
  if (!reason.empty()) {
    throw std::invalid_argument(files.images + ": " + UnsafeImageNameMessage(image_name, reason));
  }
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
