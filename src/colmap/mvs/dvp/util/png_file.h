// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// PNG files written the checked way: FreeImage encodes into memory and
// WriteFileAtomically writes the bytes, so that a full disk cannot leave a
// PNG that FreeImage's own file writer truncated without an error.
#pragma once

#include <string>

struct FIBITMAP;

namespace colmap {
class Bitmap;
namespace mvs {
namespace dvp {

// The PNG encoding of `bitmap`; `path` names the file in errors.
std::string PngBytes(FIBITMAP* bitmap, const std::string& path);

void WritePngFile(const std::string& path, FIBITMAP* bitmap);
void WritePngFile(const std::string& path, const Bitmap& bitmap);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
