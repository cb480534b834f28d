// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "compose.h"

#include "evaluation.h"
#include "previews.h"
#include "scene_io.h"
#include "workspace_paths.h"

#include "colmap/mvs/dvp/util/png_file.h"
#include "colmap/sensor/bitmap.h"
#include "colmap/util/logging.h"
#include "colmap/util/misc.h"

#include <algorithm>
#include <optional>

namespace colmap {
namespace dvp_eval {

void ComposeOptions::Check() const {
  THROW_CHECK(ExistsDir(scene_path)) << scene_path << ": no such scene folder.";
  THROW_CHECK(!methods.empty())
      << "give at least one --method LABEL=WORKSPACE.";
  for (const ComposeMethod& method : methods) {
    THROW_CHECK(ExistsDir(method.workspace))
        << method.workspace << ": no such workspace (method " << method.label
        << ").";
    THROW_CHECK(method.input_type.empty() ||
                method.input_type == "geometric" ||
                method.input_type == "photometric")
        << "method " << method.label
        << ": input type must be geometric or photometric.";
  }
  THROW_CHECK(!output_path.empty()) << "--output_png is required.";
  THROW_CHECK(input_type == "geometric" || input_type == "photometric")
      << "--input_type must be geometric or photometric.";
  THROW_CHECK(mode == "auto" || mode == "gt" || mode == "real")
      << "--mode must be auto, gt or real.";
  THROW_CHECK_GT(tile_width, 0) << "--tile_width must be positive.";
  THROW_CHECK_GT(error_max, 0.0) << "--error_max must be positive.";
}

std::vector<std::string> ComposeSideBySide(const ComposeOptions& options) {
  options.Check();
  const bool has_gt =
      options.mode == "gt" ||
      (options.mode == "auto" && ExistsDir(GtDir(options.scene_path)));
  const SceneViews scene_views = ReadSceneViews(
      SparsePath(options.scene_path, options.methods.front().workspace));
  const std::vector<View>& views = scene_views.views;

  std::vector<std::string> names = options.views;
  if (names.empty()) {
    std::vector<std::string> all;
    for (const View& view : views) all.push_back(view.Name());
    names = SpreadSelection(all, 3);
  }

  std::vector<std::vector<Bitmap>> rows;
  for (const std::string& name : names) {
    const int v = FindView(views, name);
    THROW_CHECK_GE(v, 0) << "--views: no view named '" << name
                         << "' in the sparse model.";
    const int width = options.tile_width;
    const int height = std::max(
        1, static_cast<int>(std::lround(static_cast<double>(width) *
                                        views[v].Height() / views[v].Width())));

    std::vector<std::optional<FloatMap>> estimates;
    for (const ComposeMethod& method : options.methods) {
      estimates.push_back(ReadFloatMapIfExists(EstimatedDepthPath(
          method.workspace, name,
          method.input_type.empty() ? options.input_type
                                    : method.input_type)));
    }

    std::vector<Bitmap> depth_row;
    std::vector<Bitmap> error_row;
    std::pair<double, double> range = scene_views.sparse_depth_range[v];
    std::optional<FloatMap> gt_depth;
    if (has_gt) {
      gt_depth = ReadFloatMapIfExists(GtDepthPath(options.scene_path, name));
      THROW_CHECK(gt_depth.has_value())
          << GtDepthPath(options.scene_path, name)
          << ": missing; regenerate the scene or pick other --views.";
      range = DepthRange(*gt_depth);
      depth_row.push_back(
          RenderDepth(*gt_depth, range.first, range.second, width, height));
      const std::optional<ByteMap> mask =
          ReadMaskIfExists(GtTexturelessPath(options.scene_path, name));
      error_row.push_back(mask ? RenderMask(*mask, &*gt_depth, width, height)
                               : RenderBlank(width, height));
    } else {
      Bitmap image;
      const std::string image_path = ImagePath(options.scene_path, name);
      if (image.Read(image_path, /*as_rgb=*/true)) {
        image.Rescale(width, height);
        depth_row.push_back(image);
      } else {
        depth_row.push_back(RenderBlank(width, height));
      }
      if (range.second <= range.first) {
        for (const auto& estimate : estimates) {
          if (estimate) {
            range = DepthRange(*estimate);
            break;
          }
        }
      }
    }

    for (const auto& estimate : estimates) {
      depth_row.push_back(
          estimate ? RenderDepth(*estimate, range.first, range.second, width,
                                 height)
                   : RenderBlank(width, height));
      if (has_gt) {
        error_row.push_back(RenderError(estimate ? &*estimate : nullptr,
                                        *gt_depth, options.error_max, width,
                                        height));
      }
    }
    rows.push_back(std::move(depth_row));
    if (has_gt) rows.push_back(std::move(error_row));
  }

  const std::string parent = GetParentDir(options.output_path);
  if (!parent.empty()) CreateDirIfNotExists(parent, /*recursive=*/true);
  mvs::dvp::WritePngFile(options.output_path, ComposeGrid(rows, /*gap=*/4));
  return names;
}

}  // namespace dvp_eval
}  // namespace colmap
