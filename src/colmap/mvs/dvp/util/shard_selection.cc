// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/shard_selection.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include "colmap/util/string.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

bool ParseInt(const std::string& text, int* value) {
  if (text.empty() || text.size() > 9 ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return false;
  }
  *value = std::stoi(text);
  return true;
}

// FNV-1a: a short, stable key for a list of names.
uint32_t Hash(const std::vector<std::string>& names) {
  uint32_t h = 2166136261u;
  for (const std::string& name : names) {
    for (const char c : name + ",") h = (h ^ static_cast<uint8_t>(c)) * 16777619u;
  }
  return h;
}

}  // namespace

ShardSelection ShardSelection::Parse(const std::string& shard, const std::string& image_names,
                                     const std::string& option_prefix) {
  ShardSelection s;
  if (!shard.empty() && !image_names.empty()) {
    throw std::invalid_argument(option_prefix + "shard and " + option_prefix +
                                "image_names exclude each other; give one.");
  }
  if (!shard.empty()) {
    const size_t slash = shard.find('/');
    if (slash == std::string::npos || !ParseInt(shard.substr(0, slash), &s.shard_index_) ||
        !ParseInt(shard.substr(slash + 1), &s.num_shards_) || s.num_shards_ < 1 ||
        s.shard_index_ >= s.num_shards_) {
      throw std::invalid_argument(option_prefix + "shard must be i/n with 0 <= i < n, not '" +
                                  shard + "'.");
    }
  }
  for (std::string name : StringSplit(image_names, ",")) {
    StringTrim(&name);
    if (!name.empty()) s.names_.push_back(name);
  }
  if (!image_names.empty() && s.names_.empty()) {
    throw std::invalid_argument(option_prefix + "image_names lists no image: '" + image_names +
                                "'.");
  }
  std::sort(s.names_.begin(), s.names_.end());
  s.names_.erase(std::unique(s.names_.begin(), s.names_.end()), s.names_.end());
  return s;
}

bool ShardSelection::Selects(size_t position, const std::string& name) const {
  if (!names_.empty()) return std::binary_search(names_.begin(), names_.end(), name);
  return static_cast<int>(position % num_shards_) == shard_index_;
}

std::vector<std::string> ShardSelection::UnknownNames(const std::vector<std::string>& known) const {
  std::vector<std::string> unknown;
  for (const std::string& name : names_) {
    if (std::find(known.begin(), known.end(), name) == known.end()) unknown.push_back(name);
  }
  return unknown;
}

std::string ShardSelection::Describe() const {
  if (!names_.empty()) return std::to_string(names_.size()) + " listed images";
  if (num_shards_ > 1) {
    return "shard " + std::to_string(shard_index_) + "/" + std::to_string(num_shards_);
  }
  return "all";
}

std::string ShardSelection::LockFileName(const std::string& prefix) const {
  if (names_.empty()) {
    return prefix + ".shard" + std::to_string(shard_index_) + "of" +
           std::to_string(num_shards_) + ".lock";
  }
  char key[16];
  std::snprintf(key, sizeof(key), "%08x", Hash(names_));
  return prefix + ".images-" + key + ".lock";
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
