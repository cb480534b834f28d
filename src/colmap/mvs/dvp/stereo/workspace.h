// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The files of one `colmap dvp_patch_match_stereo` run, and nothing else
// touches them: the COLMAP dense workspace read as patch_match_stereo reads
// it (sparse model, images, stereo/patch-match.cfg), the priors of
// dvp_prior_extractor (through prior_io's paths and readers), and the depth
// and normal maps it writes in COLMAP's format. It holds the workspace's
// lock (stereo/.dvp_patch_match_stereo.lock) for its lifetime, so one run
// at a time writes them; the pass states of a resumable run are
// PassCheckpoints' (in ResumeDir()).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/stereo/problem_config.h"
#include "colmap/mvs/dvp/stereo/stereo_model.h"
#include "colmap/mvs/dvp/util/shard_selection.h"
#include "colmap/mvs/dvp/workspace/opened_workspace.h"
#include "colmap/mvs/dvp/workspace/workspace_paths.h"

namespace colmap {
namespace mvs {
namespace dvp {

class DvpWorkspace {
 public:
  // Checks the format, then opens the workspace as both commands do
  // (workspace/opened_workspace.h: the workspace's checks, the prior_path
  // check, the lock, the output folders checked writable and rid of what
  // killed runs left there), and reads the model (util/compact_sparse_model's
  // checks) with its cameras downsized to max_image_size (> 0). An empty config_path is
  // stereo/patch-match.cfg, an empty prior_path stereo/dvp_priors (which
  // may be absent: a run without priors); a prior_path given must exist.
  // Throws naming the file and the fix. A run of one shard (`shard` not All())
  // shares the lock with the other shards, holds its shard's lock and
  // leaves the temporaries alone: their writers may run on other hosts.
  DvpWorkspace(const std::string& workspace_path, const std::string& workspace_format,
               const std::string& config_path, const std::string& prior_path,
               int max_image_size, const ShardSelection& shard = ShardSelection());

  const StereoModel& GetModel() const { return model_; }
  const std::string& ConfigPath() const { return config_path_; }
  const std::string& PriorsDir() const { return priors_dir_; }
  const std::string& ImageName(int image_idx) const { return model_.ImageName(image_idx); }

  // patch-match.cfg, as patch_match_stereo reads it.
  std::vector<StereoProblem> ReadProblems(double min_triangulation_angle_deg) const;

  // The image at its working size (max_image_size), gray levels 0..1. An
  // image file of another size than its camera throws naming both.
  HostImage ReadImage(int image_idx) const;

  // Whether the priors folder exists (dvp_prior_extractor has run).
  bool HasPriors() const;
  // The prior's label map and aligned depth of an image, resampled to its
  // working size. Throw naming the file when it is missing, of another
  // image's aspect ratio, or corrupt (non-finite values, negative depths).
  HostImage ReadLabels(int image_idx) const;
  HostImage ReadPriorDepth(int image_idx) const;

  // Outputs: stereo/{depth,normal}_maps/<image>.<type>.bin.
  std::string DepthMapPath(int image_idx, MapType type) const;
  std::string NormalMapPath(int image_idx, MapType type) const;
  std::string ResumeDir() const;
  // stereo/.dvp_patch_match_stereo.plan.lock: the few steps of a sharded
  // run that one shard at a time takes (starting the run, ending it).
  std::string PlanLockPath() const;
  // Removes the temporaries that dead runs left in the output folders.
  void RemoveTemporariesOfDeadRuns() const;
  // Why the maps of an image are no finished output, or "" when they are:
  // a missing or corrupt file, a size other than the image's working size,
  // non-finite values, a negative depth, or a depth map without its normal
  // map.
  std::string CheckMaps(int image_idx, MapType type) const;
  // A finished problem's depth map (resume), read as strictly as the priors.
  HostImage ReadDepthMap(int image_idx, MapType type) const;
  // Writes the depth map (depth <= 0: 0, invalid) and the camera-frame
  // normals of `planes` (0 where the depth is invalid), each atomically,
  // the normal map first. If either write fails, neither map is left.
  void WriteMaps(int image_idx, MapType type, int width, int height,
                 const std::vector<float>& depth, const std::vector<Vec3>& normals) const;

 private:
  void ReadModel(const std::string& format, int max_image_size);
  HostImage ReadPriorMap(const std::string& path, bool labels, int image_idx) const;

  WorkspacePaths paths_;
  std::unique_ptr<OpenedWorkspace> opened_;
  std::string config_path_;
  std::string priors_dir_;
  StereoModel model_;
  // Image sizes before max_image_size: the prior's maps have these.
  std::vector<std::pair<int, int>> original_sizes_;
};

// Throws, naming what failed, when `why` (CheckMaps's answer, or another
// output's) says an output of this run is not on the disk intact; a run
// that ends as a success has read back every output it wrote.
void ThrowIfOutputBroken(const std::string& why);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
