#pragma once
/// A ball scenario run at 1 kHz (`hexaglide ball`): the ball (ball.hpp) on the platform,
/// which either the controller drives (controller.hpp, seeing the ball through the
/// camera) or follows a pose trajectory, or stays still (its figures: figures.hpp).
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
  Vector3 p_WB = Vector3::Zero();      ///< ball centre, world (mm)
  Vector2 estimate = Vector2::Zero();  ///< the filter's contact point (NaN before its first frame)
  Vector2 target = Vector2::Zero();    ///< where the ball should be (controlled runs)
  Pose pose;                           ///< the platform's real pose
  SliderHeights z;                     ///< slider positions (the controller's set-points)
  double tilt = 0.0;                   ///< angle of the plate's normal from the vertical (rad)
  BallContact contact;
  double step_time = 0.0;  ///< CPU time of the controller's step (s); 0 uncontrolled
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

}  // namespace hexaglide
