// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/gray_image.h"

#include <algorithm>

#include "colmap/sensor/bitmap.h"
#include "colmap/util/logging.h"
#include "colmap/util/misc.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

Bitmap ReadBitmap(const std::string& path, const std::string& hint) {
  THROW_CHECK(ExistsFile(path)) << "Image " << path << " is missing. " << hint;
  Bitmap bitmap;
  THROW_CHECK(bitmap.Read(path, /*as_rgb=*/false))
      << "Cannot decode image " << path << ": not an image file, or a corrupt one. "
      << hint;
  return bitmap;
}

Grid<uint8_t> ToGrid(const Bitmap& bitmap) {
  Grid<uint8_t> image(bitmap.Width(), bitmap.Height());
  for (int y = 0; y < image.height; ++y) {
    const uint8_t* line = bitmap.GetScanline(y);
    std::copy(line, line + image.width, &image(0, y));
  }
  return image;
}

}  // namespace

Grid<uint8_t> ReadGrayImage(const std::string& path, const std::string& hint) {
  return ToGrid(ReadBitmap(path, hint));
}

Grid<uint8_t> ReadGrayImage(const std::string& path, int file_width, int file_height,
                            int width, int height, const std::string& hint) {
  Bitmap bitmap = ReadBitmap(path, hint);
  THROW_CHECK(bitmap.Width() == file_width && bitmap.Height() == file_height)
      << "Image " << path << " is " << bitmap.Width() << "x" << bitmap.Height()
      << " but its camera in sparse/ is " << file_width << "x" << file_height
      << ": the workspace is inconsistent. " << hint;
  if (bitmap.Width() != width || bitmap.Height() != height) {
    bitmap.Rescale(width, height);
  }
  return ToGrid(bitmap);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
