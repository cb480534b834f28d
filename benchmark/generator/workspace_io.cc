// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/workspace_io.h"

#include "colmap/mvs/dvp/util/png_file.h"
#include "colmap/sensor/bitmap.h"
#include "colmap/util/logging.h"
#include "colmap/util/misc.h"

#include <filesystem>

namespace colmap {
namespace dvp_bench {
namespace {

void Commit(const std::string& tmp_path, const std::string& path) {
  std::error_code error;
  std::filesystem::rename(tmp_path, path, error);
  THROW_CHECK(!error) << "Could not move " << tmp_path << " to " << path
                      << ": " << error.message()
                      << ". Check that the output folder is writable.";
}

}  // namespace

void WritePngAtomic(const std::string& path,
                    const int width,
                    const int height,
                    const int channels,
                    const std::vector<uint8_t>& data) {
  THROW_CHECK(channels == 1 || channels == 3);
  THROW_CHECK_EQ(data.size(), static_cast<size_t>(width) * height * channels);
  Bitmap bitmap;
  THROW_CHECK(bitmap.Allocate(width, height, channels == 3));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t idx = (static_cast<size_t>(y) * width + x) * channels;
      BitmapColor<uint8_t> color;
      color.r = data[idx];
      color.g = channels == 3 ? data[idx + 1] : data[idx];
      color.b = channels == 3 ? data[idx + 2] : data[idx];
      bitmap.SetPixel(x, y, color);
    }
  }
  mvs::dvp::WritePngFile(path, bitmap);
}

void WriteSparseModelAtomic(const std::string& sparse_dir,
                            const Reconstruction& reconstruction) {
  CreateDirIfNotExists(sparse_dir, /*recursive=*/true);
  // COLMAP writes the three files itself; give it a scratch folder and move
  // the finished files over.
  const std::string tmp_dir = JoinPaths(sparse_dir, ".tmp_sparse");
  CreateDirIfNotExists(tmp_dir);
  reconstruction.WriteBinary(tmp_dir);
  for (const char* name : {"cameras.bin", "images.bin", "points3D.bin"}) {
    Commit(JoinPaths(tmp_dir, name), JoinPaths(sparse_dir, name));
  }
  std::filesystem::remove(tmp_dir);
}

void WritePlyAtomic(const std::string& path,
                    const std::vector<PlyPoint>& points) {
  const std::string tmp_path = path + ".tmp";
  WriteBinaryPlyPoints(tmp_path, points, /*write_normal=*/true,
                       /*write_rgb=*/false);
  Commit(tmp_path, path);
}

}  // namespace dvp_bench
}  // namespace colmap
