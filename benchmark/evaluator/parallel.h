// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Splits [0, num_items) into contiguous chunks run on plain std::threads.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace colmap {
namespace dvp_eval {

// num_threads <= 0 means one per hardware thread.
inline int EffectiveNumThreads(int num_threads) {
  if (num_threads > 0) return num_threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

// Calls fn(begin, end) on disjoint ranges that cover [0, num_items).
template <typename Fn>
void ParallelForRanges(size_t num_items, int num_threads, const Fn& fn) {
  const size_t num_chunks = std::min<size_t>(
      static_cast<size_t>(EffectiveNumThreads(num_threads)), num_items);
  if (num_chunks <= 1) {
    if (num_items > 0) fn(size_t{0}, num_items);
    return;
  }
  std::vector<std::thread> threads;
  threads.reserve(num_chunks);
  for (size_t c = 0; c < num_chunks; ++c) {
    const size_t begin = num_items * c / num_chunks;
    const size_t end = num_items * (c + 1) / num_chunks;
    threads.emplace_back([&fn, begin, end] { fn(begin, end); });
  }
  for (std::thread& thread : threads) thread.join();
}

}  // namespace dvp_eval
}  // namespace colmap
