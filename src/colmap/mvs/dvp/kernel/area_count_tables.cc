// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/area_count_tables.h"

#include <algorithm>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Tiles of up to 2^kMaxTileShift pixels a side; beyond, a window test
// covers too much to skip anything.
constexpr int kMaxTileShift = 5;

// Areas are numbered 0, 1, ... in the label maps (priors/homogeneous_areas.h);
// a label that is not such a number leaves the areas uncounted.
bool IsAreaLabel(float label) {
  return label >= 0 && label < 1e7f && static_cast<float>(static_cast<int>(label)) == label;
}

}  // namespace

void AreaCountTables::Layout(const float* labels, int width, int height, int64_t max_entries) {
  labels_ = nullptr;
  boxes_.clear();
  tables_.clear();
  pixel_boxes_.clear();
  width_ = width;
  height_ = height;
  if (labels == nullptr || width <= 0 || height <= 0) return;
  int num_areas = 0;
  const size_t n = static_cast<size_t>(width) * height;
  for (size_t i = 0; i < n; ++i) {
    const float l = labels[i];
    if (l == -1.0f) continue;
    if (!IsAreaLabel(l)) return;
    num_areas = std::max(num_areas, static_cast<int>(l) + 1);
  }
  pixel_boxes_.assign(4 * static_cast<size_t>(num_areas), 0);
  for (int a = 0; a < num_areas; ++a) {
    pixel_boxes_[4 * a] = width;
    pixel_boxes_[4 * a + 1] = height;
    pixel_boxes_[4 * a + 2] = -1;
    pixel_boxes_[4 * a + 3] = -1;
  }
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float l = labels[static_cast<size_t>(y) * width + x];
      if (l < 0) continue;
      int32_t* b = &pixel_boxes_[4 * static_cast<size_t>(l)];
      b[0] = std::min(b[0], x);
      b[1] = std::min(b[1], y);
      b[2] = std::max(b[2], x);
      b[3] = std::max(b[3], y);
    }
  }
  for (int shift = 0; shift <= kMaxTileShift; ++shift) {
    if (LayOutBoxes(shift, max_entries)) {
      labels_ = labels;
      tables_.assign(static_cast<size_t>(num_entries_), 0);
      return;
    }
  }
  boxes_.clear();
}

bool AreaCountTables::LayOutBoxes(int tile_shift, int64_t max_entries) {
  const int num_areas = static_cast<int>(pixel_boxes_.size() / 4);
  boxes_.assign(num_areas, AreaTileBox());
  int64_t offset = 0;
  for (int a = 0; a < num_areas; ++a) {
    const int32_t* b = &pixel_boxes_[4 * a];
    AreaTileBox& box = boxes_[a];
    box.offset = offset;
    if (b[2] < 0) continue;  // an area no pixel has: nothing to count
    box.x0 = b[0] >> tile_shift;
    box.y0 = b[1] >> tile_shift;
    box.width = (b[2] >> tile_shift) - box.x0 + 1;
    box.height = (b[3] >> tile_shift) - box.y0 + 1;
    box.has_table = true;
    offset += static_cast<int64_t>(box.width + 1) * (box.height + 1);
    if (offset > max_entries) return false;
  }
  tile_shift_ = tile_shift;
  num_entries_ = offset;
  return true;
}

void AreaCountTables::Count(const uint8_t* reliable) {
  if (labels_ == nullptr) return;
  std::fill(tables_.begin(), tables_.end(), 0);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const size_t i = static_cast<size_t>(y) * width_ + x;
      if (!reliable[i] || labels_[i] < 0) continue;
      const AreaTileBox& box = boxes_[static_cast<size_t>(labels_[i])];
      const int tx = (x >> tile_shift_) - box.x0, ty = (y >> tile_shift_) - box.y0;
      ++tables_[box.offset + static_cast<int64_t>(ty + 1) * (box.width + 1) + tx + 1];
    }
  }
  for (const AreaTileBox& box : boxes_) {
    if (box.has_table) SumTable(box);
  }
}

// Turns the per-tile counts (at entry (tx + 1, ty + 1)) into the summed-area table.
void AreaCountTables::SumTable(const AreaTileBox& box) {
  int32_t* t = tables_.data() + box.offset;
  const int stride = box.width + 1;
  for (int ty = 1; ty <= box.height; ++ty) {
    int32_t row = 0;
    for (int tx = 1; tx <= box.width; ++tx) {
      row += t[ty * stride + tx];
      t[ty * stride + tx] = t[(ty - 1) * stride + tx] + row;
    }
  }
}

AreaReliableCounts AreaCountTables::View() const {
  AreaReliableCounts c;
  if (labels_ == nullptr) return c;
  c.tables = tables_.data();
  c.boxes = boxes_.data();
  c.num_areas = static_cast<int>(boxes_.size());
  c.tile_shift = tile_shift_;
  return c;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
