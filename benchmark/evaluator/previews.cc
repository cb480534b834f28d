// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "previews.h"

#include "colmap/util/logging.h"

#include <algorithm>
#include <cmath>

namespace colmap {
namespace dvp_eval {
namespace {

const BitmapColor<uint8_t> kNoEstimate(0, 0, 0);
const BitmapColor<uint8_t> kNoGroundTruth(48, 48, 48);

// Tile pixel -> map pixel, by pixel centres.
int MapCoordinate(const int tile_coordinate,
                  const int tile_size,
                  const size_t map_size) {
  const int coordinate = static_cast<int>(
      (tile_coordinate + 0.5) * static_cast<double>(map_size) / tile_size);
  return std::min(coordinate, static_cast<int>(map_size) - 1);
}

Bitmap AllocateTile(const int width, const int height) {
  THROW_CHECK(width > 0 && height > 0) << "preview tile size must be positive.";
  Bitmap bitmap;
  bitmap.Allocate(width, height, /*as_rgb=*/true);
  bitmap.Fill(BitmapColor<uint8_t>(0, 0, 0));
  return bitmap;
}

}  // namespace

BitmapColor<uint8_t> RampColor(double t) {
  static const double kStops[][3] = {{48, 18, 59},   {50, 100, 220},
                                     {30, 200, 200}, {120, 220, 70},
                                     {245, 200, 40}, {170, 20, 10}};
  constexpr int kNumSegments = 5;
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * kNumSegments;
  const int segment = std::min(static_cast<int>(t), kNumSegments - 1);
  const double w = t - segment;
  uint8_t rgb[3];
  for (int c = 0; c < 3; ++c) {
    rgb[c] = static_cast<uint8_t>(std::lround(
        (1.0 - w) * kStops[segment][c] + w * kStops[segment + 1][c]));
  }
  return BitmapColor<uint8_t>(rgb[0], rgb[1], rgb[2]);
}

std::pair<double, double> DepthRange(const FloatMap& depth) {
  std::vector<float> values;
  for (const float value : depth.GetData()) {
    if (IsValidDepth(value)) values.push_back(value);
  }
  if (values.empty()) return {0.0, 1.0};
  const auto percentile = [&values](const double fraction) {
    const size_t k = static_cast<size_t>(fraction * (values.size() - 1));
    std::nth_element(values.begin(), values.begin() + k, values.end());
    return static_cast<double>(values[k]);
  };
  const double low = percentile(0.02);
  double high = percentile(0.98);
  if (high <= low) high = low + 1e-3;
  return {low, high};
}

Bitmap RenderDepth(const FloatMap& depth,
                   const double min_depth,
                   const double max_depth,
                   const int width,
                   const int height) {
  Bitmap bitmap = AllocateTile(width, height);
  const double range = std::max(max_depth - min_depth, 1e-9);
  for (int y = 0; y < height; ++y) {
    const int row = MapCoordinate(y, height, depth.GetHeight());
    for (int x = 0; x < width; ++x) {
      const float value =
          depth.Get(row, MapCoordinate(x, width, depth.GetWidth()));
      bitmap.SetPixel(x, y,
                      IsValidDepth(value)
                          ? RampColor((value - min_depth) / range)
                          : kNoEstimate);
    }
  }
  return bitmap;
}

Bitmap RenderError(const FloatMap* estimate,
                   const FloatMap& gt,
                   const double error_max,
                   const int width,
                   const int height) {
  Bitmap bitmap = AllocateTile(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float gt_depth =
          gt.Get(MapCoordinate(y, height, gt.GetHeight()),
                 MapCoordinate(x, width, gt.GetWidth()));
      if (!IsValidDepth(gt_depth)) {
        bitmap.SetPixel(x, y, kNoGroundTruth);
        continue;
      }
      if (estimate == nullptr) continue;
      const float value =
          estimate->Get(MapCoordinate(y, height, estimate->GetHeight()),
                        MapCoordinate(x, width, estimate->GetWidth()));
      if (!IsValidDepth(value)) continue;
      bitmap.SetPixel(x, y, RampColor(std::abs(value - gt_depth) / error_max));
    }
  }
  return bitmap;
}

Bitmap RenderMask(const ByteMap& mask,
                  const FloatMap* gt,
                  const int width,
                  const int height) {
  Bitmap bitmap = AllocateTile(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (gt != nullptr &&
          !IsValidDepth(gt->Get(MapCoordinate(y, height, gt->GetHeight()),
                                MapCoordinate(x, width, gt->GetWidth())))) {
        bitmap.SetPixel(x, y, kNoGroundTruth);
        continue;
      }
      const bool textureless =
          mask.Get(MapCoordinate(y, height, mask.GetHeight()),
                   MapCoordinate(x, width, mask.GetWidth())) >= 128;
      const uint8_t grey = textureless ? 255 : 128;
      bitmap.SetPixel(x, y, BitmapColor<uint8_t>(grey, grey, grey));
    }
  }
  return bitmap;
}

Bitmap RenderBlank(const int width, const int height) {
  Bitmap bitmap = AllocateTile(width, height);
  bitmap.Fill(kNoGroundTruth);
  return bitmap;
}

Bitmap ComposeGrid(const std::vector<std::vector<Bitmap>>& rows,
                   const int gap) {
  THROW_CHECK(!rows.empty()) << "nothing to compose.";
  std::vector<int> column_widths;
  std::vector<int> row_heights;
  for (const std::vector<Bitmap>& row : rows) {
    int height = 0;
    for (size_t c = 0; c < row.size(); ++c) {
      if (column_widths.size() <= c) column_widths.push_back(0);
      column_widths[c] = std::max(column_widths[c], row[c].Width());
      height = std::max(height, row[c].Height());
    }
    row_heights.push_back(height);
  }
  int total_width = gap;
  for (const int width : column_widths) total_width += width + gap;
  int total_height = gap;
  for (const int height : row_heights) total_height += height + gap;
  Bitmap sheet = AllocateTile(total_width, total_height);
  int top = gap;
  for (size_t r = 0; r < rows.size(); ++r) {
    int left = gap;
    for (size_t c = 0; c < rows[r].size(); ++c) {
      const Bitmap& tile = rows[r][c];
      BitmapColor<uint8_t> color;
      for (int y = 0; y < tile.Height(); ++y) {
        for (int x = 0; x < tile.Width(); ++x) {
          if (tile.GetPixel(x, y, &color)) {
            sheet.SetPixel(left + x, top + y, color);
          }
        }
      }
      left += column_widths[c] + gap;
    }
    top += row_heights[r] + gap;
  }
  return sheet;
}

}  // namespace dvp_eval
}  // namespace colmap
