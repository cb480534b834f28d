// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/mono_depth.h"

#include "colmap/mvs/dvp/priors/prior_io.h"
#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/mvs/dvp/util/png_file.h"
#include "colmap/util/endian.h"
#include "colmap/util/logging.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include <FreeImage.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

constexpr float kInvalid = std::numeric_limits<float>::quiet_NaN();

std::string ReadBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  THROW_CHECK(file.is_open()) << "Cannot open depth map " << path
                              << ": the file is missing or unreadable.";
  return std::string((std::istreambuf_iterator<char>(file)),
                     std::istreambuf_iterator<char>());
}

std::string Lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) {
    return static_cast<char>(std::tolower(c));
  });
  return s;
}

// The value of `key` in NumPy's header dictionary, a Python literal such as
// {'descr': '<f4', 'fortran_order': False, 'shape': (345, 518), }.
std::string NpyHeaderValue(const std::string& header,
                           const std::string& key,
                           const std::string& path) {
  const size_t key_pos = header.find("'" + key + "'");
  THROW_CHECK_NE(key_pos, std::string::npos)
      << "Corrupt .npy file " << path << ": its header lacks '" << key
      << "'. Re-save it with numpy.save.";
  size_t pos = header.find(':', key_pos);
  THROW_CHECK_NE(pos, std::string::npos) << "Corrupt .npy header in " << path;
  ++pos;
  while (pos < header.size() && header[pos] == ' ') ++pos;
  size_t end = pos;
  if (pos < header.size() && header[pos] == '(') {
    end = header.find(')', pos);
    THROW_CHECK_NE(end, std::string::npos)
        << "Corrupt .npy header in " << path;
    return header.substr(pos + 1, end - pos - 1);
  }
  if (pos < header.size() && header[pos] == '\'') {
    end = header.find('\'', pos + 1);
    THROW_CHECK_NE(end, std::string::npos)
        << "Corrupt .npy header in " << path;
    return header.substr(pos + 1, end - pos - 1);
  }
  end = header.find_first_of(",}", pos);
  return header.substr(pos, end == std::string::npos ? end : end - pos);
}

// Where the header of a .npy file starts, and its length, by format version.
size_t NpyHeaderStart(const std::string& bytes, const std::string& path, size_t* header_len) {
  const int major = static_cast<unsigned char>(bytes[6]);
  size_t header_start = 0;
  if (major == 1) {
    *header_len = static_cast<unsigned char>(bytes[8]) |
                  (static_cast<size_t>(static_cast<unsigned char>(bytes[9]))
                   << 8);
    header_start = 10;
  } else if (major == 2 || major == 3) {
    THROW_CHECK_GE(bytes.size(), 12) << "Corrupt .npy file " << path;
    for (int i = 0; i < 4; ++i) {
      *header_len |= static_cast<size_t>(static_cast<unsigned char>(bytes[8 + i]))
                     << (8 * i);
    }
    header_start = 12;
  } else {
    THROW_CHECK(false) << "Unsupported .npy version " << major << " in "
                       << path << ". Re-save it with numpy.save.";
  }
  return header_start;
}

// The shape of a .npy map with its unit axes squeezed, so that (H, W, 1)
// and (1, H, W) read as (H, W).
std::vector<size_t> NpyDims(const std::string& header, const std::string& path) {
  std::vector<size_t> shape;
  std::stringstream shape_stream(NpyHeaderValue(header, "shape", path));
  std::string dim;
  while (std::getline(shape_stream, dim, ',')) {
    dim.erase(std::remove(dim.begin(), dim.end(), ' '), dim.end());
    if (dim.empty()) continue;
    THROW_CHECK(dim.find_first_not_of("0123456789") == std::string::npos)
        << "Corrupt .npy shape in " << path;
    shape.push_back(std::stoul(dim));
  }
  std::vector<size_t> dims;
  for (const size_t d : shape) {
    if (d != 1) dims.push_back(d);
  }
  while (dims.size() < 2 && shape.size() >= 2) dims.insert(dims.begin(), 1);
  THROW_CHECK_EQ(dims.size(), 2)
      << "Wrong shape in " << path
      << ": expected a single-channel map of shape (H, W).";
  return dims;
}

