// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/prior_io.h"

#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/mvs/dvp/util/gray_image.h"
#include "colmap/sensor/bitmap.h"
#include "colmap/util/endian.h"
#include "colmap/util/logging.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Parses one `<digits>&` field of a Mat header. COLMAP's own reader accepts
// anything `operator>>` accepts; we are strict so that a corrupt file fails
// here, with its name, instead of producing a garbage image.
bool ParseHeaderField(const std::string& bytes, size_t* pos, size_t* value) {
  size_t digits = 0;
  *value = 0;
  while (*pos < bytes.size() && bytes[*pos] >= '0' && bytes[*pos] <= '9' &&
         digits < 10) {
    *value = *value * 10 + static_cast<size_t>(bytes[*pos] - '0');
    ++*pos;
    ++digits;
  }
  if (digits == 0 || *pos >= bytes.size() || bytes[*pos] != '&') {
    return false;
  }
  ++*pos;
  return true;
}

std::string ReadWholeFile(const std::string& path, const std::string& what) {
  std::ifstream file(path, std::ios::binary);
  THROW_CHECK(file.is_open())
      << "Cannot open " << what << " " << path
      << ": the file is missing or unreadable.";
  std::string bytes((std::istreambuf_iterator<char>(file)),
                    std::istreambuf_iterator<char>());
  THROW_CHECK(!file.bad()) << "Error while reading " << what << " " << path;
  return bytes;
}

Grid<float> ParseMat(const std::string& path, const std::string& what) {
  const std::string bytes = ReadWholeFile(path, what);
  size_t pos = 0;
  size_t width = 0;
  size_t height = 0;
  size_t depth = 0;
  const bool header_ok = ParseHeaderField(bytes, &pos, &width) &&
                         ParseHeaderField(bytes, &pos, &height) &&
                         ParseHeaderField(bytes, &pos, &depth);
  THROW_CHECK(header_ok)
      << "Corrupt " << what << " " << path
      << ": it does not start with the COLMAP Mat header `W&H&D&`. "
         "Regenerate the file.";
  THROW_CHECK(width > 0 && height > 0 && width <= 1000000 &&
              height <= 1000000)
      << "Corrupt " << what << " " << path << ": implausible size " << width
      << "x" << height << ". Regenerate the file.";
  THROW_CHECK_EQ(depth, 1)
      << "Wrong " << what << " " << path << ": it has " << depth
      << " channels, expected 1 (a normal map or similar was given?).";
  const size_t expected = width * height * sizeof(float);
  const size_t actual = bytes.size() - pos;
  THROW_CHECK_EQ(actual, expected)
      << "Corrupt " << what << " " << path << ": the header says " << width
      << "x" << height << " (" << expected << " data bytes) but " << actual
      << " data bytes follow (truncated or padded). Regenerate the file.";

  Grid<float> mat(static_cast<int>(width), static_cast<int>(height));
  std::memcpy(mat.data.data(), bytes.data() + pos, expected);
  if (!IsLittleEndian()) {
    for (float& value : mat.data) {
      value = LittleEndianToNative(value);
    }
  }
  return mat;
}

bool SerializeMat(const std::string& path, const Grid<float>& mat) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file.is_open()) {
    return false;
  }
  file << mat.width << "&" << mat.height << "&" << 1 << "&";
  if (IsLittleEndian()) {
    file.write(reinterpret_cast<const char*>(mat.data.data()),
               static_cast<std::streamsize>(mat.data.size() * sizeof(float)));
  } else {
    for (const float value : mat.data) {
      const float le = NativeToLittleEndian(value);
      file.write(reinterpret_cast<const char*>(&le), sizeof(float));
    }
  }
  file.close();
  return !file.fail();
}

std::string OutputPath(const std::string& priors_dir,
                       const std::string& image_name,
                       const std::string& suffix) {
  return (std::filesystem::path(priors_dir) / (image_name + suffix)).string();
}

}  // namespace

Grid<float> ReadFloatMat(const std::string& path) {
  return ParseMat(path, "COLMAP Mat file");
}

void WriteFloatMat(const std::string& path, const Grid<float>& mat) {
  THROW_CHECK(mat.width > 0 && mat.height > 0 &&
              mat.data.size() == static_cast<size_t>(mat.width) * mat.height)
      << "Refusing to write an empty or inconsistent matrix to " << path;
  WriteAtomically(path, [&mat](const std::string& tmp) {
    return SerializeMat(tmp, mat);
  });
}

LabelMap ReadLabelMap(const std::string& path) {
  const Grid<float> mat = ParseMat(path, "DVP label map");
  LabelMap labels(mat.width, mat.height);
  for (size_t i = 0; i < mat.data.size(); ++i) {
    const float value = mat.data[i];
    // Ids are stored as floats because the Mat format is float; they are
    // exact only below 2^24, which no image reaches.
    THROW_CHECK(std::isfinite(value) && value >= -1.0f &&
                value < 16777216.0f && value == std::floor(value))
        << "Corrupt DVP label map " << path << ": pixel (" << i % mat.width
        << ", " << i / mat.width << ") holds " << value
        << ", not an integer >= -1. Re-run dvp_prior_extractor with "
           "--DvpPriors.overwrite 1.";
    labels.data[i] = static_cast<int32_t>(value);
  }
  return labels;
}

