// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/exe/dvp_option_docs.h"

#include <sstream>
#include <stdexcept>
#include <utility>

#include "colmap/exe/dvp_options.h"

namespace colmap {
namespace {

// A cell's text: a pipe would end the cell.
std::string Cell(const std::string& text) {
  std::string cell;
  for (char c : text) cell += c == '|' ? std::string("\\|") : std::string(1, c);
  return cell;
}

// Where the markers' contents start and end in `readme`.
std::pair<size_t, size_t> MarkedRange(const std::string& readme) {
  const size_t begin = readme.find(kDvpOptionsBegin);
  const size_t end = readme.find(kDvpOptionsEnd);
  if (begin == std::string::npos || end == std::string::npos || end < begin) {
    throw std::invalid_argument(std::string("The README has no ") + kDvpOptionsBegin + " ... " +
                                kDvpOptionsEnd + " block for the options table.");
  }
  return {begin + std::string(kDvpOptionsBegin).size(), end};
}

}  // namespace

std::string DvpPatchMatchOptionsTable() {
  const mvs::dvp::DvpPatchMatchOptions defaults;
  const std::string shared = std::string("--") + kDvpSharedSection + ".";
  const std::string own = std::string("--") + kDvpPatchMatchSection + ".";
  std::ostringstream table;
  table << "\n<!-- Made from the option tables (src/colmap/mvs/dvp/*/*.inc): edit those, then run "
           "build/bin/dvp_options_table --update README.md -->\n\n"
        << "| option | default | range | unit | meaning |\n|---|---|---|---|---|\n";
  mvs::dvp::VisitDvpPatchMatchOptions([&](const auto& spec, auto field) {
    std::string value = mvs::dvp::ValueText(field(defaults));
    std::string help = spec.help;
    if (spec.shared) {
      help = "both commands: `" + shared + spec.name + "` (this one alone: `" + own + spec.name +
             "`). " + help;
    }
    table << "| `" << spec.name << "` | " << Cell(value.empty() ? "empty" : value) << " | "
          << Cell(mvs::dvp::RangeText(spec)) << " | " << spec.unit << " | " << Cell(help)
          << " |\n";
  });
  table << "\n";
  return table.str();
}

std::string MarkedOptionsTable(const std::string& readme) {
  const auto [begin, end] = MarkedRange(readme);
  return readme.substr(begin, end - begin);
}

std::string ReplaceMarkedOptionsTable(const std::string& readme, const std::string& table) {
  const auto [begin, end] = MarkedRange(readme);
  return readme.substr(0, begin) + table + readme.substr(end);
}

}  // namespace colmap
