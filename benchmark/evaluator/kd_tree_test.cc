// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "kd_tree.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_eval {
namespace {

float BruteForce(const std::vector<Eigen::Vector3f>& points,
                 const Eigen::Vector3f& query) {
  float best = std::numeric_limits<float>::infinity();
  for (const Eigen::Vector3f& point : points) {
    best = std::min(best, (point - query).norm());
  }
  return best;
}

TEST(KdTree, MatchesBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 3000; ++i) {
    // Clustered and flat, like surface samples.
    points.emplace_back(uniform(rng), uniform(rng), 0.01f * uniform(rng));
  }
  // Duplicates at the split values must not hide points.
  for (int i = 0; i < 100; ++i) points.push_back(points[i]);
  const KdTree tree(points);
  std::vector<Eigen::Vector3f> queries;
  for (int i = 0; i < 500; ++i) {
    queries.emplace_back(1.2f * uniform(rng), 1.2f * uniform(rng),
                         0.3f * uniform(rng));
  }
  const std::vector<float> distances = tree.NearestDistances(queries, 10.0f, 3);
  for (size_t i = 0; i < queries.size(); ++i) {
    EXPECT_FLOAT_EQ(distances[i], BruteForce(points, queries[i])) << i;
  }
}

TEST(KdTree, MaxDistanceBoundsTheSearch) {
  const KdTree tree({Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0)});
  EXPECT_FLOAT_EQ(tree.NearestDistance(Eigen::Vector3f(0.3f, 0, 0), 0.5f),
                  0.3f);
  EXPECT_TRUE(std::isinf(
      tree.NearestDistance(Eigen::Vector3f(0.5f, 0.4f, 0), 0.5f)));
  // Exactly at the bound counts as found.
  EXPECT_FLOAT_EQ(tree.NearestDistance(Eigen::Vector3f(0, 0.5f, 0), 0.5f),
                  0.5f);
}

TEST(KdTree, EmptyTreeFindsNothing) {
  const KdTree tree({});
  EXPECT_EQ(tree.Size(), 0u);
  EXPECT_TRUE(std::isinf(tree.NearestDistance(Eigen::Vector3f::Zero(), 1.0f)));
  EXPECT_TRUE(std::isinf(
      tree.NearestDistances({Eigen::Vector3f::Zero()}, 1.0f, 2).at(0)));
}

}  // namespace
}  // namespace dvp_eval
}  // namespace colmap
