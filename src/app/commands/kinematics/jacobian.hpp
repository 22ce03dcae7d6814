#pragma once
/// Option 4 / `hexaglide jacobian [--pose POSE]`: the Jacobian at a pose (thesis chapter 5).
#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/kinematics/pose.hpp"

namespace hexaglide::app {

struct JacobianOptions {
  Pose pose = reference_pose();  ///< `--pose`, or the menu's pose prompts
};

/// Prints `Jac =` and the matrix (4 decimals), det(Phi_q) and the condition number, or the JSON
/// object of docs/interface.md "JSON keys". An unreachable pose (an IK fault, or a horizontal bar
/// where Jac is undefined) is status 1 with the legs and the reason on `ctx.err`.
ExitStatus run_jacobian(const JacobianOptions& options, Context& ctx);

/// `hexaglide jacobian`'s flags (commands/kinematics/jacobian_cli.cpp).
Command setup_jacobian(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