Grid<float> ReadNpy(const std::string& path) {
  const std::string bytes = ReadBytes(path);
  THROW_CHECK(bytes.size() >= 10 && bytes.compare(0, 6, "\x93NUMPY") == 0)
      << "Corrupt .npy file " << path
      << ": no NumPy magic string. Re-save it with numpy.save.";
  size_t header_len = 0;
  const size_t header_start = NpyHeaderStart(bytes, path, &header_len);
  THROW_CHECK_LE(header_start + header_len, bytes.size())
      << "Corrupt .npy file " << path << ": truncated header.";
  const std::string header = bytes.substr(header_start, header_len);

  const std::string descr = NpyHeaderValue(header, "descr", path);
  const bool fortran =
      NpyHeaderValue(header, "fortran_order", path).find("True") !=
      std::string::npos;
  size_t item_size = 0;
  if (descr == "<f4" || (descr == "=f4" && IsLittleEndian())) {
    item_size = 4;
  } else if (descr == "<f8" || (descr == "=f8" && IsLittleEndian())) {
    item_size = 8;
  } else {
    THROW_CHECK(false) << "Unsupported dtype '" << descr << "' in " << path
                       << ": save the map as float32 "
                          "(numpy: depth.astype(np.float32)).";
  }

  const std::vector<size_t> dims = NpyDims(header, path);
  const size_t height = dims[0];
  const size_t width = dims[1];
  THROW_CHECK(width > 0 && height > 0) << "Empty map in " << path;
  const size_t data_bytes = width * height * item_size;
  const size_t data_start = header_start + header_len;
  THROW_CHECK_EQ(bytes.size() - data_start, data_bytes)
      << "Corrupt .npy file " << path << ": shape (" << height << ", "
      << width << ") needs " << data_bytes << " data bytes, the file holds "
      << bytes.size() - data_start << " (truncated?).";

  Grid<float> map(static_cast<int>(width), static_cast<int>(height));
  for (size_t i = 0; i < width * height; ++i) {
    float value = 0;
    if (item_size == 4) {
      std::memcpy(&value, bytes.data() + data_start + 4 * i, 4);
      value = LittleEndianToNative(value);
    } else {
      double value64 = 0;
      std::memcpy(&value64, bytes.data() + data_start + 8 * i, 8);
      value = static_cast<float>(LittleEndianToNative(value64));
    }
    const size_t row = fortran ? i % height : i / width;
    const size_t col = fortran ? i / height : i % width;
    map.data[row * width + col] = value;
  }
  return map;
}

Grid<float> ReadPfm(const std::string& path) {
  const std::string bytes = ReadBytes(path);
  std::istringstream stream(bytes);
  std::string magic;
  long width = 0;
  long height = 0;
  double scale = 0;
  stream >> magic >> width >> height >> scale;
  THROW_CHECK(stream && (magic == "Pf" || magic == "PF"))
      << "Corrupt .pfm file " << path << ": bad header.";
  THROW_CHECK_EQ(magic, "Pf")
      << "The .pfm file " << path
      << " has 3 channels; save the depth as a single-channel (Pf) map.";
  THROW_CHECK(width > 0 && height > 0 && width <= 1000000 &&
              height <= 1000000 && scale != 0 && std::isfinite(scale))
      << "Corrupt .pfm file " << path << ": bad size or scale.";
  // Exactly one whitespace byte separates the header from the data.
  const size_t data_start = static_cast<size_t>(stream.tellg()) + 1;
  const size_t data_bytes = static_cast<size_t>(width) * height * 4;
  THROW_CHECK_EQ(bytes.size() - std::min(bytes.size(), data_start),
                 data_bytes)
      << "Corrupt .pfm file " << path << ": " << width << "x" << height
      << " needs " << data_bytes << " data bytes (truncated?).";
  const bool little_endian = scale < 0;
  Grid<float> map(static_cast<int>(width), static_cast<int>(height));
  for (long y = 0; y < height; ++y) {
    for (long x = 0; x < width; ++x) {
      float value = 0;
      std::memcpy(&value, bytes.data() + data_start + 4 * (y * width + x), 4);
      value = little_endian ? LittleEndianToNative(value)
                            : BigEndianToNative(value);
      // PFM rows run from the bottom of the image to the top.
      map(static_cast<int>(x), static_cast<int>(height - 1 - y)) = value;
    }
  }
  return map;
}

