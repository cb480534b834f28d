// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/npy_file.h"

#include <cstdint>

#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/util/endian.h"

namespace colmap {
namespace mvs {
namespace dvp {

std::string NpyFloat32Header(const int rows, const int cols) {
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                       std::to_string(rows) + ", " + std::to_string(cols) + "), }";
  // The magic, version and length (10 bytes) plus the header end on a
  // multiple of 64 bytes, with a final newline, as NumPy writes it.
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string bytes("\x93NUMPY\x01\x00", 8);
  const uint16_t length = NativeToLittleEndian(static_cast<uint16_t>(header.size()));
  bytes.append(reinterpret_cast<const char*>(&length), 2);
  return bytes + header;
}

void WriteNpy(const std::string& path, const Grid<float>& map) {
  std::string bytes = NpyFloat32Header(map.height, map.width);
  bytes.reserve(bytes.size() + 4 * map.data.size());
  for (const float value : map.data) {
    const float le = NativeToLittleEndian(value);
    bytes.append(reinterpret_cast<const char*>(&le), 4);
  }
  WriteFileAtomically(path, bytes);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
