// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// colmap-dvp's command-line entry points, registered into COLMAP's `colmap`
// executable by patches/0002-register-dvp-commands.patch.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace colmap {

using DvpCommandFunc = std::function<int(int, char**)>;

// Appends colmap-dvp's commands to COLMAP's command table.
void AddDvpCommands(
    std::vector<std::pair<std::string, DvpCommandFunc>>* commands);

}  // namespace colmap
