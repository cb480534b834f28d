// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/mat_file.h"

#include <cstring>
#include <fstream>
#include <iterator>

#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/util/endian.h"
#include "colmap/util/logging.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Beyond these a header is corrupt rather than a large map.
constexpr size_t kMaxSide = 1000000;
constexpr size_t kMaxDepth = 64;

// Parses one `<digits>&` field of a Mat header. COLMAP's own reader accepts
// anything `operator>>` accepts; we are strict so that a corrupt file fails
// here, with its name, instead of producing a garbage image.
bool ParseHeaderField(const std::string& bytes, size_t* pos, size_t* value) {
  size_t digits = 0;
  *value = 0;
  while (*pos < bytes.size() && bytes[*pos] >= '0' && bytes[*pos] <= '9' && digits < 10) {
    *value = *value * 10 + static_cast<size_t>(bytes[*pos] - '0');
    ++*pos;
    ++digits;
  }
  if (digits == 0 || *pos >= bytes.size() || bytes[*pos] != '&') return false;
  ++*pos;
  return true;
}

std::string ReadWholeFile(const std::string& path, const std::string& what) {
  std::ifstream file(path, std::ios::binary);
  THROW_CHECK(file.is_open()) << "Cannot open " << what << " " << path
                              << ": the file is missing or unreadable.";
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  THROW_CHECK(!file.bad()) << "Error while reading " << what << " " << path;
  return bytes;
}

}  // namespace

FloatMat ReadMatFile(const std::string& path, const std::string& what) {
  const std::string bytes = ReadWholeFile(path, what);
  size_t pos = 0, width = 0, height = 0, depth = 0;
  const bool header_ok = ParseHeaderField(bytes, &pos, &width) &&
                         ParseHeaderField(bytes, &pos, &height) &&
                         ParseHeaderField(bytes, &pos, &depth);
  THROW_CHECK(header_ok) << "Corrupt " << what << " " << path
                         << ": it does not start with the COLMAP Mat header `W&H&D&`. "
                            "Regenerate the file.";
  THROW_CHECK(width > 0 && height > 0 && depth > 0 && width <= kMaxSide && height <= kMaxSide &&
              depth <= kMaxDepth)
      << "Corrupt " << what << " " << path << ": implausible size " << width << "x" << height
      << "x" << depth << ". Regenerate the file.";
  const size_t expected = width * height * depth * sizeof(float);
  const size_t actual = bytes.size() - pos;
  THROW_CHECK_EQ(actual, expected)
      << "Corrupt " << what << " " << path << ": the header says " << width << "x" << height
      << "x" << depth << " (" << expected << " data bytes) but " << actual
      << " data bytes follow (truncated or padded). Regenerate the file.";
  FloatMat mat;
  mat.width = static_cast<int>(width);
  mat.height = static_cast<int>(height);
  mat.depth = static_cast<int>(depth);
  mat.data.resize(width * height * depth);
  std::memcpy(mat.data.data(), bytes.data() + pos, expected);
  if (!IsLittleEndian()) {
    for (float& value : mat.data) value = LittleEndianToNative(value);
  }
  return mat;
}

std::string MatFileBytes(const FloatMat& mat) {
  std::string bytes = std::to_string(mat.width) + "&" + std::to_string(mat.height) + "&" +
                      std::to_string(mat.depth) + "&";
  const size_t header = bytes.size();
  bytes.resize(header + mat.data.size() * sizeof(float));
  char* out = &bytes[header];
  for (const float value : mat.data) {
    const float le = NativeToLittleEndian(value);
    std::memcpy(out, &le, sizeof(float));
    out += sizeof(float);
  }
  return bytes;
}

void WriteMatFile(const std::string& path, const FloatMat& mat) {
  THROW_CHECK(mat.width > 0 && mat.height > 0 && mat.depth > 0 &&
              mat.data.size() == static_cast<size_t>(mat.width) * mat.height * mat.depth)
      << "Refusing to write an empty or inconsistent matrix to " << path;
  WriteFileAtomically(path, MatFileBytes(mat));
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
