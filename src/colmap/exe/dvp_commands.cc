#include "colmap/exe/dvp_commands.h"

namespace colmap {

void AddDvpCommands(
    std::vector<std::pair<std::string, DvpCommandFunc>>* commands) {
  // Each command is added here once it is complete; see README.md.
  (void)commands;
}

}  // namespace colmap
