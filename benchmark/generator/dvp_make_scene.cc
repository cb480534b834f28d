// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// dvp_make_scene: renders a synthetic indoor benchmark scene as a COLMAP
// dense workspace with ground truth. See --help.
#include "benchmark/generator/scene_generator.h"
#include "benchmark/generator/scene_options.h"
#include "colmap/util/logging.h"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  colmap::InitializeGlog(argv);
  FLAGS_logtostderr = true;
  colmap::dvp_bench::SceneOptions options;
  bool help = false;
  std::string error;
  if (!colmap::dvp_bench::ParseSceneOptions(argc, argv, &options, &help,
                                            &error)) {
    std::cerr << "dvp_make_scene: " << error << "\n";
    return 2;
  }
  if (help) {
    colmap::dvp_bench::PrintSceneOptionsUsage(std::cout);
    return 0;
  }
  try {
    colmap::dvp_bench::GenerateScene(options);
  } catch (const std::exception& e) {
    std::cerr << "dvp_make_scene: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
