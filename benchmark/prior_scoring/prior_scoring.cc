// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/prior_scoring/prior_scoring.h"

#include "colmap/util/logging.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Pixels within `radius` (Chebyshev) of a set pixel: two separable passes
// of running maxima.
Grid<uint8_t> Dilate(const Grid<uint8_t>& mask, const int radius) {
  Grid<uint8_t> rows(mask.width, mask.height, 0);
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      if (!mask(x, y)) continue;
      for (int dx = -radius; dx <= radius; ++dx) {
        if (mask.Inside(x + dx, y)) rows(x + dx, y) = 1;
      }
    }
  }
  Grid<uint8_t> out(mask.width, mask.height, 0);
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      if (!rows(x, y)) continue;
      for (int dy = -radius; dy <= radius; ++dy) {
        if (rows.Inside(x, y + dy)) out(x, y + dy) = 1;
      }
    }
  }
  return out;
}

template <typename T>
Grid<uint8_t> ChangeMask(const Grid<T>& ids, const bool negative_is_boundary) {
  Grid<uint8_t> mask(ids.width, ids.height, 0);
  for (int y = 0; y < ids.height; ++y) {
    for (int x = 0; x < ids.width; ++x) {
      const T v = ids(x, y);
      if (negative_is_boundary && v < 0) {
        mask(x, y) = 1;
        continue;
      }
      if ((x + 1 < ids.width && ids(x + 1, y) != v) ||
          (x > 0 && ids(x - 1, y) != v) ||
          (y + 1 < ids.height && ids(x, y + 1) != v) ||
          (y > 0 && ids(x, y - 1) != v)) {
        mask(x, y) = 1;
      }
    }
  }
  return mask;
}

// Pixel-weighted share of each group (value >= 0) of `a` that falls in its
// most common value of `b`, over the pixels where `mask` >= 0. Pixels with
// b < 0 count against their group when `count_missing`, else not at all.
double MajorityShare(const Grid<int32_t>& a,
                     const Grid<int32_t>& b,
                     const bool count_missing,
                     const Grid<int32_t>& mask) {
  std::map<int32_t, std::map<int32_t, size_t>> table;
  std::map<int32_t, size_t> totals;
  for (size_t i = 0; i < a.data.size(); ++i) {
    if (a.data[i] < 0 || mask.data[i] < 0) continue;
    if (b.data[i] < 0 && !count_missing) continue;
    ++totals[a.data[i]];
    if (b.data[i] >= 0) ++table[a.data[i]][b.data[i]];
  }
  size_t total = 0;
  size_t majority = 0;
  for (const auto& [group, count] : totals) {
    total += count;
    size_t best = 0;
    for (const auto& [value, n] : table[group]) best = std::max(best, n);
    majority += best;
  }
  return total > 0 ? static_cast<double>(majority) / total : 0.0;
}

}  // namespace

Grid<int32_t> ReadSegmentMap(const std::string& path, const int no_surface_id) {
  const Grid<float> mat = ReadFloatMat(path);
  Grid<int32_t> segments(mat.width, mat.height);
  for (size_t i = 0; i < mat.data.size(); ++i) {
    const float v = mat.data[i];
    THROW_CHECK(std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e7)
        << "Corrupt GT segment map " << path << ": pixel " << i
        << " holds " << v << ", not an integer id.";
    const int32_t id = static_cast<int32_t>(v);
    segments.data[i] = id < 0 || id == no_surface_id ? -1 : id;
  }
  return segments;
}

PriorScore ScoreLabels(const LabelMap& labels,
                       const Grid<int32_t>& segments,
                       const int tolerance,
                       const Grid<uint8_t>* textureless) {
  THROW_CHECK(labels.width == segments.width &&
              labels.height == segments.height)
      << "Label map is " << labels.width << "x" << labels.height
      << " but the GT segments are " << segments.width << "x"
      << segments.height;
  PriorScore score;
  size_t with_segment = 0;
  size_t labelled = 0;
  std::map<int32_t, int> seen_labels, seen_segments;
  for (size_t i = 0; i < labels.data.size(); ++i) {
    if (labels.data[i] >= 0) seen_labels[labels.data[i]] = 1;
    if (segments.data[i] >= 0) seen_segments[segments.data[i]] = 1;
    if (segments.data[i] < 0) continue;
    ++with_segment;
    labelled += labels.data[i] >= 0;
  }
  score.num_areas = static_cast<int>(seen_labels.size());
  score.num_segments = static_cast<int>(seen_segments.size());
  score.coverage =
      with_segment > 0 ? static_cast<double>(labelled) / with_segment : 0.0;
  if (textureless != nullptr) {
    THROW_CHECK(textureless->width == labels.width &&
                textureless->height == labels.height)
        << "The textureless mask is " << textureless->width << "x"
        << textureless->height << ", the label map " << labels.width << "x"
        << labels.height;
    size_t total = 0;
    size_t covered = 0;
    for (size_t i = 0; i < labels.data.size(); ++i) {
      if (!textureless->data[i] || segments.data[i] < 0) continue;
      ++total;
      covered += labels.data[i] >= 0;
    }
    score.textureless_coverage =
        total > 0 ? static_cast<double>(covered) / total : 1.0;
  }
  score.purity = MajorityShare(labels, segments, false, segments);
  score.completeness = MajorityShare(segments, labels, true, segments);

  const Grid<uint8_t> predicted = ChangeMask(labels, true);
  const Grid<uint8_t> truth = ChangeMask(segments, false);
  const Grid<uint8_t> predicted_near = Dilate(predicted, tolerance);
  const Grid<uint8_t> truth_near = Dilate(truth, tolerance);
  size_t p_total = 0, p_hit = 0, t_total = 0, t_hit = 0;
  for (size_t i = 0; i < predicted.data.size(); ++i) {
    if (predicted.data[i]) {
      ++p_total;
      p_hit += truth_near.data[i];
    }
    if (truth.data[i]) {
      ++t_total;
      t_hit += predicted_near.data[i];
    }
  }
  score.boundary_precision =
      p_total > 0 ? static_cast<double>(p_hit) / p_total : 1.0;
  score.boundary_recall =
      t_total > 0 ? static_cast<double>(t_hit) / t_total : 1.0;

  size_t same_label = 0, leak = 0, same_segment = 0, connect = 0;
  const int offsets[][2] = {{5, 0}, {0, 5}, {5, 5}, {5, -5},
                            {10, 0}, {0, 10}, {10, 10}, {10, -10}};
  for (int y = 0; y < labels.height; ++y) {
    for (int x = 0; x < labels.width; ++x) {
      const int32_t s = segments(x, y);
      if (s < 0) continue;
      const int32_t l = labels(x, y);
      for (const auto& offset : offsets) {
        const int qx = x + offset[0];
        const int qy = y + offset[1];
        if (!labels.Inside(qx, qy) || segments(qx, qy) < 0) continue;
        const int32_t ql = labels(qx, qy);
        if (l >= 0 && ql == l) {
          ++same_label;
          leak += segments(qx, qy) != s;
        }
        if (segments(qx, qy) == s) {
          ++same_segment;
          connect += l >= 0 && ql == l;
        }
      }
    }
  }
  score.pair_leak =
      same_label > 0 ? static_cast<double>(leak) / same_label : 0.0;
  score.pair_connect =
      same_segment > 0 ? static_cast<double>(connect) / same_segment : 0.0;
  return score;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
