// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/workspace.h"

#include <cmath>
#include <stdexcept>

#include "colmap/mvs/dvp/priors/prior_io.h"
#include "colmap/mvs/dvp/stereo/image_pyramid.h"
#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/mvs/dvp/util/gray_image.h"
#include "colmap/mvs/mat.h"
#include "colmap/util/misc.h"
#include "colmap/util/string.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

HostImage ToHostImage(Grid<float> grid) {
  HostImage image;
  image.width = grid.width;
  image.height = grid.height;
  image.data = std::move(grid.data);
  return image;
}

void WriteMatAtomically(const Mat<float>& mat, const std::string& path) {
  WriteAtomically(path, [&mat](const std::string& tmp) {
    mat.Write(tmp);
    return true;
  });
}

}  // namespace

const char* MapTypeName(MapType type) {
  return type == MapType::kGeometric ? "geometric" : "photometric";
}

DvpWorkspace::DvpWorkspace(const std::string& workspace_path,
                           const std::string& workspace_format,
                           const std::string& config_path, const std::string& prior_path,
                           int max_image_size)
    : workspace_path_(workspace_path) {
  std::string format = workspace_format;
  StringToLower(&format);
  if (format != "colmap" && format != "pmvs") {
    throw std::runtime_error("--workspace_format must be COLMAP or PMVS, not '" +
                             workspace_format + "'.");
  }
  if (!ExistsDir(workspace_path)) {
    throw std::runtime_error("Workspace " + workspace_path + " does not exist.");
  }
  const std::string stereo_path = JoinPaths(workspace_path, "stereo");
  config_path_ = config_path.empty() ? JoinPaths(stereo_path, "patch-match.cfg") : config_path;
  priors_dir_ = prior_path.empty() ? PriorsDirectory(workspace_path) : prior_path;
  depth_dir_ = JoinPaths(stereo_path, "depth_maps");
  normal_dir_ = JoinPaths(stereo_path, "normal_maps");
  CreateDirIfNotExists(depth_dir_);
  CreateDirIfNotExists(normal_dir_);
  ReadModel(format, max_image_size);
}

void DvpWorkspace::ReadModel(const std::string& format, int max_image_size) {
  if (format == "colmap") {
    const std::string sparse = JoinPaths(workspace_path_, "sparse");
    if (!ExistsFile(JoinPaths(sparse, "images.bin")) &&
        !ExistsFile(JoinPaths(sparse, "images.txt"))) {
      throw std::runtime_error("No sparse model in " + sparse +
                               " (images.bin or images.txt); run colmap image_undistorter first.");
    }
  }
  model_.Read(workspace_path_, format);
  for (auto& image : model_.images) {
    original_sizes_.emplace_back(image.GetWidth(), image.GetHeight());
    if (max_image_size > 0) image.Downsize(max_image_size, max_image_size);
  }
}

std::vector<StereoProblem> DvpWorkspace::ReadProblems(double min_triangulation_angle_deg) const {
  return ReadStereoProblems(model_, config_path_, min_triangulation_angle_deg);
}

HostImage DvpWorkspace::ReadImage(int image_idx) const {
  const Image& image = model_.images.at(image_idx);
  const int width = static_cast<int>(image.GetWidth());
  const int height = static_cast<int>(image.GetHeight());
  const Grid<uint8_t> bytes = ReadGrayImage(
      image.GetPath(), width, height,
      "The workspace's images/ must hold every image of sparse/ (run colmap "
      "image_undistorter again).");
  HostImage gray;
  gray.width = width;
  gray.height = height;
  gray.data.resize(bytes.data.size());
  for (size_t i = 0; i < bytes.data.size(); ++i) gray.data[i] = bytes.data[i] / 255.0f;
  return gray;
}

bool DvpWorkspace::HasPriors() const { return ExistsDir(priors_dir_); }

