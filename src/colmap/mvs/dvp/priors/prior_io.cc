// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/prior_io.h"

#include "colmap/mvs/dvp/util/depth_values.h"
#include "colmap/mvs/dvp/util/mat_file.h"
#include "colmap/mvs/dvp/util/png_file.h"
#include "colmap/mvs/dvp/util/gray_image.h"
#include "colmap/mvs/dvp/workspace/workspace_paths.h"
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

Grid<float> ParseMat(const std::string& path, const std::string& what) {
  FloatMat file = ReadMatFile(path, what);
  THROW_CHECK_EQ(file.depth, 1)
      << "Wrong " << what << " " << path << ": it has " << file.depth
      << " channels, expected 1 (a normal map or similar was given?).";
  Grid<float> mat(file.width, file.height);
  mat.data = std::move(file.data);
  return mat;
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
  WriteMatFile(path, FloatMat{mat.width, mat.height, 1, mat.data});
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

namespace {

// A bitmap of the image's size for the PNG at `path`.
template <typename T>
Bitmap AllocateBitmap(const std::string& path, const Grid<T>& image, const bool as_rgb) {
  Bitmap bitmap;
  THROW_CHECK(bitmap.Allocate(image.width, image.height, as_rgb))
      << "Cannot allocate a " << image.width << "x" << image.height
      << " image for " << path;
  return bitmap;
}

}  // namespace

void WriteGrayPng(const std::string& path, const Grid<uint8_t>& image) {
  Bitmap bitmap = AllocateBitmap(path, image, /*as_rgb=*/false);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      bitmap.SetPixel(x, y, BitmapColor<uint8_t>(image(x, y)));
    }
  }
  WritePngFile(path, bitmap);
}

void WriteRgbPng(const std::string& path, const Grid<Rgb>& image) {
  Bitmap bitmap = AllocateBitmap(path, image, /*as_rgb=*/true);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb& c = image(x, y);
      bitmap.SetPixel(x, y, BitmapColor<uint8_t>(c.r, c.g, c.b));
    }
  }
  WritePngFile(path, bitmap);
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
  return WorkspacePaths(workspace_path).PriorsDir();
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

std::string CheckPriorOutputs(const std::string& priors_dir,
                              const std::string& image_name,
                              const int width,
                              const int height) {
  const auto size_error = [&](const std::string& path, int w, int h) {
    return path + " is " + std::to_string(w) + "x" + std::to_string(h) +
           ", not its image's " + std::to_string(width) + "x" +
           std::to_string(height);
  };
  const std::string labels_path = LabelMapPath(priors_dir, image_name);
  const std::string edges_path = EdgeMapPath(priors_dir, image_name);
  const std::string depth_path = PriorDepthPath(priors_dir, image_name);
  for (const std::string& path : {labels_path, edges_path, depth_path}) {
    if (!std::filesystem::is_regular_file(path)) return path + " is missing";
  }
  try {
    const LabelMap labels = ReadLabelMap(labels_path);
    if (labels.width != width || labels.height != height) {
      return size_error(labels_path, labels.width, labels.height);
    }
    const Grid<uint8_t> edges = ReadGrayPng(edges_path);
    if (edges.width != width || edges.height != height) {
      return size_error(edges_path, edges.width, edges.height);
    }
    const Grid<float> depth = ReadFloatMat(depth_path);
    if (depth.width != width || depth.height != height) {
      return size_error(depth_path, depth.width, depth.height);
    }
    const std::string bad_depth = DescribeInvalidDepths(depth.data, depth.width, depth_path);
    if (!bad_depth.empty()) return bad_depth;
  } catch (const std::exception& error) {
    return error.what();
  }
  return "";
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
