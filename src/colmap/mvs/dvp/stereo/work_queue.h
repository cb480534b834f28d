// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Hands out the problems of a pass to the workers (one per GPU, or the CPU
// backend): each problem goes to exactly one worker, in order of request, so
// a fast GPU takes more problems than a slow one. The first error stops the
// hand-out and is rethrown once every worker has finished.
#pragma once

#include <atomic>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace colmap {
namespace mvs {
namespace dvp {

// Calls fn(worker, item) for every item in [0, num_items), from num_workers
// threads.
inline void RunOnWorkers(size_t num_items, size_t num_workers,
                         const std::function<void(size_t worker, size_t item)>& fn) {
  std::atomic<size_t> next{0};
  std::vector<std::exception_ptr> errors(num_workers);
  auto work = [&](size_t w) {
    try {
      for (size_t i = next++; i < num_items; i = next++) fn(w, i);
    } catch (...) {
      errors[w] = std::current_exception();
      next = num_items;  // no new items for anyone
    }
  };
  std::vector<std::thread> threads;
  for (size_t w = 0; w < num_workers; ++w) threads.emplace_back(work, w);
  for (auto& t : threads) t.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