Grid<float> ReadPng16(const std::string& path) {
  FIBITMAP* bitmap = FreeImage_Load(FIF_PNG, path.c_str(), PNG_DEFAULT);
  THROW_CHECK(bitmap != nullptr)
      << "Cannot decode the PNG " << path << " (corrupt or truncated?).";
  const FREE_IMAGE_TYPE type = FreeImage_GetImageType(bitmap);
  const int bpp = static_cast<int>(FreeImage_GetBPP(bitmap));
  if (type != FIT_UINT16) {
    FreeImage_Unload(bitmap);
    THROW_CHECK(false) << "The depth PNG " << path << " is not a 16-bit "
                       << "grayscale PNG (" << bpp
                       << " bits per pixel). Save depth maps as 16-bit "
                          "grayscale PNG, .npy or .pfm.";
  }
  const int width = static_cast<int>(FreeImage_GetWidth(bitmap));
  const int height = static_cast<int>(FreeImage_GetHeight(bitmap));
  Grid<float> map(width, height);
  for (int y = 0; y < height; ++y) {
    const uint16_t* line = reinterpret_cast<const uint16_t*>(
        FreeImage_GetScanLine(bitmap, height - 1 - y));
    for (int x = 0; x < width; ++x) {
      map(x, y) = static_cast<float>(line[x]);
    }
  }
  FreeImage_Unload(bitmap);
  return map;
}

}  // namespace

Grid<float> ReadScalarMap(const std::string& path) {
  THROW_CHECK(std::filesystem::is_regular_file(path))
      << "Depth map " << path << " does not exist.";
  const std::string ext =
      Lowercase(std::filesystem::path(path).extension().string());
  Grid<float> map;
  if (ext == ".npy") {
    map = ReadNpy(path);
  } else if (ext == ".pfm") {
    map = ReadPfm(path);
  } else if (ext == ".png") {
    THROW_CHECK_NE(FreeImage_GetFileType(path.c_str(), 0), FIF_UNKNOWN)
        << "Corrupt PNG " << path << ": not an image file.";
    map = ReadPng16(path);
  } else if (ext == ".bin") {
    map = ReadFloatMat(path);
  } else {
    THROW_CHECK(false) << "Unknown depth map format '" << ext << "' of " << path
                       << ": use .npy, .pfm, 16-bit .png or COLMAP .bin.";
  }
  for (size_t i = 0; i < map.data.size(); ++i) {
    THROW_CHECK(std::isfinite(map.data[i]))
        << "Depth map " << path << " holds " << map.data[i] << " at pixel ("
        << i % map.width << ", " << i / map.width
        << "). Replace NaN/inf values (e.g. by 0 in a depth map) and retry.";
  }
  return map;
}

void WritePfm(const std::string& path, const Grid<float>& map) {
  std::string bytes = "Pf\n" + std::to_string(map.width) + " " + std::to_string(map.height) +
                      "\n-1\n";
  for (int y = map.height - 1; y >= 0; --y) {
    for (int x = 0; x < map.width; ++x) {
      const float le = NativeToLittleEndian(map(x, y));
      bytes.append(reinterpret_cast<const char*>(&le), 4);
    }
  }
  WriteFileAtomically(path, bytes);
}

void WritePng16(const std::string& path, const Grid<uint16_t>& map) {
  FIBITMAP* bitmap = FreeImage_AllocateT(FIT_UINT16, map.width, map.height);
  THROW_CHECK(bitmap != nullptr) << "Cannot allocate a 16-bit image for " << path;
  for (int y = 0; y < map.height; ++y) {
    uint16_t* line = reinterpret_cast<uint16_t*>(
        FreeImage_GetScanLine(bitmap, map.height - 1 - y));
    for (int x = 0; x < map.width; ++x) line[x] = map(x, y);
  }
  try {
    WritePngFile(path, bitmap);
  } catch (...) {
    FreeImage_Unload(bitmap);
    throw;
  }
  FreeImage_Unload(bitmap);
}

std::string FindMonoDepthFile(const std::string& folder,
                              const std::string& image_name) {
  namespace fs = std::filesystem;
  const fs::path with_ext = fs::path(folder) / image_name;
  fs::path without_ext = with_ext;
  without_ext.replace_extension();
  for (const char* ext : {".npy", ".pfm", ".png", ".bin"}) {
    for (const fs::path& base : {with_ext, without_ext}) {
      const fs::path candidate = base.string() + ext;
      if (fs::is_regular_file(candidate)) return candidate.string();
    }
  }
  return "";
}