void WriteLabelMap(const std::string& path, const LabelMap& labels) {
  Grid<float> mat(labels.width, labels.height);
  for (size_t i = 0; i < labels.data.size(); ++i) {
    THROW_CHECK_GE(labels.data[i], kBoundaryLabel)
        << "Invalid label while writing " << path;
    mat.data[i] = static_cast<float>(labels.data[i]);
  }
  WriteFloatMat(path, mat);
}

Grid<uint8_t> ReadGrayPng(const std::string& path) {
  return ReadGrayImage(path);
}

void WriteGrayPng(const std::string& path, const Grid<uint8_t>& image) {
  Bitmap bitmap;
  THROW_CHECK(bitmap.Allocate(image.width, image.height, /*as_rgb=*/false))
      << "Cannot allocate a " << image.width << "x" << image.height
      << " image for " << path;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      bitmap.SetPixel(x, y, BitmapColor<uint8_t>(image(x, y)));
    }
  }
  // Bitmap::Write picks the format from the extension and falls back to PNG
  // for the unknown `.tmp`, which is what we want.
  WriteAtomically(path, [&bitmap](const std::string& tmp) {
    return bitmap.Write(tmp);
  });
}

void WriteRgbPng(const std::string& path, const Grid<Rgb>& image) {
  Bitmap bitmap;
  THROW_CHECK(bitmap.Allocate(image.width, image.height, /*as_rgb=*/true))
      << "Cannot allocate a " << image.width << "x" << image.height
      << " image for " << path;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb& c = image(x, y);
      bitmap.SetPixel(x, y, BitmapColor<uint8_t>(c.r, c.g, c.b));
    }
  }
  WriteAtomically(path, [&bitmap](const std::string& tmp) {
    return bitmap.Write(tmp);
  });
}

Grid<Rgb> RenderLabels(const Grid<int32_t>& labels, const Grid<float>* gray) {
  Grid<Rgb> image(labels.width, labels.height);
  for (size_t i = 0; i < labels.data.size(); ++i) {
    const int32_t label = labels.data[i];
    if (label < 0) continue;
    // Knuth's multiplicative hash spreads neighbouring ids over the colours.
    const uint32_t h = static_cast<uint32_t>(label + 1) * 2654435761u;
    Rgb color{static_cast<uint8_t>(64 + (h >> 24) % 192),
              static_cast<uint8_t>(64 + (h >> 16) % 192),
              static_cast<uint8_t>(64 + (h >> 8) % 192)};
    if (gray != nullptr) {
      const float g = 0.5f * std::clamp(gray->data[i], 0.0f, 255.0f);
      color.r = static_cast<uint8_t>(0.5f * color.r + g);
      color.g = static_cast<uint8_t>(0.5f * color.g + g);
      color.b = static_cast<uint8_t>(0.5f * color.b + g);
    }
    image.data[i] = color;
  }
  return image;
}

Grid<uint8_t> RenderInverseDepth(const Grid<float>& inverse_depth) {
  std::vector<float> values;
  for (const float w : inverse_depth.data) {
    if (std::isfinite(w)) values.push_back(w);
  }
  Grid<uint8_t> image(inverse_depth.width, inverse_depth.height, 0);
  if (values.empty()) return image;
  std::sort(values.begin(), values.end());
  const float lo = values[values.size() / 100];
  const float hi = values[values.size() - 1 - values.size() / 100];
  const float range = hi > lo ? hi - lo : 1.0f;
  for (size_t i = 0; i < image.data.size(); ++i) {
    const float w = inverse_depth.data[i];
    if (!std::isfinite(w)) continue;
    image.data[i] = static_cast<uint8_t>(
        1 + std::clamp((w - lo) / range, 0.0f, 1.0f) * 254.0f);
  }
  return image;
}

std::string PriorsDirectory(const std::string& workspace_path) {
  return (std::filesystem::path(workspace_path) / "stereo" / "dvp_priors")
      .string();
}

std::string LabelMapPath(const std::string& priors_dir,
                         const std::string& image_name) {
  return OutputPath(priors_dir, image_name, ".labels.bin");
}

std::string EdgeMapPath(const std::string& priors_dir,
                        const std::string& image_name) {
  return OutputPath(priors_dir, image_name, ".edges.png");
}

std::string PriorDepthPath(const std::string& priors_dir,
                           const std::string& image_name) {
  return OutputPath(priors_dir, image_name, ".depth.bin");
}

std::string PreviewPath(const std::string& priors_dir,
                        const std::string& image_name,
                        const std::string& what) {
  return OutputPath(priors_dir, image_name, "." + what + ".png");
}

bool PriorOutputsExist(const std::string& priors_dir,
                       const std::string& image_name) {
  namespace fs = std::filesystem;
  return fs::is_regular_file(LabelMapPath(priors_dir, image_name)) &&
         fs::is_regular_file(EdgeMapPath(priors_dir, image_name)) &&
         fs::is_regular_file(PriorDepthPath(priors_dir, image_name));
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
