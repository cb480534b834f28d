// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/work_queue.h"

#include <mutex>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

TEST(RunOnWorkers, EveryItemExactlyOnceSpreadOverWorkers) {
  for (size_t workers : {1, 2, 4}) {
    std::vector<int> count(200, 0);
    std::vector<size_t> per_worker(workers, 0);
    std::mutex mutex;
    RunOnWorkers(count.size(), workers, [&](size_t w, size_t i) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      std::lock_guard<std::mutex> lock(mutex);
      ++count[i];
      ++per_worker[w];
    });
    for (int c : count) EXPECT_EQ(c, 1);
    if (workers > 1) {
      for (size_t n : per_worker) EXPECT_GT(n, 0u) << workers << " workers";
    }
  }
}

TEST(RunOnWorkers, FirstErrorStopsTheHandOutAndIsRethrown) {
  std::atomic<int> processed{0};
  EXPECT_THROW(RunOnWorkers(1000, 2,
                            [&](size_t, size_t i) {
                              if (i == 10) throw std::runtime_error("bad problem");
                              ++processed;
                              std::this_thread::sleep_for(std::chrono::microseconds(100));
                            }),
               std::runtime_error);
  EXPECT_LT(processed.load(), 1000);
}

TEST(RunOnWorkers, NoItems) {
  int calls = 0;
  RunOnWorkers(0, 3, [&](size_t, size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
