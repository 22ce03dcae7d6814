#pragma once
/// `hexaglide check --trajectory FILE [--retime]`: will a motion run on the robot? Every limit
/// of the robot file at every row and every millisecond between (docs/interface.md
/// "Subcommands", docs/model.md "Feasibility of a trajectory"), and with --retime the
/// fastest motion along the same path within the speed, acceleration and force limits.
#include <filesystem>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"

namespace hexaglide::app {

struct CheckOptions {
  std::filesystem::path trajectory;  ///< a pose trajectory CSV (t,x,y,z,rx,ry,rz first)
  bool retime = false;
};

/// Prints the verdict, the first violation and each limit's worst use; writes check.csv and
/// check.png (and retimed.csv, check_retime.png with --retime). A verdict either way is status
/// 0; a malformed file is InputError (status 2) and leaves no file. Without --retime the file
/// streams in constant memory.
ExitStatus run_check(const CheckOptions& options, Context& ctx);

/// `hexaglide check`'s flags (commands/feasibility/check_cli.cpp).
Command setup_check(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