Grid<float> ResampleToSize(const Grid<float>& map,
                           const int width,
                           const int height,
                           const std::string& path) {
  THROW_CHECK(width > 0 && height > 0 && !map.Empty());
  if (map.width == width && map.height == height) return map;
  // Accept what rounding one side to an integer (or to a multiple of a
  // network's patch size) can do to the other: one pixel of the smaller map.
  const double expected_height =
      static_cast<double>(map.width) * height / width;
  const double expected_width =
      static_cast<double>(map.height) * width / height;
  const bool same_aspect = std::abs(expected_height - map.height) <= 1.0 ||
                           std::abs(expected_width - map.width) <= 1.0;
  THROW_CHECK(same_aspect)
      << "Depth map " << path << " is " << map.width << "x" << map.height
      << " but its image is " << width << "x" << height
      << ": the aspect ratios differ, so the map belongs to another image "
         "or was cropped. Regenerate it from the workspace image.";
  Grid<float> out(width, height);
  const double sx = static_cast<double>(map.width) / width;
  const double sy = static_cast<double>(map.height) / height;
  for (int y = 0; y < height; ++y) {
    const double my = std::clamp((y + 0.5) * sy - 0.5, 0.0, map.height - 1.0);
    for (int x = 0; x < width; ++x) {
      const double mx =
          std::clamp((x + 0.5) * sx - 0.5, 0.0, map.width - 1.0);
      out(x, y) = SampleBilinear(map, mx, my);
    }
  }
  return out;
}

float SampleBilinear(const Grid<float>& map, const double x, const double y) {
  if (!(x >= 0 && y >= 0 && x <= map.width - 1 && y <= map.height - 1)) {
    return kInvalid;
  }
  const int x0 = std::min(static_cast<int>(x), map.width - 1);
  const int y0 = std::min(static_cast<int>(y), map.height - 1);
  const int x1 = std::min(x0 + 1, map.width - 1);
  const int y1 = std::min(y0 + 1, map.height - 1);
  const double fx = x - x0;
  const double fy = y - y0;
  const double v = (1 - fy) * ((1 - fx) * map(x0, y0) + fx * map(x1, y0)) +
                   fy * ((1 - fx) * map(x0, y1) + fx * map(x1, y1));
  return static_cast<float>(v);  // NaN taps propagate
}

void CheckNotNegated(const Grid<float>& map, const MapKind kind, const std::string& path) {
  size_t num_negative = 0;
  float lowest = 0, highest = -std::numeric_limits<float>::infinity();
  for (const float value : map.data) {
    num_negative += value < 0;
    lowest = std::min(lowest, value);
    highest = std::max(highest, value);
  }
  if (num_negative == 0 || highest > 0) return;
  const bool depth = kind == MapKind::kDepth;
  std::ostringstream why;
  why << "Depth map " << path << " holds no positive value (" << num_negative << " of "
      << map.data.size() << " pixels negative, from " << lowest << " to " << highest
      << "): it is negated. "
      << (depth ? "A depth is positive; save the depth with its sign (or pass "
                  "--DvpPriors.mono_depth_type inverse_depth if it holds inverse depth)."
                : "Relative inverse depth (Depth Anything V2) is >= 0 and larger nearer; "
                  "save the network's output with its sign (or pass "
                  "--DvpPriors.mono_depth_type depth if it holds depth).");
  throw std::invalid_argument(why.str());
}

Grid<float> ToInverseDepth(const Grid<float>& map, const MapKind kind) {
  if (kind == MapKind::kInverseDepth) return map;
  Grid<float> out(map.width, map.height);
  for (size_t i = 0; i < map.data.size(); ++i) {
    out.data[i] = map.data[i] > 0 ? 1.0f / map.data[i] : kInvalid;
  }
  return out;
}

