// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The scene's writers that colmap_dvp_util has no counterpart of; the rest
// (plain files, Mat, NPY, PNG) are the library's checked atomic writers
// (colmap/mvs/dvp/util/). These commit through a rename too, so a crash
// never leaves a half-written file under its final name.
#pragma once

#include "colmap/scene/reconstruction.h"
#include "colmap/util/ply.h"

#include <cstdint>
#include <string>
#include <vector>

namespace colmap {
namespace dvp_bench {

// 8-bit PNG of a raw buffer; `channels` 1 (grey) or 3 (interleaved RGB),
// rows top first, written through the library's WritePngFile.
void WritePngAtomic(const std::string& path,
                    int width,
                    int height,
                    int channels,
                    const std::vector<uint8_t>& data);

// cameras.bin, images.bin, points3D.bin in `sparse_dir` (created if
// missing).
void WriteSparseModelAtomic(const std::string& sparse_dir,
                            const Reconstruction& reconstruction);

// Binary little-endian PLY with float x, y, z, nx, ny, nz.
void WritePlyAtomic(const std::string& path,
                    const std::vector<PlyPoint>& points);

}  // namespace dvp_bench
}  // namespace colmap
