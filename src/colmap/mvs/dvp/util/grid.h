// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// A dense row-major 2D array, the one in-memory image type of the priors and
// of the shared file helpers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace colmap {
namespace mvs {
namespace dvp {

struct Rgb {
  uint8_t r = 0;
  uint8_t g = 0;
  uint8_t b = 0;
};

template <typename T>
struct Grid {
  int width = 0;
  int height = 0;
  // Row-major: the value at column x, row y is data[y * width + x].
  std::vector<T> data;

  Grid() = default;
  Grid(int w, int h, const T& value = T())
      : width(w), height(h), data(static_cast<size_t>(w) * h, value) {}

  bool Empty() const { return data.empty(); }
  size_t Size() const { return data.size(); }
  bool Inside(int x, int y) const {
    return x >= 0 && y >= 0 && x < width && y < height;
  }
  T& operator()(int x, int y) {
    return data[static_cast<size_t>(y) * width + x];
  }
  const T& operator()(int x, int y) const {
    return data[static_cast<size_t>(y) * width + x];
  }
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
