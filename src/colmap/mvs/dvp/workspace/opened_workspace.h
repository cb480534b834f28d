// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Opening a workspace: the one sequence of both commands. It checks that
// the folder is a workspace before anything is locked or written, runs the
// command's own checks of its inputs, takes the command's locks
// (command_locks.h), makes the output folders and checks that they are
// writable, and removes what killed runs left in them; the sparse model is
// then read through the one reader (util/compact_sparse_model.h).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "colmap/mvs/dvp/util/compact_sparse_model.h"
#include "colmap/mvs/dvp/util/shard_selection.h"
#include "colmap/mvs/dvp/workspace/command_locks.h"
#include "colmap/mvs/dvp/workspace/workspace_paths.h"

namespace colmap {
namespace mvs {
namespace dvp {

// A COLMAP dense workspace (images/, sparse/, stereo/), or a PMVS one, which
// dvp_patch_match_stereo reads through COLMAP's mvs::Model.
enum class WorkspaceLayout { kColmap, kPmvs };

// Throws std::invalid_argument naming the folder and the fix when the
// workspace's folder is missing or, for a COLMAP one, images/ or sparse/ or
// the model's files (util/sparse_model_errors.h's FindSparseModelFiles).
void CheckWorkspace(const WorkspacePaths& paths, WorkspaceLayout layout);

class OpenedWorkspace {
 public:
  // CheckWorkspace, then `command_checks` (the command's own, which throw
  // naming what is wrong), then `command`'s locks of `shard`; then each of
  // `output_dirs` is created if needed and checked writable, and a run of
  // everything removes the temporaries of dead runs from them. A shard
  // leaves them alone: their writers may run on other hosts.
  OpenedWorkspace(const WorkspacePaths& paths, WorkspaceLayout layout,
                  const std::string& command, const ShardSelection& shard,
                  const std::function<void()>& command_checks,
                  std::vector<std::string> output_dirs);

  const WorkspacePaths& Paths() const { return paths_; }

  // Removes the temporaries whose process is dead from the output folders.
  void RemoveTemporariesOfDeadRuns() const;

  // The sparse model of a COLMAP workspace, checked (ReadCompactSparseModel).
  CompactSparseModel ReadModel(SparseModelParts parts = SparseModelParts::kGeometry) const;

 private:
  // Runs the checks that precede the locks (a member's initializer).
  static const WorkspacePaths& Checked(const WorkspacePaths& paths, WorkspaceLayout layout,
                                       const std::function<void()>& command_checks);

  WorkspacePaths paths_;
  CommandLocks locks_;
  std::vector<std::string> output_dirs_;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
