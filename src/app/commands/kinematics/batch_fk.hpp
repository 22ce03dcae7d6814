#pragma once
/// `hexaglide fk --actuators-file FILE`: poses for a log of slider heights, streamed
/// (docs/interface.md "Subcommands", "Files").
#include <filesystem>
#include <optional>

#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "input/value_checks.hpp"

namespace hexaglide::app {

struct FkBatchOptions {
  std::filesystem::path actuators_file;  ///< CSV starting with t,z1,...,z6 (s, mm)
  FkOptions solver;  ///< the first solve starts at solver.initial_pose, every later one at the previous solution
};

/// What is wrong with `options` (find_fk_solver_error, fk.hpp), or nothing.
std::optional<OptionError> find_fk_batch_option_error(const FkBatchOptions& options);

/// Writes `fk_poses.csv` (t,x,y,z,rx,ry,rz,iterations,error), each sample warm-started from the
/// last converged solution so that it follows the robot's assembly mode. A sample that does
/// not converge is reported with its line on `ctx.err` and written with its error; the run
/// goes on and ends with status 1. Constant memory, no allocation per line.
ExitStatus run_fk_batch(const FkBatchOptions& options, Context& ctx);

}  // namespace hexaglide::app
