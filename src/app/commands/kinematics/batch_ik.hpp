#pragma once
/// `hexaglide ik --trajectory FILE`: slider heights for a pose trajectory, streamed
/// (docs/interface.md "Subcommands", "Files").
#include <filesystem>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"

namespace hexaglide::app {

struct IkBatchOptions {
  std::filesystem::path trajectory;  ///< CSV starting with t,x,y,z,rx,ry,rz (s, mm, rad)
};

/// Writes `ik_actuators.csv` (t,z1,...,z6) in the output directory, in constant memory. Stops
/// with status 1 at the first unreachable pose, naming its line and legs, and leaves no file.
/// A malformed CSV is InputError `FILE:LINE: message` (status 2), also leaving no file.
ExitStatus run_ik_batch(const IkBatchOptions& options, Context& ctx);

/// `hexaglide ik`'s flags (commands/kinematics/ik_cli.cpp).
Command setup_ik(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
