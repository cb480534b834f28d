// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/workspace_io.h"

#include "colmap/mvs/mat.h"
#include "colmap/sensor/bitmap.h"
#include "colmap/util/endian.h"
#include "colmap/util/logging.h"
#include "colmap/util/misc.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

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

void WriteFileAtomic(const std::string& path, const std::string& contents) {
  const std::string tmp_path = path + ".tmp";
  {
    std::ofstream file(tmp_path, std::ios::binary | std::ios::trunc);
    THROW_CHECK_FILE_OPEN(file, tmp_path);
    file.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    THROW_CHECK(file.good()) << "Failed writing " << tmp_path
                             << " (disk full?)";
  }
  Commit(tmp_path, path);
}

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
  // The .tmp suffix is unknown to FreeImage, which then writes PNG.
  const std::string tmp_path = path + ".tmp";
  THROW_CHECK(bitmap.Write(tmp_path))
      << "Could not write " << tmp_path
      << ". Check that the output folder is writable.";
  Commit(tmp_path, path);
}

void WriteMatAtomic(const std::string& path,
                    const int width,
                    const int height,
                    const int depth,
                    const std::vector<float>& data) {
  THROW_CHECK_EQ(data.size(), static_cast<size_t>(width) * height * depth);
  mvs::Mat<float> mat(width, height, depth);
  std::memcpy(mat.GetPtr(), data.data(), data.size() * sizeof(float));
  const std::string tmp_path = path + ".tmp";
  mat.Write(tmp_path);
  Commit(tmp_path, path);
}

std::string NpyHeaderFloat32(const int rows, const int cols) {
  std::ostringstream dict;
  dict << "{'descr': '<f4', 'fortran_order': False, 'shape': (" << rows
       << ", " << cols << "), }";
  std::string header = dict.str();
  // Magic (6) + version (2) + length (2) + dict + padding + '\n'.
  const size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  std::string out("\x93NUMPY\x01\x00", 8);
  const uint16_t length = static_cast<uint16_t>(header.size());
  out.push_back(static_cast<char>(length & 0xff));
  out.push_back(static_cast<char>(length >> 8));
  return out + header;
}

void WriteNpyAtomic(const std::string& path,
                    const int rows,
                    const int cols,
                    const std::vector<float>& data) {
  THROW_CHECK_EQ(data.size(), static_cast<size_t>(rows) * cols);
  std::string contents = NpyHeaderFloat32(rows, cols);
  const size_t offset = contents.size();
  contents.resize(offset + data.size() * sizeof(float));
  for (size_t i = 0; i < data.size(); ++i) {
    const float value = NativeToLittleEndian(data[i]);
    std::memcpy(&contents[offset + i * sizeof(float)], &value, sizeof(float));
  }
  WriteFileAtomic(path, contents);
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
