// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/problem_config.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <stdexcept>
#include <utility>

#include "colmap/math/math.h"
#include "colmap/mvs/dvp/util/image_name.h"
#include "colmap/util/logging.h"
#include "colmap/util/string.h"

namespace colmap {
namespace mvs {
namespace dvp {

namespace {

std::string Where(const std::string& path, int line) {
  return path + ":" + std::to_string(line) + ": ";
}

int ImageIdx(const StereoModel& model, const std::string& name, const std::string& path,
             int line) {
  // Before the lookup, which would only say that the model lacks the name
  // (the sparse readers refuse such names in the model itself).
  const std::string unsafe = UnsafeImageNameReason(name);
  if (!unsafe.empty()) {
    throw std::runtime_error(Where(path, line) + UnsafeImageNameMessage(name, unsafe));
  }
  const int idx = model.FindImage(name);
  if (idx >= 0) return idx;
  throw std::runtime_error(Where(path, line) + "image '" + name +
                           "' is not in the sparse model (sparse/images.*).");
}

// Explicit sources: the reference itself and repeated names are dropped
// with a warning (a view matched against itself would win every cost).
std::vector<int> ExplicitSources(const StereoModel& model, const std::vector<std::string>& names,
                                 int ref_image_idx, const std::string& path, int line) {
  std::vector<int> sources;
  for (const std::string& name : names) {
    const int idx = ImageIdx(model, name, path, line);
    if (idx == ref_image_idx) {
      LOG(WARNING) << Where(path, line) << name
                   << " is listed as a source of itself; ignoring that entry.";
    } else if (std::find(sources.begin(), sources.end(), idx) != sources.end()) {
      LOG(WARNING) << Where(path, line) << "source " << name << " is listed twice; using it once.";
    } else {
      sources.push_back(idx);
    }
  }
  return sources;
}

// `__auto__, N`: the N images that share most points with the reference
// among those seen at min_angle or more.
std::vector<int> AutoSources(const StereoModel& model, int ref_image_idx,
                             const std::string& max_num_item, float min_angle,
                             const std::string& path, int line) {
  size_t max_num = 0;
  try {
    max_num = std::stoul(max_num_item);
  } catch (const std::exception&) {
    throw std::runtime_error(Where(path, line) + "expected `__auto__, N` with a number N.");
  }
  std::vector<std::pair<int, int>> candidates;
  for (const ImageOverlap& overlap : model.Overlaps(ref_image_idx)) {
    if (overlap.triangulation_angle >= min_angle) {
      candidates.emplace_back(overlap.image_idx, overlap.num_shared_points);
    }
  }
  return MostSharedFirst(std::move(candidates), max_num);
}

// The sources of a source line: `__all__`, `__auto__, N` or image names.
std::vector<int> SourcesOf(const StereoModel& model, const std::string& source_line,
                           int ref_image_idx, float min_angle, const std::string& path,
                           int line) {
  const std::vector<std::string> items = CSVToVector<std::string>(source_line);
  if (items.size() == 1 && items[0] == "__all__") {
    std::vector<int> sources;
    for (size_t i = 0; i < model.NumImages(); ++i) {
      if (static_cast<int>(i) != ref_image_idx) sources.push_back(i);
    }
    return sources;
  }
  if (items.size() == 2 && items[0] == "__auto__") {
    return AutoSources(model, ref_image_idx, items[1], min_angle, path, line);
  }
  return ExplicitSources(model, items, ref_image_idx, path, line);
}

}  // namespace

std::vector<int> MostSharedFirst(std::vector<std::pair<int, int>> candidates, size_t max_num) {
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  std::vector<int> sources;
  for (size_t i = 0; i < std::min(max_num, candidates.size()); ++i) {
    sources.push_back(candidates[i].first);
  }
  return sources;
}

std::vector<StereoProblem> ReadStereoProblems(const StereoModel& model, const std::string& config_path,
                                              double min_triangulation_angle_deg) {
  std::ifstream file(config_path);
  if (!file) {
    throw std::runtime_error("Cannot read " + config_path +
                             "; a workspace from colmap image_undistorter has one.");
  }
  const float min_angle = static_cast<float>(DegToRad(min_triangulation_angle_deg));

  std::vector<StereoProblem> problems;
  std::map<int, int> ref_lines;  // reference image -> its line
  std::string line, ref_name;
  int line_number = 0, ref_line = 0;
  while (std::getline(file, line)) {
    ++line_number;
    StringTrim(&line);
    if (line.empty() || line[0] == '#') continue;
    if (ref_name.empty()) {
      ref_name = line;
      ref_line = line_number;
      continue;
    }
    StereoProblem problem;
    problem.ref_image_idx = ImageIdx(model, ref_name, config_path, ref_line);
    problem.src_image_idxs =
        SourcesOf(model, line, problem.ref_image_idx, min_angle, config_path, line_number);
    ref_name.clear();
    const auto first = ref_lines.emplace(problem.ref_image_idx, ref_line);
    if (!first.second) {
      LOG(WARNING) << Where(config_path, ref_line) << "reference "
                   << model.ImageName(problem.ref_image_idx) << " was listed at line "
                   << first.first->second << " already; ignoring this entry (each problem is "
                   << "computed once, as first listed).";
      continue;
    }
    problems.push_back(std::move(problem));
  }
  if (!ref_name.empty()) {
    throw std::runtime_error(Where(config_path, ref_line) + "reference image '" + ref_name +
                             "' has no line of source images after it.");
  }
  return problems;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
