#pragma once
/// Option 8 / `hexaglide id [--trajectory FILE]`: inverse dynamics (docs/interface.md "id (option 8)"):
/// the actuator forces a pose trajectory needs, and what sizing the actuators needs.
#include <cstddef>
#include <filesystem>
#include <string>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"

namespace hexaglide::app {

/// The sample pose trajectory shipped in assets/ (a circle, at rest at both ends at the
/// reference pose), found beside the program (assets_directory): option 8's default.
std::string sample_trajectory();

/// Most poses `id` reads (all are kept in memory, about 400 bytes each with their derivatives).
inline constexpr std::size_t kMaxTrajectorySamples = 1'000'000;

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
