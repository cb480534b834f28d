// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// dvp_score_priors: scores the label maps of a workspace against the
// benchmark's ground-truth planar segments.
//
//   dvp_score_priors --workspace_path SCENE [--gt_path SCENE/gt/segments]
//                    [--textureless_path SCENE/gt/textureless]
//                    [--tolerance 2] [--no_surface_id 0]
//                    [--output_path scores.csv]
//
// Scores every <gt_path>/<image_name>.bin that has a label map in
// <workspace>/stereo/dvp_priors/, prints one line per image and the mean,
// and with --output_path writes the same as CSV. GT pixels with a negative
// id or --no_surface_id (the generator's 0) are not scored. Where the
// textureless mask <textureless_path>/<image_name>.png exists (255 =
// textureless), textureless_coverage is reported, else -1. Exit status 1 when no
// image could be scored.
#include "colmap/mvs/dvp/priors/prior_io.h"
#include "benchmark/prior_scoring/prior_scoring.h"
#include "colmap/mvs/dvp/util/atomic_file.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using colmap::mvs::dvp::PriorScore;

int Usage() {
  std::cerr << "Usage: dvp_score_priors --workspace_path SCENE "
               "[--gt_path DIR] [--textureless_path DIR] [--tolerance PX] "
               "[--no_surface_id ID] "
               "[--output_path FILE.csv]\n";
  return EXIT_FAILURE;
}

std::string Row(const std::string& name, const PriorScore& s) {
  char line[512];
  std::snprintf(line, sizeof(line),
                "%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%d",
                name.c_str(), s.coverage, s.textureless_coverage, s.purity,
                s.completeness, s.boundary_precision, s.boundary_recall,
                s.pair_leak, s.pair_connect, s.num_areas, s.num_segments);
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  std::string workspace_path, gt_path, textureless_path, output_path;
  int tolerance = 2;
  int no_surface_id = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      Usage();
      return EXIT_SUCCESS;
    }
    if (i + 1 >= argc) return Usage();
    const std::string value = argv[++i];
    if (arg == "--workspace_path") {
      workspace_path = value;
    } else if (arg == "--gt_path") {
      gt_path = value;
    } else if (arg == "--textureless_path") {
      textureless_path = value;
    } else if (arg == "--tolerance") {
      tolerance = std::atoi(value.c_str());
    } else if (arg == "--no_surface_id") {
      no_surface_id = std::atoi(value.c_str());
    } else if (arg == "--output_path") {
      output_path = value;
    } else {
      std::cerr << "Unknown option " << arg << "\n";
      return Usage();
    }
  }
  if (workspace_path.empty() || tolerance < 0) return Usage();
  if (gt_path.empty()) {
    gt_path = (fs::path(workspace_path) / "gt" / "segments").string();
  }
  if (textureless_path.empty()) {
    textureless_path =
        (fs::path(workspace_path) / "gt" / "textureless").string();
  }
  if (!fs::is_directory(gt_path)) {
    std::cerr << "GT segment folder " << gt_path
              << " does not exist; pass --gt_path.\n";
    return EXIT_FAILURE;
  }
  const std::string priors_dir =
      colmap::mvs::dvp::PriorsDirectory(workspace_path);

  std::vector<std::string> rows;
  const std::string header =
      "image,coverage,textureless_coverage,purity,completeness,"
      "boundary_precision,"
      "boundary_recall,pair_leak,pair_connect,num_areas,num_segments";
  PriorScore mean;
  int count = 0;
  double textureless_sum = 0;
  int textureless_count = 0;
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(gt_path)) {
    if (entry.is_regular_file() && entry.path().extension() == ".bin") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  std::cout << header << "\n";
  for (const fs::path& file : files) {
    std::string name = fs::relative(file, gt_path).string();
    name = name.substr(0, name.size() - 4);  // drop ".bin"
    const std::string labels_path =
        colmap::mvs::dvp::LabelMapPath(priors_dir, name);
    if (!fs::is_regular_file(labels_path)) {
      std::cerr << "No label map " << labels_path << ", skipping " << name
                << "\n";
      continue;
    }
    try {
      const std::string mask_path =
          (fs::path(textureless_path) / (name + ".png")).string();
      colmap::mvs::dvp::Grid<uint8_t> mask;
      if (fs::is_regular_file(mask_path)) {
        mask = colmap::mvs::dvp::ReadGrayPng(mask_path);
      }
      const PriorScore s = colmap::mvs::dvp::ScoreLabels(
          colmap::mvs::dvp::ReadLabelMap(labels_path),
          colmap::mvs::dvp::ReadSegmentMap(file.string(), no_surface_id),
          tolerance, mask.Empty() ? nullptr : &mask);
      rows.push_back(Row(name, s));
      std::cout << rows.back() << "\n";
      mean.coverage += s.coverage;
      if (s.textureless_coverage >= 0) {
        textureless_sum += s.textureless_coverage;
        ++textureless_count;
      }
      mean.purity += s.purity;
      mean.completeness += s.completeness;
      mean.boundary_precision += s.boundary_precision;
      mean.boundary_recall += s.boundary_recall;
      mean.pair_leak += s.pair_leak;
      mean.pair_connect += s.pair_connect;
      mean.num_areas += s.num_areas;
      mean.num_segments += s.num_segments;
      ++count;
    } catch (const std::exception& error) {
      std::cerr << "Cannot score " << name << ": " << error.what() << "\n";
    }
  }
  if (count == 0) {
    std::cerr << "No image could be scored (label maps in " << priors_dir
              << ", GT in " << gt_path << ").\n";
    return EXIT_FAILURE;
  }
  const double n = count;
  mean.coverage /= n;
  mean.textureless_coverage =
      textureless_count > 0 ? textureless_sum / textureless_count : -1.0;
  mean.purity /= n;
  mean.completeness /= n;
  mean.boundary_precision /= n;
  mean.boundary_recall /= n;
  mean.pair_leak /= n;
  mean.pair_connect /= n;
  mean.num_areas = static_cast<int>(mean.num_areas / n + 0.5);
  mean.num_segments = static_cast<int>(mean.num_segments / n + 0.5);
  rows.push_back(Row("MEAN", mean));
  std::cout << rows.back() << "\n";
  if (!output_path.empty()) {
    std::string text = header + "\n";
    for (const std::string& row : rows) text += row + "\n";
    colmap::mvs::dvp::WriteFileAtomically(output_path, text);
  }
  return EXIT_SUCCESS;
}
