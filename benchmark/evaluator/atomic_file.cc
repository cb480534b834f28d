// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "atomic_file.h"

#include <fstream>

#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/sensor/bitmap.h"

namespace colmap {
namespace dvp_eval {

void WriteFileAtomically(const std::string& path,
                         const std::string& contents) {
  mvs::dvp::WriteAtomically(path, [&contents](const std::string& tmp_path) {
    std::ofstream file(tmp_path, std::ios::binary | std::ios::trunc);
    file.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    file.close();
    return !file.fail();
  });
}

void WritePngAtomically(const std::string& path, const Bitmap& bitmap) {
  // The .tmp suffix is no image format FreeImage knows, so Bitmap::Write
  // falls back to PNG.
  mvs::dvp::WriteAtomically(path, [&bitmap](const std::string& tmp_path) {
    return bitmap.Write(tmp_path);
  });
}

}  // namespace dvp_eval
}  // namespace colmap
