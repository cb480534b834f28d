// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// dvp_options_table: prints the README's table of dvp_patch_match_stereo's
// options, made from the option tables; with --update README.md, rewrites
// the README's table in place (between its dvp-options markers).
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include "colmap/exe/dvp_option_docs.h"
#include "colmap/mvs/dvp/util/atomic_file.h"

int main(int argc, char** argv) {
  if (argc == 1) {
    std::cout << colmap::DvpPatchMatchOptionsTable();
    return EXIT_SUCCESS;
  }
  if (argc != 3 || std::strcmp(argv[1], "--update") != 0) {
    std::cerr << "Usage: dvp_options_table [--update README.md]\n";
    return EXIT_FAILURE;
  }
  try {
    std::ifstream in(argv[2], std::ios::binary);
    if (!in) throw std::runtime_error(std::string("Cannot read ") + argv[2] + ".");
    const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    colmap::mvs::dvp::WriteFileAtomically(
        argv[2], colmap::ReplaceMarkedOptionsTable(readme, colmap::DvpPatchMatchOptionsTable()));
  } catch (const std::exception& error) {
    std::cerr << error.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
