// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The checked Reconstruction of a sparse model: what the one reader of both
// commands (compact_sparse_model.h) reads text models through. COLMAP's
// reader accepts a truncated images.txt (it reads the images before the
// cut) and a points3D file that lacks the points its images refer to; its
// users then fail with an uncaught unordered_map::at that names no file, or
// silently work on a fraction of the images.
#pragma once

#include <string>

#include "colmap/scene/reconstruction.h"

namespace colmap {
namespace mvs {
namespace dvp {

// Reads cameras, images and points3D from `sparse_dir` (binary if all three
// .bin files exist, else text, as Reconstruction::Read), then checks that
// a text file holds as many entries as its header says, that every image's
// camera and every point its observations refer to exist, and that every
// point's track refers to existing images. Throws std::invalid_argument
// naming the offending file.
Reconstruction ReadSparseModel(const std::string& sparse_dir);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
