// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// dvp_evaluate: scores a dense workspace against a generated scene's GT (or,
// without GT, by view consistency), and draws side-by-side previews.
// Run with --help for the flags.

#include "compose.h"
#include "evaluation.h"
#include "flags.h"


#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/util/logging.h"

#include <iostream>
#include <string>
#include <vector>

namespace colmap {
namespace dvp_eval {
namespace {

constexpr char kUsage[] = R"(usage:
  dvp_evaluate [evaluate] --scene_path SCENE [--workspace_path WS] [flags]
  dvp_evaluate compose --scene_path SCENE --method LABEL=WS [--method ...]
                       --output_png PATH [flags]

evaluate flags:
  --scene_path PATH          scene folder (dense workspace; gt/ if generated)
  --workspace_path PATH      the method's dense workspace (default: scene)
  --fused_path PATH          fused cloud (default: WS/fused.ply; if that is
                             missing the reconstruction counts as empty)
  --input_type TYPE          geometric (default) or photometric maps
  --mode MODE                auto (default: gt when SCENE/gt exists), gt, real
  --output_json PATH         write the full report here
  --tolerances LIST          cloud tolerances in metres
                             (default 0.01,0.02,0.05,0.1,0.2,0.5)
  --headline_tolerance T     default 0.02
  --voxel_size S             cell size of the cloud averaging (default 0.01)
  --depth_tolerances LIST    depth-map tolerances in metres (default 0.02,0.1)
  --num_neighbors N          views checked for agreement (default 4)
  --max_relative_depth R     agreement depth tolerance (default 0.01)
  --max_reprojection_px P    agreement pixel tolerance (default 1)
  --preview_dir DIR          write <view>.depth.png / <view>.error.png here
  --preview_views LIST       view names (default: first, middle, last)
  --error_max E              metres at the top of the error colours (0.05)
  --num_threads N            default: all cores

compose flags:
  --scene_path, --input_type, --mode, --error_max as above
  --method LABEL=WS          one per column, in order
  --input_types LIST         per method, in order (default: --input_type)
  --views LIST               view names (default: first, middle, last)
  --output_png PATH
  --tile_width W             pixels per tile (default 320)
)";

int RunEvaluate(const std::vector<std::string>& args) {
  const Flags flags(
      args, {"scene_path", "workspace_path", "fused_path", "input_type",
             "mode", "output_json", "tolerances", "headline_tolerance",
             "voxel_size", "depth_tolerances", "num_neighbors",
             "max_relative_depth", "max_reprojection_px", "preview_dir",
             "preview_views", "error_max", "num_threads"});
  EvaluationOptions options;
  options.scene_path = flags.GetRequired("scene_path");
  options.workspace_path = flags.Get("workspace_path", "");
  options.fused_path = flags.Get("fused_path", "");
  options.input_type = flags.Get("input_type", options.input_type);
  options.mode = flags.Get("mode", options.mode);
  options.cloud.tolerances =
      flags.GetDoubles("tolerances", options.cloud.tolerances);
  options.headline_tolerance =
      flags.GetDouble("headline_tolerance", options.headline_tolerance);
  options.cloud.voxel_size =
      flags.GetDouble("voxel_size", options.cloud.voxel_size);
  options.depth.tolerances =
      flags.GetDoubles("depth_tolerances", options.depth.tolerances);
  options.consistency.num_neighbors =
      flags.GetInt("num_neighbors", options.consistency.num_neighbors);
  options.consistency.max_relative_depth = flags.GetDouble(
      "max_relative_depth", options.consistency.max_relative_depth);
  options.consistency.max_reprojection_px = flags.GetDouble(
      "max_reprojection_px", options.consistency.max_reprojection_px);
  options.preview_dir = flags.Get("preview_dir", "");
  options.preview_views = flags.GetStrings("preview_views");
  options.error_max = flags.GetDouble("error_max", options.error_max);
  options.num_threads = flags.GetInt("num_threads", options.num_threads);

  const EvaluationReport report = Evaluate(options);
  const std::string output_json = flags.Get("output_json", "");
  if (!output_json.empty()) {
    mvs::dvp::WriteFileAtomically(output_json, ReportToJson(report, options).Dump());
  }
  std::cout << ReportSummary(report, options) << std::flush;
  return 0;
}

int RunCompose(const std::vector<std::string>& args) {
  const Flags flags(args,
                    {"scene_path", "method", "views", "input_type",
                     "input_types", "mode", "output_png", "tile_width",
                     "error_max"});
  ComposeOptions options;
  options.scene_path = flags.GetRequired("scene_path");
  for (const std::string& method : flags.GetAll("method")) {
    const size_t equals = method.find('=');
    THROW_CHECK(equals != std::string::npos && equals > 0 &&
                equals + 1 < method.size())
        << "--method '" << method << "': write LABEL=WORKSPACE.";
    options.methods.push_back(
        {method.substr(0, equals), method.substr(equals + 1), ""});
  }
  const std::vector<std::string> input_types = flags.GetStrings("input_types");
  if (!input_types.empty()) {
    THROW_CHECK_EQ(input_types.size(), options.methods.size())
        << "--input_types needs one entry per --method.";
    for (size_t i = 0; i < input_types.size(); ++i) {
      options.methods[i].input_type = input_types[i];
    }
  }
  options.views = flags.GetStrings("views");
  options.input_type = flags.Get("input_type", options.input_type);
  options.mode = flags.Get("mode", options.mode);
  options.output_path = flags.GetRequired("output_png");
  options.tile_width = flags.GetInt("tile_width", options.tile_width);
  options.error_max = flags.GetDouble("error_max", options.error_max);
  const std::vector<std::string> views = ComposeSideBySide(options);
  std::cout << "dvp_evaluate compose: " << options.output_path << " ("
            << views.size() << " views x " << options.methods.size()
            << " methods)\n";
  return 0;
}

}  // namespace
}  // namespace dvp_eval
}  // namespace colmap

int main(int argc, char** argv) {
  colmap::InitializeGlog(argv);
  FLAGS_logtostderr = true;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (const std::string& arg : args) {
    if (arg == "--help" || arg == "-h") {
      std::cout << colmap::dvp_eval::kUsage;
      return 0;
    }
  }
  std::string command = "evaluate";
  if (!args.empty() && args[0].compare(0, 2, "--") != 0) {
    command = args[0];
    args.erase(args.begin());
  }
  try {
    if (command == "evaluate") return colmap::dvp_eval::RunEvaluate(args);
    if (command == "compose") return colmap::dvp_eval::RunCompose(args);
    std::cerr << "dvp_evaluate: unknown command '" << command
              << "'; use evaluate or compose.\n"
              << colmap::dvp_eval::kUsage;
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "dvp_evaluate: " << error.what() << "\n";
    return 1;
  }
}
