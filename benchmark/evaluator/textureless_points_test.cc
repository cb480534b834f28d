// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "textureless_points.h"

#include "test_scene.h"

#include <gtest/gtest.h>

namespace colmap {
namespace dvp_eval {
namespace {

using namespace testing_scene;

ByteMap Mask(const uint8_t value) {
  ByteMap mask(kWidth, kHeight, 1);
  mask.Fill(value);
  return mask;
}

std::vector<uint8_t> Vote(const std::vector<uint8_t>& mask_values,
                          const std::vector<float>& plane_depths) {
  const std::vector<Eigen::Vector3f> points = {
      {0.1f, 0.0f, static_cast<float>(kPlaneZ)},
      {5.0f, 0.0f, static_cast<float>(kPlaneZ)}};  // outside every view
  TexturelessVotes votes(points, TexturelessLabelOptions());
  for (size_t v = 0; v < mask_values.size(); ++v) {
    votes.AddView(MakeView("v", 0.2 * v), PlaneDepth(plane_depths[v]),
                  Mask(mask_values[v]));
  }
  return votes.Labels();
}

TEST(TexturelessVotes, MajorityOfTheViewsThatSeeThePoint) {
  EXPECT_EQ(Vote({255, 0, 0}, {2, 2, 2}), (std::vector<uint8_t>{0, 0}));
  EXPECT_EQ(Vote({255, 255, 0}, {2, 2, 2}), (std::vector<uint8_t>{1, 0}));
  // A tie counts as textureless.
  EXPECT_EQ(Vote({255, 0}, {2, 2}), (std::vector<uint8_t>{1, 0}));
}

TEST(TexturelessVotes, OccludedViewsDoNotVote) {
  // View 1 sees an occluder at 1.5 m in front of the point, so only views 0
  // and 2 vote, and both say textureless.
  EXPECT_EQ(Vote({255, 0, 255}, {2.0f, 1.5f, 2.0f}),
            (std::vector<uint8_t>{1, 0}));
  // Nobody sees it: not textureless.
  EXPECT_EQ(Vote({255}, {1.5f}), (std::vector<uint8_t>{0, 0}));
}

TEST(TexturelessVotes, MapsMustMatchTheCamera) {
  const std::vector<Eigen::Vector3f> points = {{0, 0, 2}};
  TexturelessVotes votes(points, TexturelessLabelOptions());
  EXPECT_THROW(votes.AddView(MakeView("v", 0), FloatMap(10, 10, 1), Mask(0)),
               std::exception);
}

}  // namespace
}  // namespace dvp_eval
}  // namespace colmap
