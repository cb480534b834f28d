// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Where a workspace's sparse model lies and what is said when it is broken,
// for both of its readers (sparse_model's Reconstruction, compact_sparse_model's
// streaming one), so that either names the file and the fix the same way.
// Every Throw* throws std::invalid_argument.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace colmap {
namespace mvs {
namespace dvp {

struct SparseModelFiles {
  std::string cameras, images, points;
  bool text = false;
};

// Binary if all three .bin files exist, else text if all three .txt do (as
// Reconstruction::Read); throws when neither.
SparseModelFiles FindSparseModelFiles(const std::string& sparse_dir);

// The count of a text file's header line, `# Number of <what>: N`; -1 when
// the file has none.
long TextHeaderCount(const std::string& path, const std::string& what);

// When sparse/ holds the other format's file of a part beside the one read
// (images.txt beside images.bin, say), COLMAP's reader silently takes the
// binary one. Entry counts are cheap to compare (a binary file's first 8
// bytes, a text file's header): files whose counts differ are two models,
// and throw naming both; equal counts (model_converter's copy, or a text
// file edited in place) are read with a warning naming both files.
void CheckNoDisagreeingModel(const SparseModelFiles& files);

// `path` could not be read for `why`: it is truncated or corrupt.
[[noreturn]] void ThrowUnreadable(const std::string& path, const std::string& why);
// A text file's header says it holds `expected` entries of `what`.
[[noreturn]] void ThrowCountMismatch(const std::string& path, const std::string& what,
                                     long expected, size_t count);
[[noreturn]] void ThrowNoImages(const SparseModelFiles& files);
// Throws naming files.images when `image_name` is absolute or has a `..`
// component (util/image_name.h).
void CheckImageName(const SparseModelFiles& files, const std::string& image_name);
[[noreturn]] void ThrowMissingCamera(const SparseModelFiles& files, const std::string& image_name,
                                     uint32_t camera_id);
[[noreturn]] void ThrowMissingPoint(const SparseModelFiles& files, const std::string& image_name,
                                    uint64_t point_id, size_t num_points);
[[noreturn]] void ThrowMissingImage(const SparseModelFiles& files, uint64_t point_id,
                                    uint32_t image_id, size_t num_images);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
