#pragma once
/// Option 6 / `hexaglide fd (--forces F6 | --forces-file FILE) [--time T] [--dt DT]
/// [--initial-pose POSE] [--fps F] [--mp4]`: forward dynamics (docs/interface.md "fd (option 6)"), and the
/// simulation `path` (option 7) shares.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/dynamics/forward_dynamics.hpp"
#include "input/value_checks.hpp"
#include "input/values.hpp"
#include "output/frame_sequence.hpp"

namespace hexaglide::app {

/// Most steps a simulation may take (`--time` / `--dt`): 1000 s at 1 ms, about 300 MB of
/// fd_trajectory.csv and a few seconds of computing.
inline constexpr long long kMaxSteps = 1'000'000;

/// The simulated time of force expressions without `--time` (s).
inline constexpr double kDefaultSimulationTime = 1.0;
/// The longest simulated time `--time` takes (s); kMaxSteps bounds a run too.
inline constexpr double kMaxSimulationTime = 1e6;

struct FdOptions {
  std::string forces;                 ///< `--forces`: six expressions in t (ForceProfile::parse); empty with a file
  std::filesystem::path forces_file;  ///< `--forces-file`: CSV t,f1,...,f6
  /// `--time` (s), at most kMaxSimulationTime. Nothing: kDefaultSimulationTime with
  /// expressions, the whole file with --forces-file.
  std::optional<double> time;
  double dt = 0.001;                     ///< `--dt` (s), at most the time
  Pose initial_pose = reference_pose();  ///< `--initial-pose`: where it starts, at rest
  double fps = 30.0;                     ///< `--fps`: frames per second of simulated time, at most kMaxFramesPerSecond
  bool mp4 = false;                      ///< `--mp4`: encode fd.mp4 with ffmpeg from PATH
  bool no_png = false;                   ///< `--no-png` (with `mp4`): fd.mp4 only, no frames
  /// Render the frames fd_frames/: set by `--fps` or `--mp4`, and by option 6 of the menu, whose
  /// animation they are (docs/interface.md "fd (option 6)"); else fd_trajectory.csv only.
  bool frames = false;
};

/// What is wrong with `options`: no forces, expressions that do not parse, a time, time step
/// or frame rate out of range (a forces file is read, and its times checked, by
/// set_up_simulation); or nothing.
std::optional<OptionError> find_fd_option_error(const FdOptions& options);

/// fd_frames/frame_0001.png ... and fd.mp4.
inline const FrameSequenceNames kFdFrames{"fd_frames", "fd.mp4"};

/// A simulation of options 6 and 7, set up and checked before it runs.
struct Simulation {
  std::unique_ptr<ActuatorForceProfile> profile;
  const ForceProfile* expressions = nullptr;  ///< the profile when it is --forces (it names a fault)
  ForwardDynamicsOptions options;
  std::string forces_text;  ///< how the forces are named in reports: the expressions or the file
};

/// Reads the forces (the file, and the time it covers), checks the number of steps and sets the
/// simulation up. Precondition: find_fd_option_error(options) found nothing. Throws
/// InputError naming the flag or the file.
Simulation set_up_simulation(const FdOptions& options);

/// Whether options.initial_pose is in the workspace (as the simulation judges it: a direct
/// singularity counts as outside); when not, says why on ctx.err. Called before any file is
/// opened, so that such a run (status 1) leaves nothing behind.
bool initial_pose_inside(const Simulation& sim, const FdOptions& options, Context& ctx);

/// Runs `sim` from rest at options.initial_pose (which must be inside), calling `on_sample` for
/// every state kept, and returns the summary. A force that is not finite is bad input:
/// InputError with its t (nothing written, since the callers commit their files after the run).
ForwardDynamicsSummary run_simulation(Simulation& sim, const FdOptions& options, Context& ctx,
                                      const std::function<void(const DynamicsSample&)>& on_sample);

/// The report lines shared by fd and path: the run, the final pose, whether and when it left
/// the workspace and why, the peak speeds.
void report_simulation(const Simulation& sim, const FdOptions& options, const ForwardDynamicsSummary& summary,
                       Context& ctx);

/// The JSON keys shared by fd and path (docs/interface.md): samples, final_pose, left_workspace,
/// exit_time; `files` is added by the caller.
nlohmann::json simulation_json(const ForwardDynamicsSummary& summary);

/// Simulates, streams fd_trajectory.csv (t, pose, twist, slider heights: one row per step kept),
/// renders fd_frames/ at options.fps frames per second of simulated time (not with
/// --no-images) and with `mp4` fd.mp4, and reports. Status 0 also when the platform left the
/// workspace (a result); 1 for an initial pose outside; 2 for bad input (bad options:
/// OptionInputError); 3 when ffmpeg fails.
ExitStatus run_fd(const FdOptions& options, Context& ctx);

/// `hexaglide fd`'s flags (commands/dynamics/fd_cli.cpp).
Command setup_fd(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
