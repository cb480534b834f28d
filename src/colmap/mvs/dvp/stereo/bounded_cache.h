// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// A least-recently-used cache bounded in bytes, for what the controller
// reads per image (pyramids, prior maps, source depths): host memory then
// stays at the cache's bound plus what the problems in flight hold, however
// many images the workspace has (--DvpPatchMatchStereo.cache_size).
#pragma once

#include <cstddef>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

namespace colmap {
namespace mvs {
namespace dvp {

template <typename Key, typename Value>
class BoundedCache {
 public:
  using Loader = std::function<Value(const Key&)>;
  using Sizer = std::function<size_t(const Value&)>;

  BoundedCache(size_t max_bytes, Loader load, Sizer bytes)
      : max_bytes_(max_bytes), load_(std::move(load)), bytes_(std::move(bytes)) {}

  // The value of `key`, loaded when missing. The caller's pointer keeps an
  // evicted value alive until it lets go. Thread-safe; a value is loaded
  // once even when several threads ask for it at the same time.
  std::shared_ptr<const Value> Get(const Key& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(key);
    if (it != entries_.end()) {
      order_.splice(order_.begin(), order_, it->second.position);
      return it->second.value;
    }
    auto value = std::make_shared<const Value>(load_(key));
    ++num_loads_;
    const size_t size = bytes_(*value);
    order_.push_front(key);
    entries_[key] = Entry{value, size, order_.begin()};
    total_bytes_ += size;
    EvictBeyondBound();
    return value;
  }

  // Drops the entries `drop` selects, e.g. the depths of a finished pass.
  void EraseIf(const std::function<bool(const Key&)>& drop) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end();) {
      if (!drop(it->first)) {
        ++it;
        continue;
      }
      total_bytes_ -= it->second.bytes;
      order_.erase(it->second.position);
      it = entries_.erase(it);
    }
  }

  size_t Bytes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return total_bytes_;
  }
  int NumLoads() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return num_loads_;
  }

 private:
  struct Entry {
    std::shared_ptr<const Value> value;
    size_t bytes = 0;
    typename std::list<Key>::iterator position;
  };

  // The newest entry always stays: a value larger than the bound is still
  // used, once.
  void EvictBeyondBound() {
    while (total_bytes_ > max_bytes_ && order_.size() > 1) {
      auto it = entries_.find(order_.back());
      total_bytes_ -= it->second.bytes;
      entries_.erase(it);
      order_.pop_back();
    }
  }

  const size_t max_bytes_;
  const Loader load_;
  const Sizer bytes_;
  mutable std::mutex mutex_;
  std::map<Key, Entry> entries_;
  std::list<Key> order_;  // most recently used first
  size_t total_bytes_ = 0;
  int num_loads_ = 0;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
