// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The host side of AreaReliableCounts (area_reliable_counts.h): lays out
// one table per homogeneous area once a pass, and counts the reliable
// pixels into them after every classification (CPU backend).
#pragma once

#include <cstdint>
#include <vector>

#include "colmap/mvs/dvp/kernel/area_reliable_counts.h"

namespace colmap {
namespace mvs {
namespace dvp {

class AreaCountTables {
 public:
  // Lays out the tables of the areas of `labels` (width x height; -1: no
  // area) at the finest tiles whose tables take at most max_entries
  // entries, so that memory stays bounded however many areas there are.
  // No tables when the labels are not integral or no tile size fits.
  void Layout(const float* labels, int width, int height, int64_t max_entries);

  // Counts the pixels with reliable[i] != 0 into their areas' tables.
  void Count(const uint8_t* reliable);

  AreaReliableCounts View() const;
  int tile_shift() const { return tile_shift_; }

 private:
  bool LayOutBoxes(int tile_shift, int64_t max_entries);
  void SumTable(const AreaTileBox& box);

  const float* labels_ = nullptr;
  int width_ = 0, height_ = 0;
  int tile_shift_ = 0;
  int64_t num_entries_ = 0;
  std::vector<AreaTileBox> boxes_;
  std::vector<int32_t> tables_;
  // Each area's bounding box in pixels: x0, y0, x1, y1.
  std::vector<int32_t> pixel_boxes_;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
