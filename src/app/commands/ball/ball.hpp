#pragma once
/// `hexaglide ball` (docs/interface.md "Subcommands"): a ball on the platform, balanced by the
/// reference controller (or on a platform that follows a pose trajectory or stays still);
/// writes ball.csv, ball.png, ball_frames/ and ball.mp4, and prints the figures of the run.
#include <filesystem>
#include <optional>
#include <string>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/ball/controller.hpp"
#include "hexaglide/ball/simulation.hpp"
#include "input/value_checks.hpp"
#include "output/frame_sequence.hpp"

namespace hexaglide::app {

/// Longest run (s): 10 minutes at 1 kHz is 600,000 samples kept in memory (about 150 MB).
inline constexpr double kMaxBallTime = 600.0;
/// The bounds of the other options: what a plate, a camera and the sliders can be asked for.
inline constexpr double kMaxPathRadius = 1e4;          ///< mm
inline constexpr double kMaxPathPeriod = 1e6;          ///< s
inline constexpr double kMaxCameraFrameRate = 1000.0;  ///< frames/s
inline constexpr double kMaxLatencyFrames = 1000.0;
inline constexpr double kMaxLatencySeconds = 10.0;     ///< latency_frames / frame_rate
inline constexpr double kMaxCameraNoise = 100.0;       ///< mm
inline constexpr double kMaxLevelError = 0.1;          ///< rad, each angle
inline constexpr double kMaxTilt = 1.0;                ///< rad
inline constexpr double kMaxSliderSpeed = 1e5;         ///< mm/s
inline constexpr double kMaxSliderAcceleration = 1e7;  ///< mm/s^2

/// Where the ball is held without `--target` or `--path`: the face's centre (mm, platform).
inline const Vector2 kDefaultBallTarget = Vector2::Zero();

/// What `--path` names.
enum class BallPathKind { none, circle, figure_eight, file };

struct BallOptions {
  Vector2 start = Vector2::Zero();           ///< `--start XY`: contact point at t = 0 (mm, platform)
  Vector2 start_velocity = Vector2::Zero();  ///< `--start-velocity VXY` (mm/s)
  std::optional<Vector2> target;             ///< `--target XY`; default kDefaultBallTarget
  BallPathKind path = BallPathKind::none;    ///< `--path circle|figure8|FILE`
  std::filesystem::path path_file;           ///< the FILE of `--path` (CSV t,x,y)
  double path_radius = 100.0;                ///< `--path-radius` (mm)
  double path_period = 4.0;                  ///< `--path-period` (s)
  std::optional<Vector2> kick;               ///< `--kick VXY` (mm/s), at `kick_time`
  double kick_time = 0.0;                    ///< `--kick-time` (s)
  bool controlled = true;                    ///< `--controller lqi` (true) or `off`
  std::filesystem::path trajectory;          ///< `--trajectory FILE` (with `--controller off`)
  double time = 10.0;                        ///< `--time` (s)
  double fps = 30.0;                         ///< `--fps`: frames per second of simulated time, and of ball.mp4
  /// Render the frames ball_frames/: set by `--fps` or `--mp4` (docs/interface.md "ball"); by
  /// default a run writes ball.csv and ball.png only (the frames of 10 s are 301 PNGs).
  bool frames = false;
  bool mp4 = false;                       ///< `--mp4`
  bool no_png = false;                    ///< `--no-png` (with `mp4`): ball.mp4 only, no frames
  CameraOptions camera;                   ///< `--camera-fps`, `--latency` (frames), `--noise` (mm)
  Vector2 level_error = Vector2::Zero();  ///< `--level-error RX,RY` (rad): the plate's unknown tilt
  /// `--max-tilt` (rad), `--max-slider-speed` (mm/s), `--max-slider-acceleration` (mm/s^2);
  /// the rest as the core's defaults.
  BallControllerOptions controller;
};

/// What is wrong with `options` (each value's range; the combinations of flags and what needs
/// the robot are checked by run_ball), or nothing.
std::optional<OptionError> find_ball_option_error(const BallOptions& options);

/// The scenario `ball` runs for `options` on `robot` (without a `--trajectory`, which run_ball
/// reads), or in `failure` why there is none: the controller cannot tilt the platform as far
/// as asked. Throws InputError for a start or a target off the face, a bad path file.
struct BallSetUp {
  BallScenario scenario;
  std::string failure;
};
BallSetUp ball_scenario(const BallOptions& options, const Robot& robot);

/// ball_frames/frame_0001.png ... and ball.mp4.
inline const FrameSequenceNames kBallFrames{"ball_frames", "ball.mp4"};

/// Checks everything first (bad input: status 2, nothing written; a trajectory pose outside
/// the workspace or a tilt box the robot cannot do: status 1), runs the scenario, writes
/// ball.csv, ball.png (unless --no-images), the frames (and ball.mp4 with --mp4), and prints
/// the figures (or the JSON object).
ExitStatus run_ball(const BallOptions& options, Context& ctx);

/// `hexaglide ball`'s flags (commands/ball/ball_cli.cpp).
Command setup_ball(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
