// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/bounded_cache.h"

#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

using StringCache = BoundedCache<int, std::string>;

StringCache MakeCache(size_t max_bytes, std::vector<int>* loads) {
  return StringCache(
      max_bytes,
      [loads](const int& key) {
        loads->push_back(key);
        return std::string(10, static_cast<char>('a' + key));
      },
      [](const std::string& value) { return value.size(); });
}

TEST(BoundedCache, KeepsTheMostRecentlyUsedWithinTheBound) {
  std::vector<int> loads;
  StringCache cache = MakeCache(25, &loads);
  EXPECT_EQ(*cache.Get(0), std::string(10, 'a'));
  cache.Get(1);
  cache.Get(0);  // 0 is now the most recent
  cache.Get(2);  // 30 bytes: 1, the least recent, goes
  EXPECT_EQ(cache.Bytes(), 20u);
  cache.Get(0);
  cache.Get(1);
  EXPECT_EQ(loads, (std::vector<int>{0, 1, 2, 1}));
}

TEST(BoundedCache, AnEvictedValueLivesWhileInUse) {
  std::vector<int> loads;
  StringCache cache = MakeCache(5, &loads);
  std::shared_ptr<const std::string> held = cache.Get(3);
  cache.Get(4);  // evicts 3 from the cache
  EXPECT_EQ(*held, std::string(10, 'd'));
  EXPECT_EQ(cache.Bytes(), 10u);  // a value larger than the bound is kept alone
}

TEST(BoundedCache, EraseIfDropsSelectedEntries) {
  std::vector<int> loads;
  StringCache cache = MakeCache(100, &loads);
  for (int k = 0; k < 4; ++k) cache.Get(k);
  cache.EraseIf([](const int& key) { return key % 2 == 0; });
  EXPECT_EQ(cache.Bytes(), 20u);
  cache.Get(1);
  cache.Get(2);
  EXPECT_EQ(cache.NumLoads(), 5);
}

TEST(BoundedCache, ConcurrentGetsLoadOnce) {
  std::vector<int> loads;
  StringCache cache = MakeCache(1000, &loads);
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) threads.emplace_back([&cache] { cache.Get(7); });
  for (auto& t : threads) t.join();
  EXPECT_EQ(loads.size(), 1u);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
