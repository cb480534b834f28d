// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/kernel/fitted_normals.h"

#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace colmap {
namespace mvs {
namespace dvp {

std::vector<Vec3> FitNormalsToDepth(const std::vector<float>& depth, int width, int height,
                                    const Intrinsics& K, const std::vector<Plane>& planes,
                                    int num_threads) {
  const size_t n = static_cast<size_t>(width) * height;
  if (depth.size() != n || planes.size() != n) {
    throw std::invalid_argument("FitNormalsToDepth: the depth and plane maps must have " +
                                std::to_string(n) + " pixels");
  }
#ifdef _OPENMP
  if (num_threads <= 0) num_threads = omp_get_max_threads();
#endif
  const ImageView view{depth.data(), width, height};
  const int step = FittedNormalStep(width, height);
  std::vector<Vec3> normals(n);
#pragma omp parallel for schedule(dynamic, 4) num_threads(num_threads)
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const PixelOffset i = RowMajorOffset(x, y, width);
      normals[i] = DepthFittedNormal(view, K, x, y, step, planes[i]);
    }
  }
  return normals;
}

std::vector<Vec3> NormalsToWrite(const PassResult& result, int width, int height,
                                 const Intrinsics& K, const KernelParams& params,
                                 int num_threads) {
  if (params.depth_fitted_normals) {
    return FitNormalsToDepth(result.filtered_depth, width, height, K, result.planes,
                             num_threads);
  }
  std::vector<Vec3> normals(result.planes.size());
  for (size_t i = 0; i < normals.size(); ++i) normals[i] = result.planes[i].n;
  return normals;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
