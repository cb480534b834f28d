// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/workspace/opened_workspace.h"

#include <utility>

#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/mvs/dvp/util/sparse_model_errors.h"
#include "colmap/util/logging.h"
#include "colmap/util/misc.h"

namespace colmap {
namespace mvs {
namespace dvp {

void CheckWorkspace(const WorkspacePaths& paths, const WorkspaceLayout layout) {
  THROW_CHECK(ExistsDir(paths.Root()))
      << "Workspace " << paths.Root()
      << " does not exist (or is no folder); run colmap image_undistorter to make one.";
  if (layout == WorkspaceLayout::kPmvs) return;
  THROW_CHECK(ExistsDir(paths.SparseDir()) && ExistsDir(paths.ImagesDir()))
      << paths.Root()
      << " is not a COLMAP dense workspace: it needs images/ and sparse/ "
         "(run image_undistorter to make one).";
  FindSparseModelFiles(paths.SparseDir());
}

const WorkspacePaths& OpenedWorkspace::Checked(const WorkspacePaths& paths,
                                               const WorkspaceLayout layout,
                                               const std::function<void()>& command_checks) {
  CheckWorkspace(paths, layout);
  if (command_checks) command_checks();
  return paths;
}

OpenedWorkspace::OpenedWorkspace(const WorkspacePaths& paths, const WorkspaceLayout layout,
                                 const std::string& command, const ShardSelection& shard,
                                 const std::function<void()>& command_checks,
                                 std::vector<std::string> output_dirs)
    : paths_(Checked(paths, layout, command_checks)),
      locks_(paths_, command, shard),
      output_dirs_(std::move(output_dirs)) {
  for (const std::string& dir : output_dirs_) CheckWritableDir(dir);
  if (shard.All()) RemoveTemporariesOfDeadRuns();
}

void OpenedWorkspace::RemoveTemporariesOfDeadRuns() const {
  for (const std::string& dir : output_dirs_) RemoveStaleTemporaries(dir);
}

CompactSparseModel OpenedWorkspace::ReadModel(const SparseModelParts parts) const {
  return ReadCompactSparseModel(paths_.SparseDir(), parts);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
