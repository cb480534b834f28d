// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/area_count_tables.h"

#include <gtest/gtest.h>

#include <vector>

#include "colmap/mvs/dvp/kernel/pixel_math.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Areas in vertical stripes of uneven width, a boundary (-1) column
// between some, reliable pixels sparse and random.
struct AreaScene {
  int width = 70, height = 45;
  std::vector<float> labels;
  std::vector<uint8_t> reliable;

  explicit AreaScene(uint32_t seed) {
    Rng rng = Rng::ForPixel(seed, 1, 2);
    labels.resize(static_cast<size_t>(width) * height);
    reliable.resize(labels.size());
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const int i = y * width + x;
        labels[i] = x % 17 == 16 ? -1.0f : static_cast<float>((x / 17 + y / 20) % 5);
        reliable[i] = rng.Uniform() < 0.03f;
      }
    }
  }
  bool Holds(float area, int x0, int y0, int x1, int y1) const {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        if (x < 0 || y < 0 || x >= width || y >= height) continue;
        const int i = y * width + x;
        if (reliable[i] && labels[i] == area) return true;
      }
    return false;
  }
};

// Random windows, partly outside the image included: the tables never
// miss a reliable pixel of the area, and with one-pixel tiles they are
// exact, so a window of other areas' reliable pixels only is passed over.
TEST(AreaCountTables, NeverMissAReliablePixelOfTheArea) {
  AreaScene scene(3);
  Rng rng = Rng::ForPixel(4, 5, 6);
  for (const int64_t max_entries : {int64_t{1} << 30, int64_t{600}}) {
    AreaCountTables tables;
    tables.Layout(scene.labels.data(), scene.width, scene.height, max_entries);
    tables.Count(scene.reliable.data());
    const AreaReliableCounts view = tables.View();
    ASSERT_NE(view.tables, nullptr);
    const bool exact = max_entries > 600;
    EXPECT_EQ(tables.tile_shift() == 0, exact);
    int skipped = 0;
    for (int trial = 0; trial < 4000; ++trial) {
      const float area = static_cast<float>(static_cast<int>(5 * rng.Uniform()));
      const int x0 = static_cast<int>(90 * rng.Uniform()) - 10;
      const int y0 = static_cast<int>(60 * rng.Uniform()) - 10;
      const int x1 = x0 + static_cast<int>(12 * rng.Uniform());
      const int y1 = y0 + static_cast<int>(12 * rng.Uniform());
      const bool holds = scene.Holds(area, x0, y0, x1, y1);
      const bool may = AreaMayHoldReliable(view, area, x0, y0, x1, y1);
      if (holds) ASSERT_TRUE(may) << trial;
      if (exact) ASSERT_EQ(may, holds) << trial;
      skipped += !may;
    }
    EXPECT_GT(skipped, 1000);
  }
}

// However many areas there are, the tables stay within their entries,
// at coarser tiles; where no tile size fits, there are none.
TEST(AreaCountTables, StayWithinTheirEntries) {
  AreaScene scene(7);
  int last_shift = -1;
  for (const int64_t max_entries : {int64_t{100000}, int64_t{3000}, int64_t{400}, int64_t{40}}) {
    AreaCountTables tables;
    tables.Layout(scene.labels.data(), scene.width, scene.height, max_entries);
    tables.Count(scene.reliable.data());
    const AreaReliableCounts view = tables.View();
    if (view.tables == nullptr) continue;
    int64_t entries = 0;
    for (int a = 0; a < view.num_areas; ++a) {
      const AreaTileBox& b = view.boxes[a];
      if (b.has_table) entries += static_cast<int64_t>(b.width + 1) * (b.height + 1);
    }
    EXPECT_LE(entries, max_entries);
    EXPECT_GT(tables.tile_shift(), last_shift);
    last_shift = tables.tile_shift();
  }
  EXPECT_GT(last_shift, 0);
  AreaCountTables none;
  none.Layout(scene.labels.data(), scene.width, scene.height, 1);
  EXPECT_EQ(none.View().tables, nullptr);
}

// Labels that are not area numbers leave the areas uncounted: every
// window may hold one.
TEST(AreaCountTables, NoTablesForLabelsThatAreNotAreaNumbers) {
  AreaScene scene(9);
  scene.labels[5] = 1.5f;
  AreaCountTables tables;
  tables.Layout(scene.labels.data(), scene.width, scene.height, int64_t{1} << 30);
  tables.Count(scene.reliable.data());
  EXPECT_EQ(tables.View().tables, nullptr);
  EXPECT_TRUE(AreaMayHoldReliable(tables.View(), 1.0f, 0, 0, 0, 0));
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
