// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/pass_checkpoint.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/mvs/dvp/util/mat_file.h"
#include "colmap/util/logging.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

constexpr int kStateChannels = 4;  // depth, n.x, n.y, n.z

// Every field of KernelParams but the per-pass ones (pass_index, iteration,
// color, geometric), which the schedule fixes: the table's rows, by name,
// so that a new row is in the fingerprint too.
void DescribeKernelParams(const KernelParams& k, std::ostream* out) {
  VisitKernelParams(
      [&](const char* name, auto field) { *out << name << "=" << field(k) << "\n"; });
}

}  // namespace

PassCheckpoints::PassCheckpoints(std::string dir) : dir_(std::move(dir)) {}

std::string PassCheckpoints::ReadManifest() const {
  std::ifstream file(fs::path(dir_) / "run.txt", std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

void PassCheckpoints::WriteManifest(const std::string& manifest) const {
  WriteFileAtomically((fs::path(dir_) / "run.txt").string(), manifest);
}

std::string PassCheckpoints::StatePath(const std::string& image_name, int pass) const {
  return (fs::path(dir_) / (image_name + ".pass" + std::to_string(pass) + ".bin")).string();
}

void PassCheckpoints::Save(const std::string& image_name, int pass, int width, int height,
                           const std::vector<Plane>& planes) const {
  const size_t n = static_cast<size_t>(width) * height;
  THROW_CHECK_EQ(planes.size(), n);
  FloatMat mat{width, height, kStateChannels, std::vector<float>(n * kStateChannels)};
  for (size_t i = 0; i < n; ++i) {
    mat.data[i] = planes[i].depth;
    mat.data[n + i] = planes[i].n.x;
    mat.data[2 * n + i] = planes[i].n.y;
    mat.data[3 * n + i] = planes[i].n.z;
  }
  WriteMatFile(StatePath(image_name, pass), mat);
}

bool PassCheckpoints::Load(const std::string& image_name, int pass, int width, int height,
                           std::vector<Plane>* planes) const {
  const std::string path = StatePath(image_name, pass);
  if (!fs::is_regular_file(path)) return false;
  FloatMat mat;
  try {
    mat = ReadMatFile(path, "pass state");
  } catch (const std::exception& e) {
    LOG(WARNING) << e.what() << " It is recomputed.";
    return false;
  }
  if (mat.width != width || mat.height != height || mat.depth != kStateChannels) {
    LOG(WARNING) << "Pass state " << path << " is not " << width << "x" << height << "x"
                 << kStateChannels << "; it is recomputed.";
    return false;
  }
  const size_t n = static_cast<size_t>(width) * height;
  planes->resize(n);
  for (size_t i = 0; i < n; ++i) {
    (*planes)[i].depth = mat.data[i];
    (*planes)[i].n = MakeVec3(mat.data[n + i], mat.data[2 * n + i], mat.data[3 * n + i]);
  }
  return true;
}

void PassCheckpoints::Remove(const std::string& image_name, int pass) const {
  std::error_code error;
  fs::remove(StatePath(image_name, pass), error);
}

void PassCheckpoints::RemoveAll() const {
  std::error_code error;
  fs::remove_all(dir_, error);
  if (error) LOG(WARNING) << "Cannot remove " << dir_ << ": " << error.message();
}

std::string RunFingerprint(const KernelParams& params, int num_scales, bool geom_consistency,
                           int num_geom_passes, int max_image_size, bool init_from_prior_depth,
                           const std::string& priors, const std::vector<std::string>& problems) {
  std::ostringstream out;
  out.precision(9);
  out << "dvp_patch_match_stereo run\nnum_scales=" << num_scales
      << "\ngeom_consistency=" << geom_consistency << "\nnum_geom_passes=" << num_geom_passes
      << "\nmax_image_size=" << max_image_size
      << "\ninit_from_prior_depth=" << init_from_prior_depth << "\npriors=" << priors << "\n";
  DescribeKernelParams(params, &out);
  for (const std::string& problem : problems) out << "problem " << problem << "\n";
  return out.str();
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
