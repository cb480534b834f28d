// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/png_file.h"

#include <FreeImage.h>

#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/sensor/bitmap.h"
#include "colmap/util/logging.h"

namespace colmap {
namespace mvs {
namespace dvp {

std::string PngBytes(FIBITMAP* bitmap, const std::string& path) {
  FIMEMORY* memory = FreeImage_OpenMemory();
  THROW_CHECK(memory != nullptr) << "Cannot allocate the PNG encoder's memory for " << path;
  const bool ok = FreeImage_SaveToMemory(FIF_PNG, bitmap, memory, PNG_DEFAULT) != 0;
  BYTE* data = nullptr;
  DWORD size = 0;
  const bool acquired = ok && FreeImage_AcquireMemory(memory, &data, &size) != 0;
  std::string bytes = acquired ? std::string(reinterpret_cast<const char*>(data), size) : "";
  FreeImage_CloseMemory(memory);
  THROW_CHECK(acquired && !bytes.empty()) << "Cannot encode " << path << " as PNG.";
  return bytes;
}

void WritePngFile(const std::string& path, FIBITMAP* bitmap) {
  WriteFileAtomically(path, PngBytes(bitmap, path));
}

void WritePngFile(const std::string& path, const Bitmap& bitmap) {
  WritePngFile(path, const_cast<FIBITMAP*>(bitmap.Data()));
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
