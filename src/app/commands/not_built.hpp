#pragma once
/// The entries that are not built yet: their options (so that their flags are checked now and
/// the menu and the CLI already agree on them) and run functions that say so honestly.
/// Building one: move its struct into its own command_x.hpp, implement run_x there, delete it
/// here; cli.cpp and menu.cpp already call run_x.
#include <string_view>

#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/pose.hpp"

namespace hexaglide::app {

/// Prints "Option N (name) is not built yet." on `ctx.err` and returns status 1: no result was
/// produced, but the input was fine (2 would blame the user, 0 would claim a result).
ExitStatus report_not_built(int option, std::string_view name, Context& ctx);

/// Option 5 / `workspace [--orientation R3] [--step MM]`.
struct WorkspaceOptions {
  Vector3 orientation = Vector3::Zero();
  double step = 10.0;
};
ExitStatus run_workspace(const WorkspaceOptions& options, Context& ctx);

}  // namespace hexaglide::app
