#pragma once
/// Option 7 / `hexaglide path (--forces F6 | --forces-file FILE) [--time T] [--dt DT]
/// [--initial-pose POSE] [--point P3]`: the world path of a platform point under forward
/// dynamics (docs/interface.md "path (option 7)").
#include <optional>

#include "commands/dynamics/fd.hpp"

namespace hexaglide::app {

struct PathOptions {
  FdOptions fd;                     ///< the simulation, as fd's (its fps and mp4 are not used)
  Vector3 point = Vector3::Zero();  ///< `--point`: the point in platform coordinates (mm)
};

/// What is wrong with `options` (find_fd_option_error of the simulation), or nothing.
std::optional<OptionError> find_path_option_error(const PathOptions& options);

/// Simulates as fd does, writes path.csv (t, px, py, pz: the point in the world, mm, one row
/// per step kept) and path.png (the path over the robot at its final pose, and its three
/// projections; not with --no-images), and reports as fd. Statuses as fd's.
ExitStatus run_path(const PathOptions& options, Context& ctx);

/// `hexaglide path`'s flags (commands/dynamics/path_cli.cpp).
Command setup_path(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
