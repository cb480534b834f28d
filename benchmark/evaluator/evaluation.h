// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The evaluation of one method's dense workspace against a scene: cloud
// metrics of the fused cloud, per-view depth-map metrics and textureless
// completeness where the scene has gt/, and the GT-free view consistency
// always. Real-scene mode (no gt/) reports what needs no GT: fused point
// count, coverage and agreement.
#pragma once

#include "cloud_metrics.h"
#include "depth_metrics.h"
#include "json.h"
#include "textureless_points.h"
#include "view_consistency.h"

#include <optional>
#include <string>
#include <vector>

namespace colmap {
namespace dvp_eval {

struct EvaluationOptions {
  // Scene folder (dense workspace, with gt/ for generated scenes).
  std::string scene_path;
  // The method's dense workspace; defaults to scene_path.
  std::string workspace_path;
  // Defaults to <workspace_path>/fused.ply. A missing default cloud counts
  // as an empty reconstruction (the method fused nothing); a missing
  // explicit one is an error.
  std::string fused_path;
  // Which of patch_match_stereo's maps to read: geometric or photometric.
  std::string input_type = "geometric";
  // auto (gt when <scene>/gt exists), gt or real.
  std::string mode = "auto";
  double headline_tolerance = 0.02;
  CloudMetricsOptions cloud;
  DepthMetricsOptions depth;
  ConsistencyOptions consistency;
  TexturelessLabelOptions textureless;
  // When set, <name>.depth.png (and <name>.error.png with GT) per preview
  // view go here.
  std::string preview_dir;
  // Empty: the first, middle and last view.
  std::vector<std::string> preview_views;
  // Metres of |estimate - GT| at the top of the error colour ramp.
  double error_max = 0.05;
  int num_threads = -1;

  void Check() const;
  std::string WorkspacePath() const;
  std::string FusedPath() const;
};

struct EvaluationReport {
  bool has_gt = false;
  bool fused_found = false;
  size_t num_fused_points = 0;
  size_t num_views = 0;
  size_t num_depth_maps_found = 0;
  std::optional<CloudMetrics> cloud;
  std::vector<ViewDepthMetrics> depth_views;
  ViewDepthMetrics depth_mean;
  std::vector<ViewConsistency> consistency_views;
  ViewConsistency consistency_mean;
  std::vector<std::string> previews_written;
};

EvaluationReport Evaluate(const EvaluationOptions& options);

Json ReportToJson(const EvaluationReport& report,
                  const EvaluationOptions& options);

// A few lines for a person.
std::string ReportSummary(const EvaluationReport& report,
                          const EvaluationOptions& options);

// Up to `count` names spread over `names` (first, ..., last).
std::vector<std::string> SpreadSelection(const std::vector<std::string>& names,
                                         size_t count);

}  // namespace dvp_eval
}  // namespace colmap