namespace {

// |s * value + t - target| / target of a (map value, target) sample.
double RelativeResidual(double s, double t, const std::pair<double, double>& sample) {
  return std::abs(s * sample.first + t - sample.second) / sample.second;
}

// Least squares on the inliers' relative residuals (each equation weighted
// by 1/target), a few rounds, from the RANSAC estimate (s, t).
void RefineAlignment(const std::vector<std::pair<double, double>>& samples,
                     double inlier_threshold, double* best_s, double* best_t) {
  for (int round = 0; round < 5; ++round) {
    double saa = 0, sab = 0, sbb = 0, say = 0, sby = 0;
    int count = 0;
    for (const auto& sample : samples) {
      if (RelativeResidual(*best_s, *best_t, sample) > inlier_threshold) {
        continue;
      }
      const double w = 1.0 / sample.second;
      const double a = sample.first * w;
      const double b = w;
      const double y = 1.0;  // target * w
      saa += a * a;
      sab += a * b;
      sbb += b * b;
      say += a * y;
      sby += b * y;
      ++count;
    }
    const double det = saa * sbb - sab * sab;
    if (count < 2 || std::abs(det) <= 1e-300) break;
    const double s = (say * sbb - sab * sby) / det;
    const double t = (saa * sby - sab * say) / det;
    if (!(s > 0) || !std::isfinite(t)) break;
    *best_s = s;
    *best_t = t;
  }
}

// Pairs (map value, target inverse depth) of the points with depth whose
// map value is finite.
std::vector<std::pair<double, double>> AlignmentSamples(
    const Grid<float>& inverse_depth, const std::vector<DepthObservation>& points) {
  std::vector<std::pair<double, double>> samples;
  for (const DepthObservation& point : points) {
    if (!(point.depth > 0)) continue;
    const float value = SampleBilinear(inverse_depth, point.x - 0.5, point.y - 0.5);
    if (std::isfinite(value)) samples.emplace_back(value, 1.0 / point.depth);
  }
  return samples;
}

// RANSAC over pairs of samples (a fixed seed: the same alignment every
// run): the positive scale and shift with the most inliers. Returns their
// number, -1 when no pair gave a positive scale.
int RansacAlignment(const std::vector<std::pair<double, double>>& samples,
                    double inlier_threshold, int iterations, double* best_s, double* best_t) {
  const auto count_inliers = [&](double s, double t) {
    int count = 0;
    for (const auto& sample : samples) {
      count += RelativeResidual(s, t, sample) <= inlier_threshold;
    }
    return count;
  };
  std::mt19937 rng(12345);
  std::uniform_int_distribution<size_t> pick(0, samples.size() - 1);
  int best_count = -1;
  for (int it = 0; it < iterations; ++it) {
    const auto& a = samples[pick(rng)];
    const auto& b = samples[pick(rng)];
    if (std::abs(a.first - b.first) <= 1e-12 * std::abs(a.first)) continue;
    const double s = (a.second - b.second) / (a.first - b.first);
    if (!(s > 0)) continue;
    const double t = a.second - s * a.first;
    const int count = count_inliers(s, t);
    if (count > best_count) {
      best_count = count;
      *best_s = s;
      *best_t = t;
    }
  }
  return best_count;
}

}  // namespace

Alignment AlignToPoints(const Grid<float>& inverse_depth,
                        const std::vector<DepthObservation>& points,
                        const int min_points,
                        const double inlier_threshold,
                        const int iterations) {
  const std::vector<std::pair<double, double>> samples = AlignmentSamples(inverse_depth, points);
  Alignment result;
  result.num_points = static_cast<int>(samples.size());
  if (result.num_points < std::max(2, min_points)) return result;
  double best_s = 0;
  double best_t = 0;
  if (RansacAlignment(samples, inlier_threshold, iterations, &best_s, &best_t) < 2) return result;
  RefineAlignment(samples, inlier_threshold, &best_s, &best_t);

  std::vector<double> residuals;
  for (const auto& sample : samples) {
    const double r = RelativeResidual(best_s, best_t, sample);
    if (r <= inlier_threshold) residuals.push_back(r);
  }
  if (residuals.size() < 2) return result;
  std::nth_element(residuals.begin(),
                   residuals.begin() + residuals.size() / 2,
                   residuals.end());
  result.success = true;
  result.scale = best_s;
  result.shift = best_t;
  result.num_inliers = static_cast<int>(residuals.size());
  result.median_residual = residuals[residuals.size() / 2];
  return result;
}

Grid<float> ApplyAlignment(const Grid<float>& inverse_depth,
                           const Alignment& alignment) {
  Grid<float> out(inverse_depth.width, inverse_depth.height);
  for (size_t i = 0; i < out.data.size(); ++i) {
    const double w = alignment.scale * inverse_depth.data[i] + alignment.shift;
    out.data[i] = w > 0 ? static_cast<float>(w) : kInvalid;  // NaN stays NaN
  }
  return out;
}

Grid<float> InverseToDepth(const Grid<float>& inverse_depth) {
  Grid<float> out(inverse_depth.width, inverse_depth.height);
  for (size_t i = 0; i < out.data.size(); ++i) {
    const float w = inverse_depth.data[i];
    out.data[i] = (std::isfinite(w) && w > 0) ? 1.0f / w : 0.0f;
  }
  return out;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
