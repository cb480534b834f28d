// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The side-by-side sheet: one column per method (after a reference column),
// two rows per view.
//   With GT:    [GT depth | A depth | B depth ...]
//               [textureless mask | A error | B error ...]
//   Real scene: [input image | A depth | B depth ...]
// Depth tiles share the colour range of the GT (or the view's sparse
// points), so columns compare directly. Tiles are tile_width wide.
#pragma once

#include <string>
#include <vector>

namespace colmap {
namespace dvp_eval {

struct ComposeMethod {
  std::string label;
  std::string workspace;
  // Empty: ComposeOptions::input_type.
  std::string input_type;
};

struct ComposeOptions {
  std::string scene_path;
  // In column order.
  std::vector<ComposeMethod> methods;
  // Empty: the first, middle and last view.
  std::vector<std::string> views;
  std::string input_type = "geometric";
  std::string mode = "auto";
  std::string output_path;
  int tile_width = 320;
  double error_max = 0.05;

  void Check() const;
};

// Writes the sheet to options.output_path; returns the views it shows.
std::vector<std::string> ComposeSideBySide(const ComposeOptions& options);

}  // namespace dvp_eval
}  // namespace colmap
