// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/scene_options.h"

#include "colmap/util/logging.h"

#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>

namespace colmap {
namespace dvp_bench {
namespace {

struct PresetDefaults {
  int width;
  int height;
  int num_views;
  int points_per_view;
};

bool LookupPreset(const std::string& preset, PresetDefaults* defaults) {
  if (preset == "tiny") {
    *defaults = {200, 150, 7, 60};
  } else if (preset == "small") {
    *defaults = {768, 480, 8, 120};
  } else if (preset == "medium") {
    *defaults = {1280, 800, 18, 150};
  } else if (preset == "large") {
    *defaults = {2560, 1600, 24, 200};
  } else {
    return false;
  }
  return true;
}

bool ParseInt(const std::string& text, int* value) {
  char* end = nullptr;
  const long parsed = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0') {
    return false;
  }
  *value = static_cast<int>(parsed);
  return true;
}

bool ParseUint64(const std::string& text, uint64_t* value) {
  char* end = nullptr;
  if (text.empty() || text[0] == '-') {
    return false;
  }
  const unsigned long long parsed = std::strtoull(text.c_str(), &end, 10);
  if (*end != '\0') {
    return false;
  }
  *value = static_cast<uint64_t>(parsed);
  return true;
}

bool ParseDouble(const std::string& text, double* value) {
  char* end = nullptr;
  const double parsed = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') {
    return false;
  }
  *value = parsed;
  return true;
}

using Setter = std::function<bool(const std::string&)>;

std::map<std::string, Setter> MakeSetters(SceneOptions* o) {
  std::map<std::string, Setter> setters;
  setters["preset"] = [o](const std::string& v) {
    o->preset = v;
    return true;
  };
  setters["layout"] = [o](const std::string& v) {
    o->layout = v;
    return true;
  };
  setters["camera_path"] = [o](const std::string& v) {
    o->camera_path = v;
    return true;
  };
  setters["ambient"] = [o](const std::string& v) {
    return ParseDouble(v, &o->ambient);
  };
  setters["mono_blur_px"] = [o](const std::string& v) {
    return ParseDouble(v, &o->mono_blur_px);
  };
  setters["mono_gain_distortion"] = [o](const std::string& v) {
    return ParseDouble(v, &o->mono_gain_distortion);
  };
  setters["mono_scale_drift"] = [o](const std::string& v) {
    return ParseDouble(v, &o->mono_scale_drift);
  };
  setters["mono_drop_thin"] = [o](const std::string& v) {
    int flag = 0;
    if (!ParseInt(v, &flag) || (flag != 0 && flag != 1)) return false;
    o->mono_drop_thin = flag == 1;
    return true;
  };
  setters["output_path"] = [o](const std::string& v) {
    o->output_path = v;
    return !v.empty();
  };
  setters["seed"] = [o](const std::string& v) {
    return ParseUint64(v, &o->seed);
  };
  setters["width"] = [o](const std::string& v) { return ParseInt(v, &o->width); };
  setters["height"] = [o](const std::string& v) {
    return ParseInt(v, &o->height);
  };
  setters["num_views"] = [o](const std::string& v) {
    return ParseInt(v, &o->num_views);
  };
  setters["points_per_view"] = [o](const std::string& v) {
    return ParseInt(v, &o->points_per_view);
  };
  setters["texture_strength"] = [o](const std::string& v) {
    return ParseDouble(v, &o->texture_strength);
  };
  setters["noise_sigma"] = [o](const std::string& v) {
    return ParseDouble(v, &o->noise_sigma);
  };
  setters["num_sources"] = [o](const std::string& v) {
    return ParseInt(v, &o->num_sources);
  };
  setters["fov_deg"] = [o](const std::string& v) {
    return ParseDouble(v, &o->fov_deg);
  };
  setters["supersample"] = [o](const std::string& v) {
    return ParseInt(v, &o->supersample);
  };
  setters["keypoint_sigma"] = [o](const std::string& v) {
    return ParseDouble(v, &o->keypoint_sigma);
  };
  setters["mono_long_side"] = [o](const std::string& v) {
    return ParseInt(v, &o->mono_long_side);
  };
  setters["gt_voxel_size"] = [o](const std::string& v) {
    return ParseDouble(v, &o->gt_voxel_size);
  };
  setters["num_threads"] = [o](const std::string& v) {
    return ParseInt(v, &o->num_threads);
  };
  return setters;
}

}  // namespace

SceneOptions SceneOptions::Resolved() const {
  SceneOptions resolved = *this;
  PresetDefaults defaults;
  if (!LookupPreset(preset, &defaults)) {
    return resolved;  // Check() reports the preset.
  }
  if (resolved.width == 0) resolved.width = defaults.width;
  if (resolved.height == 0) resolved.height = defaults.height;
  if (resolved.num_views == 0) resolved.num_views = defaults.num_views;
  if (resolved.points_per_view == 0) {
    resolved.points_per_view = defaults.points_per_view;
  }
  if (resolved.layout.empty()) {
    resolved.layout = preset == "tiny" ? "tiny" : "furnished";
  }
  if (resolved.camera_path.empty()) resolved.camera_path = "walk";
  return resolved;
}

