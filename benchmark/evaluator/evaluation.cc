// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "evaluation.h"

#include "point_cloud.h"
#include "previews.h"
#include "scene_io.h"
#include "workspace_paths.h"

#include "colmap/mvs/dvp/util/png_file.h"
#include "colmap/util/logging.h"
#include "colmap/util/misc.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>

namespace colmap {
namespace dvp_eval {
namespace {

std::vector<std::string> ViewNames(const std::vector<View>& views) {
  std::vector<std::string> names;
  for (const View& view : views) names.push_back(view.Name());
  return names;
}

std::set<std::string> ResolvePreviewViews(const EvaluationOptions& options,
                                          const std::vector<View>& views) {
  if (options.preview_dir.empty()) return {};
  std::vector<std::string> names = options.preview_views;
  if (names.empty()) names = SpreadSelection(ViewNames(views), 3);
  for (const std::string& name : names) {
    THROW_CHECK_GE(FindView(views, name), 0)
        << "--preview_views: no view named '" << name
        << "' in the sparse model.";
  }
  return std::set<std::string>(names.begin(), names.end());
}

// The values as an array; null when there are none (a scene without
// textureless ground truth).
Json ArrayOrNull(const std::vector<double>& values) {
  return values.empty() ? Json() : Json(values);
}

Json DepthViewToJson(const ViewDepthMetrics& view) {
  Json json = Json::Object();
  json.Set("name", view.name);
  json.Set("has_estimate", view.has_estimate);
  json.Set("num_gt_pixels", view.num_gt_pixels);
  json.Set("num_textureless_pixels", view.num_textureless_pixels);
  json.Set("coverage", view.coverage);
  json.Set("completeness", view.completeness);
  json.Set("textureless_completeness", ArrayOrNull(view.textureless_completeness));
  json.Set("accuracy", view.accuracy);
  json.Set("mean_absolute_error", view.mean_absolute_error);
  json.Set("mean_normal_error_deg", view.mean_normal_error_deg);
  json.Set("edge_band_pixels", view.edge_fattening.num_band_pixels);
  json.Set("edge_band_estimated", view.edge_fattening.num_estimated);
  json.Set("edge_fattening", view.edge_fattening.FattenedPercent());
  return json;
}

Json ConsistencyViewToJson(const ViewConsistency& view) {
  Json json = Json::Object();
  json.Set("name", view.name);
  json.Set("has_map", view.has_map);
  json.Set("coverage", view.coverage);
  json.Set("agreement", view.agreement);
  json.Set("neighbors", view.neighbors);
  return json;
}

double At(const std::vector<double>& values, const int index) {
  if (index < 0 || index >= static_cast<int>(values.size())) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return values[index];
}

std::string FormatPercent(const double value) {
  if (!std::isfinite(value)) return "n/a";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f", value);
  return buffer;
}

}  // namespace

void EvaluationOptions::Check() const {
  THROW_CHECK(!scene_path.empty()) << "--scene_path is required.";
  THROW_CHECK(ExistsDir(scene_path))
      << scene_path << ": no such scene folder.";
  THROW_CHECK(ExistsDir(WorkspacePath()))
      << WorkspacePath() << ": no such workspace folder.";
  THROW_CHECK(input_type == "geometric" || input_type == "photometric")
      << "--input_type must be geometric or photometric, not '" << input_type
      << "'.";
  THROW_CHECK(mode == "auto" || mode == "gt" || mode == "real")
      << "--mode must be auto, gt or real, not '" << mode << "'.";
  THROW_CHECK_GT(error_max, 0.0) << "--error_max must be positive.";
  cloud.Check();
  depth.Check();
  consistency.Check();
}

std::string EvaluationOptions::WorkspacePath() const {
  return workspace_path.empty() ? scene_path : workspace_path;
}

std::string EvaluationOptions::FusedPath() const {
  return fused_path.empty() ? JoinPaths(WorkspacePath(), "fused.ply")
                            : fused_path;
}

std::vector<std::string> SpreadSelection(const std::vector<std::string>& names,
                                         const size_t count) {
  std::vector<std::string> selected;
  if (names.empty() || count == 0) return selected;
  const size_t n = std::min(count, names.size());
  for (size_t i = 0; i < n; ++i) {
    const size_t index = n == 1 ? 0 : i * (names.size() - 1) / (n - 1);
    if (selected.empty() || selected.back() != names[index]) {
      selected.push_back(names[index]);
    }
  }
  return selected;
}

EvaluationReport Evaluate(const EvaluationOptions& options) {
  options.Check();
  const std::string workspace = options.WorkspacePath();
  EvaluationReport report;
  report.has_gt = options.mode == "gt" ||
                  (options.mode == "auto" && ExistsDir(GtDir(options.scene_path)));
  if (report.has_gt) {
    THROW_CHECK(ExistsFile(GtPointsPath(options.scene_path)))
        << GtPointsPath(options.scene_path)
        << ": missing; regenerate the scene with dvp_make_scene, or pass "
        << "--mode real for a scene without ground truth.";
  }

  const SceneViews scene_views =
      ReadSceneViews(SparsePath(options.scene_path, workspace));
  const std::vector<View>& views = scene_views.views;
  report.num_views = views.size();
  const std::set<std::string> preview_names =
      ResolvePreviewViews(options, views);
  if (!options.preview_dir.empty()) {
    CreateDirIfNotExists(options.preview_dir, /*recursive=*/true);
  }

  const std::string fused_path = options.FusedPath();
  PointCloud fused;
  if (ExistsFile(fused_path)) {
    fused = ReadPly(fused_path);
    report.fused_found = true;
  } else {
    THROW_CHECK(options.fused_path.empty())
        << fused_path << ": no such fused cloud; run `colmap stereo_fusion "
        << "--output_path " << fused_path << "` first.";
    LOG(WARNING) << fused_path
                 << ": missing; evaluating as an empty reconstruction.";
  }
  report.num_fused_points = fused.Size();
  LOG(INFO) << "Fused cloud: " << fused.Size() << " points";

  PointCloud gt_cloud;
  std::optional<TexturelessVotes> votes;
  if (report.has_gt) {
    gt_cloud = ReadPly(GtPointsPath(options.scene_path));
    LOG(INFO) << "GT cloud: " << gt_cloud.Size() << " points";
    TexturelessLabelOptions textureless = options.textureless;
    textureless.num_threads = options.num_threads;
    votes.emplace(gt_cloud.points, textureless);
  }
  bool any_mask = false;

  std::vector<std::optional<FloatMap>> estimates(views.size());
  for (size_t v = 0; v < views.size(); ++v) {
    const std::string& name = views[v].Name();
    estimates[v] = ReadFloatMapIfExists(
        EstimatedDepthPath(workspace, name, options.input_type));
    report.num_depth_maps_found += estimates[v].has_value();
    const FloatMap* estimate = estimates[v] ? &*estimates[v] : nullptr;
    const bool preview = preview_names.count(name) > 0;
    const std::string preview_prefix =
        preview ? JoinPaths(options.preview_dir, name) : "";

    if (!report.has_gt) {
      if (preview && estimate != nullptr) {
        auto range = scene_views.sparse_depth_range[v];
        if (range.second <= range.first) range = DepthRange(*estimate);
        mvs::dvp::WritePngFile(preview_prefix + ".depth.png",
                               RenderDepth(*estimate, range.first, range.second,
                                           views[v].Width(), views[v].Height()));
        report.previews_written.push_back(preview_prefix + ".depth.png");
      }
      continue;
    }

    const std::optional<FloatMap> gt_depth =
        ReadFloatMapIfExists(GtDepthPath(options.scene_path, name));
    if (!gt_depth) {
      LOG(WARNING) << GtDepthPath(options.scene_path, name)
                   << ": missing; view left out of the depth metrics.";
      continue;
    }
    const std::optional<ByteMap> mask =
        ReadMaskIfExists(GtTexturelessPath(options.scene_path, name));
    const std::optional<FloatMap> gt_normals =
        ReadFloatMapIfExists(GtNormalPath(options.scene_path, name));
    const std::optional<FloatMap> normals = ReadFloatMapIfExists(
        EstimatedNormalPath(workspace, name, options.input_type));
    report.depth_views.push_back(ComputeViewDepthMetrics(
        name, *gt_depth, estimate, mask ? &*mask : nullptr,
        gt_normals ? &*gt_normals : nullptr, normals ? &*normals : nullptr,
        options.depth));
    if (mask) {
      votes->AddView(views[v], *gt_depth, *mask);
      any_mask = true;
    }
    if (preview) {
      const auto range = DepthRange(*gt_depth);
      const int width = static_cast<int>(gt_depth->GetWidth());
      const int height = static_cast<int>(gt_depth->GetHeight());
      if (estimate != nullptr) {
        mvs::dvp::WritePngFile(preview_prefix + ".depth.png",
                               RenderDepth(*estimate, range.first, range.second,
                                           width, height));
        report.previews_written.push_back(preview_prefix + ".depth.png");
      }
      mvs::dvp::WritePngFile(preview_prefix + ".error.png",
                             RenderError(estimate, *gt_depth, options.error_max,
                                         width, height));
      report.previews_written.push_back(preview_prefix + ".error.png");
    }
  }

  if (report.has_gt) {
    THROW_CHECK(!report.depth_views.empty())
        << JoinPaths(options.scene_path, "gt", "depth_maps")
        << ": no GT depth map for any view of the sparse model; regenerate "
        << "the scene.";
    report.depth_mean = AverageDepthMetrics(report.depth_views,
                                            options.depth.tolerances.size());
    LOG(INFO) << "Scored the depth maps of " << report.depth_views.size()
              << " views; computing cloud metrics";
    CloudMetricsOptions cloud_options = options.cloud;
    cloud_options.num_threads = options.num_threads;
    if (std::find(cloud_options.tolerances.begin(),
                  cloud_options.tolerances.end(),
                  options.headline_tolerance) ==
        cloud_options.tolerances.end()) {
      cloud_options.tolerances.push_back(options.headline_tolerance);
      std::sort(cloud_options.tolerances.begin(),
                cloud_options.tolerances.end());
    }
    report.cloud = ComputeCloudMetrics(
        fused.points, gt_cloud.points,
        any_mask ? votes->Labels() : std::vector<uint8_t>(), cloud_options);
  }

  LOG(INFO) << "Checking view consistency";
  ConsistencyOptions consistency = options.consistency;
  consistency.num_threads = options.num_threads;
  report.consistency_views = ComputeViewConsistency(
      views, estimates,
      SelectNeighbors(scene_views, PatchMatchConfigPath(workspace),
                      consistency.num_neighbors),
      consistency);
  report.consistency_mean = AverageConsistency(report.consistency_views);
  return report;
}

Json ReportToJson(const EvaluationReport& report,
                  const EvaluationOptions& options) {
  Json json = Json::Object();
  json.Set("mode", report.has_gt ? "gt" : "real");
  json.Set("units", "percent for shares, metres for tolerances and errors");
  json.Set("scene_path", options.scene_path);
  json.Set("workspace_path", options.WorkspacePath());
  json.Set("fused_path", options.FusedPath());
  json.Set("input_type", options.input_type);
  json.Set("fused_found", report.fused_found);
  json.Set("num_fused_points", report.num_fused_points);
  json.Set("num_views", report.num_views);
  json.Set("num_depth_maps_found", report.num_depth_maps_found);

  if (report.cloud) {
    const CloudMetrics& cloud = *report.cloud;
    const int h = cloud.ToleranceIndex(options.headline_tolerance);
    Json headline = Json::Object();
    headline.Set("tolerance", options.headline_tolerance);
    headline.Set("f1", At(cloud.f1, h));
    headline.Set("accuracy", At(cloud.accuracy, h));
    headline.Set("completeness", At(cloud.completeness, h));
    headline.Set("textureless_completeness",
                 At(cloud.textureless_completeness, h));
    json.Set("headline", headline);

    Json cloud_json = Json::Object();
    cloud_json.Set("voxel_size", options.cloud.voxel_size);
    cloud_json.Set("num_gt_points", cloud.num_gt_points);
    cloud_json.Set("num_textureless_gt_points",
                   cloud.num_textureless_gt_points);
    cloud_json.Set("tolerances", cloud.tolerances);
    cloud_json.Set("accuracy", cloud.accuracy);
    cloud_json.Set("completeness", cloud.completeness);
    cloud_json.Set("f1", cloud.f1);
    cloud_json.Set("textureless_completeness", ArrayOrNull(cloud.textureless_completeness));
    json.Set("cloud", cloud_json);

    Json depth = Json::Object();
    depth.Set("tolerances", options.depth.tolerances);
    depth.Set("mean", DepthViewToJson(report.depth_mean));
    Json depth_views = Json::Array();
    for (const ViewDepthMetrics& view : report.depth_views) {
      depth_views.Append(DepthViewToJson(view));
    }
    depth.Set("views", depth_views);
    json.Set("depth_maps", depth);
  } else {
    json.Set("headline", Json());
    json.Set("cloud", Json());
    json.Set("depth_maps", Json());
  }

  Json consistency = Json::Object();
  consistency.Set("max_relative_depth", options.consistency.max_relative_depth);
  consistency.Set("max_reprojection_px",
                  options.consistency.max_reprojection_px);
  consistency.Set("mean", ConsistencyViewToJson(report.consistency_mean));
  Json consistency_views = Json::Array();
  for (const ViewConsistency& view : report.consistency_views) {
    consistency_views.Append(ConsistencyViewToJson(view));
  }
  consistency.Set("views", consistency_views);
  json.Set("consistency", consistency);
  json.Set("previews", report.previews_written);
  return json;
}

std::string ReportSummary(const EvaluationReport& report,
                          const EvaluationOptions& options) {
  std::ostringstream out;
  out << "dvp_evaluate: " << options.WorkspacePath() << " ("
      << (report.has_gt ? "ground truth" : "real scene, no ground truth")
      << ", " << options.input_type << " maps)\n";
  out << "  fused points: " << report.num_fused_points
      << (report.fused_found ? "" : " (no fused cloud)") << "\n";
  out << "  depth maps:   " << report.num_depth_maps_found << " of "
      << report.num_views << " views\n";
  if (report.cloud) {
    const CloudMetrics& cloud = *report.cloud;
    out << "  cloud (%)     tol[cm]     F1    acc   comp  textureless-comp\n";
    for (size_t t = 0; t < cloud.tolerances.size(); ++t) {
      char line[160];
      std::snprintf(line, sizeof(line), "  %18g %7s %6s %6s  %s\n",
                    cloud.tolerances[t] * 100.0,
                    FormatPercent(cloud.f1[t]).c_str(),
                    FormatPercent(cloud.accuracy[t]).c_str(),
                    FormatPercent(cloud.completeness[t]).c_str(),
                    FormatPercent(At(cloud.textureless_completeness,
                                     static_cast<int>(t)))
                        .c_str());
      out << line;
    }
    const ViewDepthMetrics& mean = report.depth_mean;
    out << "  depth maps (%, mean over " << report.depth_views.size()
        << " views): coverage " << FormatPercent(mean.coverage);
    for (size_t t = 0; t < options.depth.tolerances.size(); ++t) {
      out << "; within " << options.depth.tolerances[t] * 100.0
          << " cm: comp " << FormatPercent(mean.completeness[t])
          << " textureless "
          << FormatPercent(At(mean.textureless_completeness,
                              static_cast<int>(t)))
          << " acc " << FormatPercent(mean.accuracy[t]);
    }
    out << "\n";
  }
  out << "  consistency (%): coverage "
      << FormatPercent(report.consistency_mean.coverage) << ", agreement "
      << FormatPercent(report.consistency_mean.agreement) << "\n";
  return out.str();
}

}  // namespace dvp_eval
}  // namespace colmap
