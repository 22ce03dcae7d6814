#pragma once
/// The flags of `fd` that `path` shares (commands/dynamics/fd_cli.cpp, path_cli.cpp).
#include <string>

#include "commands/dynamics/fd.hpp"
#include "commands/flags.hpp"

namespace hexaglide::app {

struct FdFlags {
  TextFlag forces, time, dt, initial_pose;
  std::string forces_file;
};

/// Adds --forces, --forces-file, --time, --dt and --initial-pose to `sub`.
void add_fd_flags(CLI::App* sub, FdFlags& flags);

/// The simulation's options from the flags (their values parsed, not yet checked).
FdOptions fd_options(const FdFlags& flags);

}  // namespace hexaglide::app
