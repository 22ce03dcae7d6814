#pragma once
/// Option 2 / `hexaglide fk --actuators Z6`: the pose from six slider heights (thesis 4.2).
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/forward_kinematics.hpp"

namespace hexaglide::app {

/// The thesis' example heights (Fig. 4.2), the menu's default for option 2.
Vector6 thesis_example_actuators();

struct FkCommandOptions {
  Vector6 actuators = thesis_example_actuators();  ///< z_b1..z_b6 (mm), `--actuators`
  FkOptions solver;  ///< `--method`, `--tolerance`, `--max-iterations`, `--initial-pose`
};

/// Throws InputError when the solver's start pose has a leg that cannot reach its rail: that is
/// bad input (status 2), not a failure to converge. Shared with the batch command.
void check_initial_pose(const Robot& robot, const FkOptions& solver);

/// Prints each iteration's error and the pose found (or the JSON object of interface.md).
/// Heights outside the rails give a warning and are solved all the same. Not converging is
/// status 1 with describe(FkStatus) on `ctx.err`.
ExitStatus run_fk(const FkCommandOptions& options, Context& ctx);

}  // namespace hexaglide::app