HostImage DvpWorkspace::ReadLabels(int image_idx) const {
  const std::string path = LabelMapPath(priors_dir_, ImageName(image_idx));
  if (!ExistsFile(path)) {
    throw std::runtime_error("Prior label map " + path +
                             " is missing; run colmap dvp_prior_extractor on this workspace "
                             "(or --DvpPatchMatchStereo.edge_aligned_anchors 0).");
  }
  return ReadPriorMap(path, /*labels=*/true, image_idx);
}

HostImage DvpWorkspace::ReadPriorDepth(int image_idx) const {
  const std::string path = PriorDepthPath(priors_dir_, ImageName(image_idx));
  if (!ExistsFile(path)) {
    throw std::runtime_error("Prior depth map " + path +
                             " is missing; run colmap dvp_prior_extractor on this workspace.");
  }
  return ReadPriorMap(path, /*labels=*/false, image_idx);
}

// A prior map (read through prior_io, the priors' only interface) must have
// the image's aspect ratio (it is resampled to the working size); anything
// else is a map of another image.
HostImage DvpWorkspace::ReadPriorMap(const std::string& path, bool labels, int image_idx) const {
  HostImage map;
  if (labels) {
    const LabelMap label_map = ReadLabelMap(path);
    map.width = label_map.width;
    map.height = label_map.height;
    map.data.assign(label_map.data.begin(), label_map.data.end());
  } else {
    map = ToHostImage(ReadFloatMat(path));
  }
  const auto [orig_width, orig_height] = original_sizes_.at(image_idx);
  const double aspect_map = static_cast<double>(map.width) / map.height;
  const double aspect_img = static_cast<double>(orig_width) / orig_height;
  if (std::abs(aspect_map - aspect_img) > 0.02 * aspect_img) {
    throw std::runtime_error(path + " is " + std::to_string(map.width) + "x" +
                             std::to_string(map.height) + " but its image is " +
                             std::to_string(orig_width) + "x" + std::to_string(orig_height) +
                             "; rerun colmap dvp_prior_extractor on this workspace.");
  }
  for (float v : map.data) {
    if (!std::isfinite(v)) {
      throw std::runtime_error(path + " contains NaN or infinite values; rerun "
                               "colmap dvp_prior_extractor.");
    }
  }
  const Image& image = model_.images.at(image_idx);
  return ResampleNearest(map, static_cast<int>(image.GetWidth()),
                         static_cast<int>(image.GetHeight()));
}

std::string DvpWorkspace::DepthMapPath(int image_idx, MapType type) const {
  return JoinPaths(depth_dir_, ImageName(image_idx) + "." + MapTypeName(type) + ".bin");
}

std::string DvpWorkspace::NormalMapPath(int image_idx, MapType type) const {
  return JoinPaths(normal_dir_, ImageName(image_idx) + "." + MapTypeName(type) + ".bin");
}

bool DvpWorkspace::HasMaps(int image_idx, MapType type) const {
  return ExistsFile(DepthMapPath(image_idx, type)) && ExistsFile(NormalMapPath(image_idx, type));
}

HostImage DvpWorkspace::ReadDepthMap(int image_idx, MapType type) const {
  try {
    return ToHostImage(ReadFloatMat(DepthMapPath(image_idx, type)));
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) +
                             " Delete it to recompute this problem, or pass "
                             "--DvpPatchMatchStereo.overwrite 1.");
  }
}

void DvpWorkspace::WriteMaps(int image_idx, MapType type, int width, int height,
                             const std::vector<float>& depth,
                             const std::vector<Plane>& planes) const {
  Mat<float> depth_map(width, height, 1);
  Mat<float> normal_map(width, height, 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * width + x;
      const float d = depth[i] > 0 ? depth[i] : 0.0f;
      depth_map.Set(y, x, d);
      const Vec3 n = d > 0 ? planes[i].n : MakeVec3(0, 0, 0);
      normal_map.Set(y, x, 0, n.x);
      normal_map.Set(y, x, 1, n.y);
      normal_map.Set(y, x, 2, n.z);
    }
  }
  // The normal map first: stereo_fusion and resume look at the depth map.
  WriteMatAtomically(normal_map, NormalMapPath(image_idx, type));
  WriteMatAtomically(depth_map, DepthMapPath(image_idx, type));
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
