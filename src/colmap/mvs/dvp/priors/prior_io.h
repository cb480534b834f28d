// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Files of the depth-edge aligned prior, the only interface between the
// priors (CPU, `colmap dvp_prior_extractor`) and the DVP kernel.
//
// Per image `<image_name>` of a COLMAP dense workspace, in
// `<workspace>/stereo/dvp_priors/` (an image name with folders, such as
// `cam0/a.png`, gets the same folders there):
//
//   <image_name>.labels.bin   Homogeneous-area label map. COLMAP Mat format:
//                             the ASCII header `W&H&1&` followed by W*H
//                             float32 values, little-endian, row-major
//                             (value of column x, row y at index y*W + x).
//                             W x H is the workspace image's size. A value
//                             k >= 0 is the id of homogeneous area k (always
//                             an exact integer; the extractor numbers areas
//                             0..N-1 in raster order, readers should not
//                             rely on it); -1 marks boundary / unassigned
//                             pixels (edges, depth edges, regions of at most
//                             eta pixels), which belong to no area. No other
//                             values occur.
//   <image_name>.edges.png    8-bit grayscale PNG of W x H: 255 = Roberts
//                             edge pixel, 0 = not an edge.
//   <image_name>.depth.bin    The coarse depth aligned to the SfM points, in
//                             COLMAP depth-map format (the same header and
//                             layout as stereo/depth_maps/*.bin, W x H x 1,
//                             metric camera-z depth); 0 = invalid. All
//                             zeros when a monocular map could not be
//                             aligned (too few SfM points; a warning names
//                             the image).
//   <image_name>.<what>.png   Optional previews (--DvpPriors.write_previews),
//                             RGB, one colour per id, -1 in black:
//                             `regions` (dispersed regions larger than eta),
//                             `eroded` (after erosion), `dilated` (after
//                             dilation), `labels` (final areas blended over
//                             the image), and `inverse_depth` (grayscale,
//                             near = bright). edges.png is the edge preview.
//
// Every file is written to a unique temporary and renamed
// (util/atomic_file.h), so a reader never sees a half-written file. An image
// is finished when its three non-preview files pass CheckPriorOutputs.
#pragma once

#include "colmap/mvs/dvp/util/grid.h"

#include <cstdint>
#include <string>

namespace colmap {
namespace mvs {
namespace dvp {

// The label of pixels that belong to no homogeneous area.
constexpr int32_t kBoundaryLabel = -1;

// width, height, and data (row-major, data[y * width + x]).
using LabelMap = Grid<int32_t>;

// Reads a label map. Throws std::invalid_argument naming the file if it is
// missing, truncated, has trailing bytes, has depth != 1, or holds a value
// that is not an integer >= -1.
LabelMap ReadLabelMap(const std::string& path);
void WriteLabelMap(const std::string& path, const LabelMap& labels);

// A COLMAP Mat<float> file of depth 1 (depth maps, label maps), checked as
// strictly as ReadLabelMap (missing, truncated, trailing bytes, depth != 1).
// Values are not checked.
Grid<float> ReadFloatMat(const std::string& path);
void WriteFloatMat(const std::string& path, const Grid<float>& mat);

// 8-bit grayscale and RGB (3 bytes per pixel, r g b) PNG files.
Grid<uint8_t> ReadGrayPng(const std::string& path);
void WriteGrayPng(const std::string& path, const Grid<uint8_t>& image);
void WriteRgbPng(const std::string& path, const Grid<Rgb>& image);

// Preview rendering: a fixed pseudo-random colour per label, black for -1;
// with `gray` (0..255, same size) the colours are blended over the image.
Grid<Rgb> RenderLabels(const Grid<int32_t>& labels,
                       const Grid<float>* gray = nullptr);
// Grayscale of inverse depth between its 1st and 99th percentile, black
// where missing (NaN).
Grid<uint8_t> RenderInverseDepth(const Grid<float>& inverse_depth);

// Where the files of one image live; the folder is the workspace's
// (workspace/workspace_paths.h).
std::string PriorsDirectory(const std::string& workspace_path);
std::string LabelMapPath(const std::string& priors_dir,
                         const std::string& image_name);
std::string EdgeMapPath(const std::string& priors_dir,
                        const std::string& image_name);
std::string PriorDepthPath(const std::string& priors_dir,
                           const std::string& image_name);
std::string PreviewPath(const std::string& priors_dir,
                        const std::string& image_name,
                        const std::string& what);

// True when the label map, edge map and depth of the image all exist.
bool PriorOutputsExist(const std::string& priors_dir,
                       const std::string& image_name);

// Why the image's prior is no finished output, or "" when it is: the label
// map, edge map and depth must all exist, read strictly, be width x height
// (the image's size) and hold finite values, the depth no negative one.
std::string CheckPriorOutputs(const std::string& priors_dir,
                              const std::string& image_name,
                              int width,
                              int height);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
