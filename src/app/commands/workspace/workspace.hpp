#pragma once
/// Option 5 / `hexaglide workspace [--orientation R3] [--step MM] [--points]`: the workspace for
/// a fixed orientation (thesis chapter 6; docs/model.md "Workspace for a fixed orientation").
#include <optional>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/model/robot.hpp"
#include "input/value_checks.hpp"

namespace hexaglide::app {

/// The coarsest grid step (mm) of the workspace and the singularity scan: about the base's
/// radius, a grid of a few columns.
inline constexpr double kMaxWorkspaceStep = 1000.0;

struct WorkspaceOptions {
  Vector3 orientation = Vector3::Zero();  ///< `--orientation`: rx, ry, rz (rad)
  double step = 10.0;                     ///< `--step`: grid step (mm), at most kMaxWorkspaceStep
  bool points = false;                    ///< `--points`: also workspace_points.csv (every grid point inside)
};

/// What is wrong with `options` (the step), or nothing.
std::optional<OptionError> find_workspace_option_error(const WorkspaceOptions& options);

/// Throws InputError (status 2) unless a grid of `step` (mm, positive) fits in memory (at most
/// kMaxWorkspaceColumns columns on this robot), naming the smallest step that would.
void check_grid_step(const Robot& robot, double step);

/// Rows of workspace_points.csv at the most (about 40 bytes each): a run that would write
/// more is refused before it writes anything.
inline constexpr double kMaxWorkspacePointRows = 1e8;

/// Computes the workspace (compute_workspace), prints the orientation, step, points, volume,
/// bounds and worst conditioning (or the JSON object of docs/interface.md), and writes
/// workspace.ply, workspace.png (unless --no-images) and with --points workspace_points.csv.
/// A step that is not positive, or so small that the grid would not fit in memory, is bad
/// input (status 2) before any work; an orientation at which nothing is reachable is status 1.
ExitStatus run_workspace(const WorkspaceOptions& options, Context& ctx);

/// `hexaglide workspace`'s flags (commands/workspace/workspace_cli.cpp).
Command setup_workspace(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
