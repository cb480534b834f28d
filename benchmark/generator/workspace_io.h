// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Atomic writers for the files of a workspace: each file is written to
// `<path>.tmp` and renamed into place, so a crash never leaves a
// half-written file under its final name.
#pragma once

#include "colmap/scene/reconstruction.h"
#include "colmap/util/ply.h"

#include <cstdint>
#include <string>
#include <vector>

namespace colmap {
namespace dvp_bench {

void WriteFileAtomic(const std::string& path, const std::string& contents);

// 8-bit PNG; `channels` 1 (grey) or 3 (interleaved RGB), rows top first.
void WritePngAtomic(const std::string& path,
                    int width,
                    int height,
                    int channels,
                    const std::vector<uint8_t>& data);

// COLMAP's mvs::Mat<float> format ("W&H&D&" then little-endian float32,
// channel-planar), as read by DepthMap/NormalMap/Mat::Read.
void WriteMatAtomic(const std::string& path,
                    int width,
                    int height,
                    int depth,
                    const std::vector<float>& data);

// The NPY 1.0 header for a C-order little-endian float32 array of `shape`
// (rows, cols), padded to a multiple of 64 bytes as numpy writes it.
std::string NpyHeaderFloat32(int rows, int cols);

void WriteNpyAtomic(const std::string& path,
                    int rows,
                    int cols,
                    const std::vector<float>& data);

// cameras.bin, images.bin, points3D.bin in `sparse_dir` (created if
// missing).
void WriteSparseModelAtomic(const std::string& sparse_dir,
                            const Reconstruction& reconstruction);

// Binary little-endian PLY with float x, y, z, nx, ny, nz.
void WritePlyAtomic(const std::string& path,
                    const std::vector<PlyPoint>& points);

}  // namespace dvp_bench
}  // namespace colmap
