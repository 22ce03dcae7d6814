#pragma once
/// Option 5 / `hexaglide workspace [--orientation R3] [--step MM] [--points]`: the workspace for
/// a fixed orientation (thesis chapter 6; geometry.md "Workspace for a fixed orientation").
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide::app {

struct WorkspaceOptions {
  Vector3 orientation = Vector3::Zero();  ///< rx, ry, rz (rad)
  double step = 10.0;                     ///< grid step (mm)
  bool points = false;                    ///< also workspace_points.csv (every grid point inside)
};

/// Throws InputError (status 2) unless `step` (mm) is positive and makes a grid that fits in
/// memory (at most kMaxWorkspaceColumns columns), naming the smallest step that would.
void check_grid_step(const Robot& robot, double step);

/// Rows of workspace_points.csv at the most (about 40 bytes each): a run that would write
/// more is refused before it writes anything.
inline constexpr double kMaxWorkspacePointRows = 1e8;

/// Computes the workspace (compute_workspace), prints the orientation, step, points, volume,
/// bounds and worst conditioning (or the JSON object of interface.md), and writes
/// workspace.ply, workspace.png (unless --no-images) and with --points workspace_points.csv.
/// A step that is not positive, or so small that the grid would not fit in memory, is bad
/// input (status 2) before any work; an orientation at which nothing is reachable is status 1.
ExitStatus run_workspace(const WorkspaceOptions& options, Context& ctx);

}  // namespace hexaglide::app
