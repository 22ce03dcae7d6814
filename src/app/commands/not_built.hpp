#pragma once
/// The entries that are not built yet: their options (so that their flags are checked now and
/// the menu and the CLI already agree on them) and run functions that say so honestly.
/// Building one: move its struct into its own command_x.hpp, implement run_x there, delete it
/// here; cli.cpp and menu.cpp already call run_x.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/pose.hpp"
#include "input/assets.hpp"

namespace hexaglide::app {

/// Prints "Option N (name) is not built yet." on `ctx.err` and returns status 1: no result was
/// produced, but the input was fine (2 would blame the user, 0 would claim a result).
ExitStatus report_not_built(int option, std::string_view name, Context& ctx);

/// Option 5 / `workspace [--orientation R3] [--step MM]`.
struct WorkspaceOptions {
  Vector3 orientation = Vector3::Zero();
  double step = 10.0;
};
ExitStatus run_workspace(const WorkspaceOptions& options, Context& ctx);

/// Option 6 / `fd (--forces F6 | --forces-file FILE) [--time T] [--dt DT] [--initial-pose POSE]`.
struct FdOptions {
  std::string forces;  ///< six expressions in t (checked by ForceProfile::parse); empty with a file
  std::filesystem::path forces_file;
  double time = 1.0;
  double dt = 0.001;
  Pose initial_pose = reference_pose();
};
ExitStatus run_fd(const FdOptions& options, Context& ctx);

/// Option 7 / `path` (as fd) `[--point P3]`.
struct PathOptions {
  FdOptions fd;
  Vector3 point = Vector3::Zero();
};
ExitStatus run_path(const PathOptions& options, Context& ctx);

/// The sample pose trajectory shipped in assets/: option 8's default.
inline const std::string kSampleTrajectory = (assets_directory() / "trajectories/circle.csv").string();

/// Option 8 / `id [--trajectory FILE]`.
struct IdOptions {
  std::filesystem::path trajectory;  ///< empty: the sample trajectory in assets/
};
ExitStatus run_id(const IdOptions& options, Context& ctx);

}  // namespace hexaglide::app
