// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Which images (or problems) one process of a sharded run takes: shard i of
// n ("i/n", 0-based: the items at positions i, i + n, i + 2n, ... of the
// command's order, so that shards of a sorted list stay balanced), or an
// explicit, comma-separated list of image names. Both commands shard the
// same way, so that a cluster driver can split them alike
// (tools/dvp_slurm.py). A process of a shard locks only its shard
// (LockFileName), so the shards of one workspace run at the same time.
#pragma once

#include <string>
#include <vector>

namespace colmap {
namespace mvs {
namespace dvp {

class ShardSelection {
 public:
  // Everything.
  ShardSelection() = default;
  // From the options `shard` ("i/n" or empty) and `image_names` (a list or
  // empty); at most one of them. Throws std::invalid_argument naming the
  // option `option_prefix`<name> and what is wrong.
  static ShardSelection Parse(const std::string& shard, const std::string& image_names,
                              const std::string& option_prefix);

  bool All() const { return num_shards_ == 1 && names_.empty(); }
  // Whether the item at `position` of the command's order, named `name`, is taken.
  bool Selects(size_t position, const std::string& name) const;
  // The names of an explicit list that `known` lacks (to name them in an error).
  std::vector<std::string> UnknownNames(const std::vector<std::string>& known) const;
  // "shard 1/3", "2 listed images" or "all".
  std::string Describe() const;
  // The lock file of this selection, `<prefix>.<key>.lock`: the key is
  // "shard1of3" or "images-<hash of the list>".
  std::string LockFileName(const std::string& prefix) const;

 private:
  int shard_index_ = 0;
  int num_shards_ = 1;
  std::vector<std::string> names_;  // sorted, unique
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
