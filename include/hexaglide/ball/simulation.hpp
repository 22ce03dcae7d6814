#pragma once
/// A ball scenario run at 1 kHz (`hexaglide ball`): the ball (ball.hpp) on the platform,
/// which either the controller drives (ball_controller.hpp, seeing the ball through the
/// camera) or follows a pose trajectory, or stays still; and the figures a balancer is judged
/// by (issue 10, item 4).
#include <optional>
#include <vector>

#include "hexaglide/ball/controller.hpp"

namespace hexaglide {

/// A kick of the ball: its velocity over the plate changes by `velocity` at `time`.
struct BallKick {
  double time = 0.0;                   ///< s
  Vector2 velocity = Vector2::Zero();  ///< mm/s, platform axes
};

/// What to simulate.
struct BallScenario {
  double duration = 10.0;                    ///< s
  Vector2 start_position = Vector2::Zero();  ///< contact point at t = 0, platform coordinates (mm)
  Vector2 start_velocity = Vector2::Zero();  ///< mm/s over the plate
  std::optional<BallKick> kick;
  /// Controlled: the controller drives the platform towards `target`. Else the platform
  /// follows `trajectory` (when it has samples) or rests at `controller.centre`.
  bool controlled = true;
  BallPath target;
  PoseTrajectorySpline trajectory;
  /// The platform's real orientation is off the commanded one by Rx(level_error.x)
  /// Ry(level_error.y) (a calibration error the controller does not know of), rad.
  Vector2 level_error = Vector2::Zero();
  CameraOptions camera;
  BallControllerOptions controller;
};

/// One tick of the run (the state at its start, t = k * tick).
struct BallSample {
  double t = 0.0;
  BallState ball;
  Vector3 p_WB = Vector3::Zero();        ///< ball centre, world (mm)
  Vector2 estimate = Vector2::Zero();    ///< the filter's contact point (NaN before its first frame)
  Vector2 target = Vector2::Zero();      ///< where the ball should be (controlled runs)
  Pose pose;                             ///< the platform's real pose
  SliderHeights z;                       ///< slider positions (the controller's set-points)
  double tilt = 0.0;                     ///< angle of the plate's normal from the vertical (rad)
  BallContact contact;
  double step_time = 0.0;                ///< CPU time of the controller's step (s); 0 uncontrolled
};

/// The run: one sample per tick from t = 0, and how it ended.
struct BallRun {
  std::vector<BallSample> samples;
  BallEvent stop = BallEvent::none;  ///< none: ran the whole duration
  double stop_time = 0.0;            ///< when it stopped (s), for stop != none
  int held_ticks = 0;                ///< ticks the controller refused its pose (check_pose)
};

/// Simulates `scenario` on `robot` with RK4 at the controller's tick. The ball's rolling is
/// checked at every tick; the run stops at the first event (contact lost, slipped, left the
/// plate), whose sample is the last. Preconditions: a controlled scenario passes
/// find_tilt_box_fault; the start position is on the face.
BallRun run_ball_scenario(const Robot& robot, const BallScenario& scenario);

/// The platform's motion over one tick in a controlled run: the centre still, the tilt of
/// `tilt` after `s` seconds into the tick, the level error applied.
PlatformMotion tilting_platform(const Pose& centre, const TiltMotion& tilt, double s, const Matrix3& R_error);

/// The figures of a run (issue 10 item 4; interface.md "JSON keys", ball). Empty optionals
/// are not applicable or not reached (JSON null).
struct BallFigures {
  std::optional<double> settling_time;         ///< s: last time the error left 2% of the step
  std::optional<double> overshoot;             ///< % of the step, past the target along the step
  std::optional<double> rms_error;             ///< mm, holding a point (after settling, kick excluded)
  std::optional<double> peak_error;            ///< mm, the same
  std::optional<double> path_rms_error;        ///< mm, on a path (second half of the run)
  /// s, the time shift (within +-0.5 s) that best matches ball and path; none when the best
  /// is at the edge of that range (the ball is not following the path)
  std::optional<double> path_lag;
  std::optional<double> recovery_time;         ///< s, from the kick until back within the band
  std::optional<double> peak_excursion;        ///< mm, largest error after the kick
  double peak_tilt = 0.0;                      ///< rad
  double peak_slider_speed = 0.0;              ///< mm/s
  double peak_slider_acceleration = 0.0;       ///< mm/s^2
  double min_normal_force = 0.0;               ///< N
  double max_friction_use = 0.0;               ///< |F_t| / (mu N)
  double worst_step_time = 0.0;                ///< s
  double median_step_time = 0.0;               ///< s
  double step_size = 0.0;                      ///< mm, |target(0) - start| for a point target
  double recovery_band = 0.0;                  ///< mm, the band recovery_time is measured against
};

/// The band (mm) within which the ball counts as back after a kick: 5% of the peak excursion,
/// at least this.
inline constexpr double kMinimumRecoveryBand = 1.0;

/// The figures of `run`. Step figures need a point target away from the start (2% of that
/// distance); hold figures a point target; path figures a circle, figure eight or sampled
/// path; kick figures a kick inside the run.
BallFigures ball_figures(const BallRun& run, const BallScenario& scenario);

}  // namespace hexaglide
