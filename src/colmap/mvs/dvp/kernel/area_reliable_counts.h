// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The reliable pixels of each homogeneous area, counted over square tiles:
// per area, a summed-area table over the tiles of the area's bounding box.
// A pixel whose anchors must come from its own area asks it whether a
// window of the anchor search may hold one. With only the summed-area table
// of all reliable pixels, a window or a whole sector step that held only
// other areas' reliable pixels was scanned for nothing.
#pragma once

#include <cstdint>

#include "colmap/mvs/dvp/kernel/pixel_math.h"

namespace colmap {
namespace mvs {
namespace dvp {

// The tiles of one area's table: its bounding box, in tiles.
struct AreaTileBox {
  int32_t x0 = 0, y0 = 0;         // the box's first tile
  int32_t width = 0, height = 0;  // in tiles
  int64_t offset = 0;             // its table's first entry
  bool has_table = false;         // false: the area is not counted
};

// Area a's table has (width + 1) x (height + 1) entries from
// tables + boxes[a].offset: entry (tx, ty) counts the area's reliable pixels
// in the box's tiles above and left of tile (tx, ty).
struct AreaReliableCounts {
  const int32_t* tables = nullptr;  // nullptr: no tables (the CUDA backend)
  const AreaTileBox* boxes = nullptr;
  int num_areas = 0;
  int tile_shift = 0;  // tiles of 2^tile_shift pixels a side
};

// The table of the area labelled `label`, or nullptr: labels are integral
// floats (homogeneous_areas.h), and an area without a table is not counted.
DVP_HD const AreaTileBox* AreaBox(const AreaReliableCounts& c, float label) {
  if (c.tables == nullptr || !(label >= 0) || label >= static_cast<float>(c.num_areas)) {
    return nullptr;
  }
  const int area = static_cast<int>(label);
  if (static_cast<float>(area) != label || !c.boxes[area].has_table) return nullptr;
  return &c.boxes[area];
}

// Whether the pixels [x0, x1] x [y0, y1] may hold a reliable pixel of the
// area labelled `label`: false only when its tiles that cover the window
// hold none (conservative, so skipping on false changes nothing). Without a
// table for the area: true.
DVP_HD bool AreaMayHoldReliable(const AreaReliableCounts& c, float label, int x0, int y0, int x1,
                                int y1) {
  const AreaTileBox* box = AreaBox(c, label);
  if (box == nullptr) return true;
  if (x1 < 0 || y1 < 0 || x1 < x0 || y1 < y0) return false;
  int tx0 = (x0 < 0 ? 0 : x0 >> c.tile_shift) - box->x0;
  int ty0 = (y0 < 0 ? 0 : y0 >> c.tile_shift) - box->y0;
  int tx1 = (x1 >> c.tile_shift) - box->x0;
  int ty1 = (y1 >> c.tile_shift) - box->y0;
  tx0 = tx0 < 0 ? 0 : tx0;
  ty0 = ty0 < 0 ? 0 : ty0;
  tx1 = tx1 >= box->width ? box->width - 1 : tx1;
  ty1 = ty1 >= box->height ? box->height - 1 : ty1;
  if (tx0 > tx1 || ty0 > ty1) return false;
  const int32_t* t = c.tables + box->offset;
  const int stride = box->width + 1;
  return t[(ty1 + 1) * stride + tx1 + 1] - t[ty0 * stride + tx1 + 1] -
             t[(ty1 + 1) * stride + tx0] + t[ty0 * stride + tx0] > 0;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
