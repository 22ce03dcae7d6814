#pragma once
/// Option 8 / `hexaglide id [--trajectory FILE]`: inverse dynamics (docs/interface.md "id (option 8)"):
/// the actuator forces a pose trajectory needs, and what sizing the actuators needs.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "input/timed_rows.hpp"

namespace hexaglide::app {

/// The sample pose trajectory shipped in assets/ (a circle, at rest at both ends at the
/// reference pose), found beside the program (assets_directory): option 8's default.
std::string sample_trajectory();

/// Most poses `id` reads (all are kept in memory, about 400 bytes each with their derivatives).
inline constexpr std::size_t kMaxTrajectorySamples = 1'000'000;

/// A pose trajectory's motion and the actuator loads it takes, as `id` computes them.
struct IdLoads {
  std::vector<Vector6> twist, acceleration;
  std::vector<ActuatorLoads> loads;
  /// Empty, or why there are no loads: a pose outside the workspace or at a direct
  /// singularity ("FILE:LINE: ..."; `unreachable`), or a sample with no forces.
  std::string failure;
  bool unreachable = false;
};

/// Checks every pose of `trajectory` (read from `file`, named in the messages) with check_pose
/// (reject_singular), differentiates it (second order, the angular velocity from the
/// rotations) and solves Jinv^T tau = sigma at every sample. Throws InputError where the forces
/// are not finite (times too close together for the motion).
IdLoads id_loads(const Robot& robot, const PoseTrajectory& trajectory, const std::filesystem::path& file);

/// Reads the trajectory file as `id` does (at least 3 rows, at most kMaxTrajectorySamples).
PoseTrajectory read_id_trajectory(const std::filesystem::path& file);

struct IdOptions {
  std::filesystem::path trajectory;  ///< `--trajectory`; empty: sample_trajectory()
};

/// Reads the trajectory (t,x,y,z,rx,ry,rz first; at least 3 rows, t strictly increasing, any
/// spacing: bad input is status 2 naming the line), checks every pose with check_pose
/// (reject_singular: one outside is status 1 naming its line and why, nothing written),
/// differentiates it (second order, the angular velocity from the rotations), solves
/// Jinv^T tau = sigma at every sample, writes id_forces.csv (t,f1,...,f6: what fd --forces-file
/// reads) and id_forces.png, and reports per actuator the peak |force| and when, the RMS force,
/// the peak slider speed and the peak mechanical power.
ExitStatus run_id(const IdOptions& options, Context& ctx);

/// `hexaglide id`'s flags (commands/dynamics/id_cli.cpp).
Command setup_id(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
