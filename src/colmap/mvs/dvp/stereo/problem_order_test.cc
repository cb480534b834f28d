// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/problem_order.h"

#include <algorithm>
#include <iostream>
#include <numeric>
#include <random>

#include "colmap/mvs/dvp/stereo/bounded_cache.h"

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Problem i: reference i, sources its neighbours on a ring of n images.
std::vector<StereoProblem> Ring(const std::vector<int>& refs, int n) {
  std::vector<StereoProblem> problems;
  for (int r : refs) problems.push_back({r, {(r + 1) % n, (r + n - 1) % n}});
  return problems;
}

TEST(CacheFriendlyOrder, WalksNeighboursOfAShuffledRing) {
  // The cfg lists a ring of 8 images out of order: 0 4 1 5 2 6 3 7.
  const std::vector<StereoProblem> problems = Ring({0, 4, 1, 5, 2, 6, 3, 7}, 8);
  const std::vector<size_t> order = CacheFriendlyOrder(problems);
  std::vector<int> refs;
  for (size_t i : order) refs.push_back(problems[i].ref_image_idx);
  // From 0, each next reference is a ring neighbour of the one before.
  EXPECT_EQ(refs, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(CacheFriendlyOrder, IsAPermutationAndKeepsUnrelatedProblemsInOrder) {
  const std::vector<StereoProblem> problems = {{5, {6}}, {0, {1}}, {9, {8}}};
  const std::vector<size_t> order = CacheFriendlyOrder(problems);
  EXPECT_EQ(order, (std::vector<size_t>{0, 1, 2}));
  EXPECT_TRUE(CacheFriendlyOrder({}).empty());
}

// Image reads of a pass over `order` through a cache of `capacity` images.
int ImageReads(const std::vector<StereoProblem>& problems, const std::vector<size_t>& order,
               size_t capacity) {
  BoundedCache<int, int> cache(capacity, [](const int& image) { return image; },
                               [](const int&) { return size_t{1}; });
  for (size_t i : order) {
    std::vector<std::shared_ptr<const int>> held = {cache.Get(problems[i].ref_image_idx)};
    for (int src : problems[i].src_image_idxs) held.push_back(cache.Get(src));
  }
  return cache.NumLoads();
}

// A walk of 60 views (each the reference of a problem with its 4 nearest
// neighbours as sources) whose cfg lists them shuffled, as an unordered photo
// collection may be: through a cache of 12 images, the order reads each image
// about once, the cfg's order about once per problem and source.
TEST(CacheFriendlyOrder, ReadsFewerImagesThroughASmallCache) {
  const int n = 60;
  std::vector<int> refs(n);
  std::iota(refs.begin(), refs.end(), 0);
  std::shuffle(refs.begin(), refs.end(), std::mt19937(3));
  std::vector<StereoProblem> problems;
  for (int r : refs) {
    StereoProblem p{r, {}};
    for (int d : {-2, -1, 1, 2}) {
      if (r + d >= 0 && r + d < n) p.src_image_idxs.push_back(r + d);
    }
    problems.push_back(p);
  }
  std::vector<size_t> cfg_order(n);
  std::iota(cfg_order.begin(), cfg_order.end(), 0);
  const int cfg_reads = ImageReads(problems, cfg_order, 12);
  const int ordered_reads = ImageReads(problems, CacheFriendlyOrder(problems), 12);
  std::cout << "image reads through a 12-image cache: " << cfg_reads << " in the cfg's order, "
            << ordered_reads << " in CacheFriendlyOrder" << std::endl;
  EXPECT_LT(ordered_reads, 2 * n);
  EXPECT_GT(cfg_reads, 3 * n);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
