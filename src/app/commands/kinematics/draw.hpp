#pragma once
/// Option 1 / `hexaglide draw [--pose POSE]`: the slider heights of a pose (inverse kinematics,
/// thesis eq. 4.4) and the robot drawn there (thesis Figs. 3.6 and 3.7).
#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/kinematics/pose.hpp"

namespace hexaglide::app {

struct DrawOptions {
  Pose pose = reference_pose();  ///< `--pose`
};

/// Prints the six slider heights (4 decimals) and writes draw_3d.png (perspective view) and
/// draw_top.png (plan view), unless --no-images; with --json the object {pose, actuators,
/// files}. An unreachable pose is status 1 with the legs and the reason, and no picture.
ExitStatus run_draw(const DrawOptions& options, Context& ctx);

/// `hexaglide draw`'s flags (commands/kinematics/draw_cli.cpp).
Command setup_draw(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
