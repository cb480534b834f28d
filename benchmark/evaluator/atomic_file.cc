// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "atomic_file.h"

#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/mvs/dvp/util/png_file.h"
#include "colmap/sensor/bitmap.h"

namespace colmap {
namespace dvp_eval {

void WriteFileAtomically(const std::string& path,
                         const std::string& contents) {
  mvs::dvp::WriteFileAtomically(path, contents);
}

void WritePngAtomically(const std::string& path, const Bitmap& bitmap) {
  mvs::dvp::WritePngFile(path, bitmap);
}

}  // namespace dvp_eval
}  // namespace colmap
