// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/problem_order.h"

#include <algorithm>
#include <map>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

std::vector<int> ImagesOf(const StereoProblem& problem) {
  std::vector<int> images = problem.src_image_idxs;
  images.push_back(problem.ref_image_idx);
  std::sort(images.begin(), images.end());
  images.erase(std::unique(images.begin(), images.end()), images.end());
  return images;
}

}  // namespace

std::vector<size_t> CacheFriendlyOrder(const std::vector<StereoProblem>& problems) {
  const size_t n = problems.size();
  std::vector<std::vector<int>> images(n);
  std::map<int, std::vector<size_t>> problems_of_image;
  for (size_t i = 0; i < n; ++i) {
    images[i] = ImagesOf(problems[i]);
    for (int image : images[i]) problems_of_image[image].push_back(i);
  }
  std::vector<bool> done(n, false);
  std::vector<size_t> order;
  size_t next_unvisited = 0;
  while (order.size() < n) {
    size_t best = n;
    if (!order.empty()) {
      // Shared images with the last problem, counted over its images' problems.
      std::map<size_t, int> shared;
      for (int image : images[order.back()]) {
        for (size_t j : problems_of_image[image]) {
          if (!done[j]) ++shared[j];
        }
      }
      int most = 0;
      for (const auto& [j, count] : shared) {
        if (count > most) most = count, best = j;  // ascending j: ties keep cfg order
      }
    }
    if (best == n) {
      while (done[next_unvisited]) ++next_unvisited;
      best = next_unvisited;
    }
    done[best] = true;
    order.push_back(best);
  }
  return order;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
