// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The README's table of dvp_patch_match_stereo's options, made from the
// option tables as the command line is: `dvp_options_table --update
// README.md` rewrites it, and dvp_options_test fails while the README's
// table is another.
#pragma once

#include <string>

namespace colmap {

inline constexpr char kDvpOptionsBegin[] = "<!-- dvp-options:begin -->";
inline constexpr char kDvpOptionsEnd[] = "<!-- dvp-options:end -->";

// What belongs between the markers: a note on where it comes from and a
// Markdown table, one row per --DvpPatchMatchStereo.<name> option (name,
// default, range, unit, meaning), in the tables' order.
std::string DvpPatchMatchOptionsTable();

// The text between the README's markers. Throws std::invalid_argument when
// `readme` lacks them, or has them in the wrong order.
std::string MarkedOptionsTable(const std::string& readme);

// `readme` with the text between its markers replaced by `table`.
std::string ReplaceMarkedOptionsTable(const std::string& readme, const std::string& table);

}  // namespace colmap
