// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/edges.h"

#include "colmap/util/logging.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace colmap {
namespace mvs {
namespace dvp {

namespace {

// The image convolved with the (odd-sized, centred) kernel along its rows
// (vertical false) or its columns, the border clamped.
Grid<float> Convolve1D(const Grid<float>& image, const std::vector<float>& kernel,
                       const bool vertical) {
  const int radius = static_cast<int>(kernel.size()) / 2;
  Grid<float> out(image.width, image.height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      double v = 0;
      for (int i = -radius; i <= radius; ++i) {
        const int xx = vertical ? x : std::clamp(x + i, 0, image.width - 1);
        const int yy = vertical ? std::clamp(y + i, 0, image.height - 1) : y;
        v += kernel[i + radius] * image(xx, yy);
      }
      out(x, y) = static_cast<float>(v);
    }
  }
  return out;
}

}  // namespace

Grid<float> GaussianSmooth(const Grid<float>& image, const double sigma) {
  if (sigma <= 0 || image.Empty()) return image;
  const int radius = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
  std::vector<float> kernel(2 * radius + 1);
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) {
    kernel[i + radius] =
        static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma)));
    sum += kernel[i + radius];
  }
  for (float& k : kernel) k = static_cast<float>(k / sum);
  return Convolve1D(Convolve1D(image, kernel, /*vertical=*/false), kernel, /*vertical=*/true);
}

Grid<float> RobertsMagnitude(const Grid<float>& gray) {
  Grid<float> magnitude(gray.width, gray.height);
  for (int y = 0; y < gray.height; ++y) {
    const int y1 = std::min(y + 1, gray.height - 1);
    for (int x = 0; x < gray.width; ++x) {
      const int x1 = std::min(x + 1, gray.width - 1);
      const float g1 = gray(x, y) - gray(x1, y1);
      const float g2 = gray(x1, y) - gray(x, y1);
      magnitude(x, y) = std::sqrt(g1 * g1 + g2 * g2);
    }
  }
  return magnitude;
}

double EdgeThreshold(const Grid<float>& magnitude,
                     const EdgeOptions& options) {
  if (magnitude.Empty()) return options.min_threshold;
  std::vector<float> values = magnitude.data;
  std::nth_element(values.begin(), values.begin() + values.size() / 2,
                   values.end());
  const double noise = values[values.size() / 2] / 1.1774;
  return std::max(options.min_threshold, options.noise_factor * noise);
}

Grid<uint8_t> DetectEdges(const Grid<float>& gray,
                          const EdgeOptions& options) {
  const Grid<float> magnitude =
      RobertsMagnitude(GaussianSmooth(gray, options.smoothing));
  const double threshold = EdgeThreshold(magnitude, options);
  Grid<uint8_t> edges(gray.width, gray.height, 0);
  for (size_t i = 0; i < edges.data.size(); ++i) {
    edges.data[i] = magnitude.data[i] > threshold ? 1 : 0;
  }
  return edges;
}

Grid<int32_t> DispersedRegions(const Grid<uint8_t>& edges, int* num_regions) {
  Grid<int32_t> regions(edges.width, edges.height, -1);
  int next = 0;
  std::deque<int> queue;
  for (int start = 0; start < static_cast<int>(edges.Size()); ++start) {
    if (edges.data[start] || regions.data[start] >= 0) continue;
    regions.data[start] = next;
    queue.push_back(start);
    while (!queue.empty()) {
      const int p = queue.front();
      queue.pop_front();
      const int x = p % edges.width;
      const int y = p / edges.width;
      const int nx[4] = {x - 1, x + 1, x, x};
      const int ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (!edges.Inside(nx[k], ny[k])) continue;
        const int q = ny[k] * edges.width + nx[k];
        if (edges.data[q] || regions.data[q] >= 0) continue;
        regions.data[q] = next;
        queue.push_back(q);
      }
    }
    ++next;
  }
  if (num_regions != nullptr) *num_regions = next;
  return regions;
}

std::vector<std::vector<int>> ConnectedComponents(
    const Grid<int32_t>& labels, const std::vector<int>& pixels) {
  std::vector<std::vector<int>> components;
  std::vector<char> visited(pixels.size(), 0);
  std::vector<int> position(labels.Size(), -1);
  for (size_t i = 0; i < pixels.size(); ++i) position[pixels[i]] = static_cast<int>(i);
  std::deque<int> queue;
  for (size_t i = 0; i < pixels.size(); ++i) {
    if (visited[i]) continue;
    const int32_t label = labels.data[pixels[i]];
    std::vector<int> component;
    visited[i] = 1;
    queue.push_back(pixels[i]);
    while (!queue.empty()) {
      const int p = queue.front();
      queue.pop_front();
      component.push_back(p);
      const int x = p % labels.width;
      const int y = p / labels.width;
      const int nx[4] = {x - 1, x + 1, x, x};
      const int ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (!labels.Inside(nx[k], ny[k])) continue;
        const int q = ny[k] * labels.width + nx[k];
        const int pos = position[q];
        if (pos < 0 || visited[pos] || labels.data[q] != label) continue;
        visited[pos] = 1;
        queue.push_back(q);
      }
    }
    components.push_back(std::move(component));
  }
  return components;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
