#pragma once
/// Option 2 / `hexaglide fk --actuators Z6`: the pose from six slider heights (thesis 4.2).
#include <optional>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "input/value_checks.hpp"

namespace hexaglide::app {

/// The largest tolerance (mm) and iteration limit the command line takes (the error history is
/// reserved up front, iterations + 1 values).
inline constexpr double kMaxFkTolerance = 1e3;
inline constexpr int kMaxFkIterations = 100000;

/// What is wrong with the solver's options for the commands: a tolerance outside
/// (0, kMaxFkTolerance], an iteration limit outside [1, kMaxFkIterations]. Shared by `fk
/// --actuators` and `fk --actuators-file`.
std::optional<OptionError> find_fk_solver_error(const FkOptions& solver);

struct FkCommandOptions {
  SliderHeights actuators = thesis_example_heights();  ///< z_b1..z_b6 (mm), `--actuators`
  FkOptions solver;  ///< `--method`, `--tolerance`, `--max-iterations`, `--initial-pose`
  /// `--compare`: also run the other method and draw its curve in fk_error.png (the report and
  /// the JSON stay those of `solver.method`). The menu always compares.
  bool compare = false;
};

/// What is wrong with `options` (find_fk_solver_error), or nothing.
std::optional<OptionError> find_fk_option_error(const FkCommandOptions& options);

/// Throws InputError when the solver's start pose has a leg that cannot reach its rail: that is
/// bad input (status 2), not a failure to converge. Shared with the batch command.
void check_initial_pose(const Robot& robot, const FkOptions& solver);

/// Prints each iteration's error and the pose found (or the JSON object of docs/interface.md), and
/// writes fk_error.png (error against iteration, log scale; also when not converged, to show
/// why) and fk_3d.png (the robot at the solution; only when converged), unless --no-images.
/// Heights outside the rails give a warning and are solved all the same. Not converging is
/// status 1 with describe(FkStatus) on `ctx.err`. Bad options: OptionInputError.
ExitStatus run_fk(const FkCommandOptions& options, Context& ctx);

/// `hexaglide fk`'s flags, of `--actuators` and of `--actuators-file` (batch_fk.hpp)
/// (commands/kinematics/fk_cli.cpp).
Command setup_fk(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