bool SceneOptions::Check() const {
  PresetDefaults defaults;
  if (!LookupPreset(preset, &defaults)) {
    LOG(ERROR) << "Unknown --preset '" << preset
               << "': use tiny, small, medium or large.";
    return false;
  }
  const bool tiny_layout = layout == "tiny";
  if (!(layout == "furnished" || layout == "corridor" || layout == "sparse" ||
        (tiny_layout && preset == "tiny"))) {
    LOG(ERROR) << "Unknown --layout '" << layout
               << "': use furnished, corridor or sparse.";
    return false;
  }
  if (!(camera_path == "walk" || camera_path == "closeup" ||
        camera_path == "inward" || camera_path == "corridor")) {
    LOG(ERROR) << "Unknown --camera_path '" << camera_path
               << "': use walk, closeup, inward or corridor.";
    return false;
  }
  if (output_path.empty()) {
    LOG(ERROR) << "--output_path is required: the folder to write the "
                  "workspace into.";
    return false;
  }
  CHECK_OPTION_GE(width, 16);
  CHECK_OPTION_GE(height, 16);
  CHECK_OPTION_LE(width, 16384);
  CHECK_OPTION_LE(height, 16384);
  CHECK_OPTION_GE(num_views, 3);  // tracks need three views
  CHECK_OPTION_LE(num_views, 1000);
  CHECK_OPTION_GE(points_per_view, 1);
  CHECK_OPTION_GE(texture_strength, 0.0);
  CHECK_OPTION_LE(texture_strength, 0.3);
  CHECK_OPTION_GE(noise_sigma, 0.0);
  CHECK_OPTION_GE(ambient, 0.0);
  CHECK_OPTION_LE(ambient, 1.0);
  CHECK_OPTION_GE(mono_blur_px, 0.0);
  CHECK_OPTION_GE(mono_gain_distortion, 0.0);
  CHECK_OPTION_LT(mono_gain_distortion, 0.5);
  CHECK_OPTION_GE(mono_scale_drift, 0.0);
  CHECK_OPTION_LT(mono_scale_drift, 0.9);
  CHECK_OPTION_GE(num_sources, 1);
  CHECK_OPTION_GT(fov_deg, 20.0);
  CHECK_OPTION_LT(fov_deg, 120.0);
  CHECK_OPTION_GE(supersample, 1);
  CHECK_OPTION_LE(supersample, 8);
  CHECK_OPTION_GE(keypoint_sigma, 0.0);
  CHECK_OPTION_GE(mono_long_side, 16);
  CHECK_OPTION_GT(gt_voxel_size, 0.0);
  return true;
}

bool ParseSceneOptions(const int argc,
                       char** argv,
                       SceneOptions* options,
                       bool* help,
                       std::string* error) {
  *help = false;
  const std::map<std::string, Setter> setters = MakeSetters(options);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      *help = true;
      return true;
    }
    if (arg.rfind("--", 0) != 0) {
      *error = "Unexpected argument '" + arg +
               "': options are given as --name value (see --help).";
      return false;
    }
    std::string name = arg.substr(2);
    std::string value;
    const size_t eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    } else if (i + 1 < argc) {
      value = argv[++i];
    } else {
      *error = "Option --" + name + " needs a value.";
      return false;
    }
    const auto setter = setters.find(name);
    if (setter == setters.end()) {
      std::ostringstream valid;
      for (const auto& [valid_name, unused] : setters) {
        valid << " --" << valid_name;
      }
      *error = "Unknown option --" + name + ". Valid options:" + valid.str();
      return false;
    }
    if (!setter->second(value)) {
      *error = "Invalid value '" + value + "' for --" + name + ".";
      return false;
    }
  }
  return true;
}

void PrintSceneOptionsUsage(std::ostream& stream) {
  stream
      << "Usage: dvp_make_scene --output_path DIR [options]\n"
         "Renders a synthetic indoor room as a COLMAP dense workspace with\n"
         "ground truth (gt/) and simulated monocular depth (mono_depth/).\n\n"
         "  --preset tiny|small|medium|large  scene size (default medium)\n"
         "                              tiny 200x150 x7, small 768x480 x8,\n"
         "                              medium 1280x800 x18, large 2560x1600 x24\n"
         "  --layout furnished|corridor|sparse  room content (default furnished)\n"
         "  --camera_path walk|closeup|inward|corridor  views (default walk)\n"
         "  --ambient A                 ambient light share (default 0.15)\n"
         "  --mono_blur_px S            mono depth edge blur (default 2)\n"
         "  --mono_gain_distortion G    mono depth wave distortion (default 0.08)\n"
         "  --mono_scale_drift D        mono depth linear scale drift (default 0)\n"
         "  --mono_drop_thin 0|1        thin objects missing in mono depth\n"
         "  --output_path DIR           workspace to write (required)\n"
         "  --seed N                    random seed (default 0)\n"
         "  --width W --height H        image size (default: preset)\n"
         "  --num_views N               number of images (default: preset)\n"
         "  --texture_strength S        RMS relative albedo modulation of\n"
         "                              walls/floor/ceiling (default 0.01)\n"
         "  --noise_sigma S             sensor noise, grey levels (default 1.5)\n"
         "  --num_sources N             patch-match.cfg __auto__ count "
         "(default 20)\n"
         "  --fov_deg F                 horizontal field of view (default 65)\n"
         "  --supersample K             K x K rays per pixel (default 2)\n"
         "  --points_per_view N         SfM point candidates per view "
         "(default: preset)\n"
         "  --keypoint_sigma S          noise on sparse observations, px "
         "(default 0)\n"
         "  --mono_long_side N          mono depth long side (default 518)\n"
         "  --gt_voxel_size M           gt/points.ply grid, metres "
         "(default 0.005)\n"
         "  --num_threads N             OpenMP threads (default: all)\n";
}

}  // namespace dvp_bench
}  // namespace colmap
