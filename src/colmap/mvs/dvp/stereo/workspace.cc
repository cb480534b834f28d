// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/workspace.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "colmap/mvs/dvp/priors/prior_io.h"
#include "colmap/mvs/dvp/stereo/image_pyramid.h"
#include "colmap/mvs/dvp/util/depth_values.h"
#include "colmap/mvs/dvp/util/gray_image.h"
#include "colmap/mvs/dvp/util/mat_file.h"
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

// Why `path` is no map of width x height x depth, or "". A depth map's
// values must also be depths (0 or positive): finite alone let a negated
// map pass as finished.
std::string CheckMapFile(const std::string& path, const char* what, int width, int height,
                         int depth, bool holds_depths) {
  if (!ExistsFile(path)) return path + " is missing";
  FloatMat mat;
  try {
    mat = ReadMatFile(path, what);
  } catch (const std::exception& e) {
    return e.what();
  }
  if (mat.width != width || mat.height != height || mat.depth != depth) {
    return StringPrintf("%s is %dx%dx%d, not %dx%dx%d (its image's working size)", path.c_str(),
                        mat.width, mat.height, mat.depth, width, height, depth);
  }
  if (holds_depths) return DescribeInvalidDepths(mat.data, width, path);
  for (const float v : mat.data) {
    if (!std::isfinite(v)) return path + " holds NaN or infinite values";
  }
  return "";
}

void RemoveQuietly(const std::string& path) {
  std::error_code error;
  std::filesystem::remove(path, error);
}

}  // namespace

DvpWorkspace::DvpWorkspace(const std::string& workspace_path,
                           const std::string& workspace_format,
                           const std::string& config_path, const std::string& prior_path,
                           int max_image_size, const ShardSelection& shard)
    : paths_(workspace_path) {
  std::string format = workspace_format;
  StringToLower(&format);
  if (format != "colmap" && format != "pmvs") {
    throw std::runtime_error("--workspace_format must be COLMAP or PMVS, not '" +
                             workspace_format + "'.");
  }
  config_path_ = config_path.empty() ? paths_.PatchMatchConfigPath() : config_path;
  priors_dir_ = prior_path.empty() ? paths_.PriorsDir() : prior_path;
  // A prior folder the user named must exist: without it the run would
  // finish without the prior, as one before dvp_prior_extractor does, and a
  // typing error would pass for a result. The default folder may be absent.
  const auto check_prior_path = [&] {
    if (!prior_path.empty() && !ExistsDir(prior_path)) {
      throw std::runtime_error("--DvpPatchMatchStereo.prior_path " + prior_path +
                               " does not exist (or is no folder). Fix the path, or leave it "
                               "empty for " + paths_.PriorsDir() + ".");
    }
  };
  opened_ = std::make_unique<OpenedWorkspace>(
      paths_, format == "colmap" ? WorkspaceLayout::kColmap : WorkspaceLayout::kPmvs,
      "dvp_patch_match_stereo", shard, check_prior_path,
      std::vector<std::string>{paths_.DepthMapsDir(), paths_.NormalMapsDir(), ResumeDir()});
  ReadModel(format, max_image_size);
}

void DvpWorkspace::ReadModel(const std::string& format, int max_image_size) {
  model_ = StereoModel::Read(paths_.Root(), format);
  for (size_t i = 0; i < model_.NumImages(); ++i) {
    const Image& image = model_.GetImage(static_cast<int>(i));
    original_sizes_.emplace_back(image.GetWidth(), image.GetHeight());
  }
  if (max_image_size > 0) model_.Downsize(max_image_size);
}

std::vector<StereoProblem> DvpWorkspace::ReadProblems(double min_triangulation_angle_deg) const {
  return ReadStereoProblems(model_, config_path_, min_triangulation_angle_deg);
}

HostImage DvpWorkspace::ReadImage(int image_idx) const {
  const Image& image = model_.GetImage(image_idx);
  const int width = static_cast<int>(image.GetWidth());
  const int height = static_cast<int>(image.GetHeight());
  const auto [file_width, file_height] = original_sizes_.at(image_idx);
  const Grid<uint8_t> bytes = ReadGrayImage(
      image.GetPath(), file_width, file_height, width, height,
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
  // The prior's depth is metric camera z (0: none); a negative one would
  // set depth ranges and initial planes behind the camera.
  const std::string bad_depth = labels ? "" : DescribeInvalidDepths(map.data, map.width, path);
  if (!bad_depth.empty()) {
    throw std::runtime_error(bad_depth + ". Rerun colmap dvp_prior_extractor with "
                             "--DvpPriors.overwrite 1.");
  }
  const Image& image = model_.GetImage(image_idx);
  return ResampleNearest(map, static_cast<int>(image.GetWidth()),
                         static_cast<int>(image.GetHeight()));
}

std::string DvpWorkspace::DepthMapPath(int image_idx, MapType type) const {
  return paths_.DepthMapPath(ImageName(image_idx), type);
}

std::string DvpWorkspace::NormalMapPath(int image_idx, MapType type) const {
  return paths_.NormalMapPath(ImageName(image_idx), type);
}

std::string DvpWorkspace::ResumeDir() const { return paths_.ResumeDir(); }

std::string DvpWorkspace::PlanLockPath() const {
  return paths_.LockPrefix("dvp_patch_match_stereo") + ".plan.lock";
}

void DvpWorkspace::RemoveTemporariesOfDeadRuns() const { opened_->RemoveTemporariesOfDeadRuns(); }

std::string DvpWorkspace::CheckMaps(int image_idx, MapType type) const {
  const Image& image = model_.GetImage(image_idx);
  const int w = static_cast<int>(image.GetWidth()), h = static_cast<int>(image.GetHeight());
  const std::string depth =
      CheckMapFile(DepthMapPath(image_idx, type), "depth map", w, h, 1, /*holds_depths=*/true);
  if (!depth.empty()) return depth;
  return CheckMapFile(NormalMapPath(image_idx, type), "normal map", w, h, 3,
                      /*holds_depths=*/false);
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
                             const std::vector<Vec3>& normals) const {
  const size_t n = static_cast<size_t>(width) * height;
  FloatMat depth_map{width, height, 1, std::vector<float>(n)};
  FloatMat normal_map{width, height, 3, std::vector<float>(3 * n)};
  for (size_t i = 0; i < n; ++i) {
    const float d = depth[i] > 0 ? depth[i] : 0.0f;
    depth_map.data[i] = d;
    const Vec3 normal = d > 0 ? normals[i] : MakeVec3(0, 0, 0);
    normal_map.data[i] = normal.x;
    normal_map.data[n + i] = normal.y;
    normal_map.data[2 * n + i] = normal.z;
  }
  // The normal map first: stereo_fusion looks for maps by the depth map.
  const std::string normal_path = NormalMapPath(image_idx, type);
  const std::string depth_path = DepthMapPath(image_idx, type);
  try {
    WriteMatFile(normal_path, normal_map);
    WriteMatFile(depth_path, depth_map);
  } catch (...) {
    RemoveQuietly(normal_path);
    RemoveQuietly(depth_path);
    throw;
  }
}

void ThrowIfOutputBroken(const std::string& why) {
  if (why.empty()) return;
  throw std::runtime_error("An output of this run did not reach the disk intact: " + why +
                           ". Is the disk full? Rerun to recompute it.");
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
