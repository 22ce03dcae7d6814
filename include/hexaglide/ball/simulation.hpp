#pragma once
/// A ball scenario run at 1 kHz (`hexaglide ball`): the ball (ball.hpp) on the platform,
/// which either the controller drives (controller.hpp, seeing the ball through the
/// camera) or follows a pose trajectory, or stays still (its figures: figures.hpp).
#include <optional>
#include <vector>

#include "hexaglide/ball/ball.hpp"
#include "hexaglide/ball/camera.hpp"
#include "hexaglide/ball/controller.hpp"
#include "hexaglide/model/units.hpp"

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

/// The plant of a ball scenario, one tick at a time: the ball on the plate, the camera, the
/// kick and the level error of `scenario`, with the platform's motion over each tick chosen by
/// the caller: the reference controller's tilt (run_ball_scenario), a controller of one's own
/// (the Python module's BallSimulation), or a trajectory. It stands at the start of tick k: the
/// kick due then is applied and the camera has delivered what it delivers at k. No allocation
/// per tick.
class BallSimulation {
 public:
  /// Uses the scenario's start, kick, level error and camera, and its controller's tick and
  /// centre pose (the tilt is about it). Preconditions: the camera's (BallCamera).
  BallSimulation(const Robot& robot, const BallScenario& scenario);
  std::int64_t tick() const { return k_; }
  double time() const { return tick_time(k_, dt_); }
  double tick_period() const { return dt_; }
  const BallModel& model() const { return model_; }
  /// The ball at the start of this tick.
  const BallState& ball() const { return ball_; }
  /// What the camera delivers at this tick, if anything.
  const std::optional<BallMeasurement>& measurement() const { return measurement_; }
  /// The tilt (B10's axes, about the centre pose) the platform has at the start of this tick,
  /// as the tilts given to advance made it (a motion given to advance leaves it as it was).
  const TiltMotion& tilt() const { return tilt_; }
  const BallCamera& camera() const { return camera_; }
  /// The first event of the run (none while the ball rolls); the run ends with it.
  BallEvent event() const { return event_; }
  /// One tick with the platform moving as `start`, `middle` and `end` (at t, t + dt/2, t + dt;
  /// the level error is applied here): returns this tick's sample (the state at its start;
  /// `estimate`, `target`, `z` and `step_time` are the caller's to fill), then stands at the
  /// next tick. Precondition: event() == none.
  BallSample advance(const PlatformMotion& start, const PlatformMotion& middle, const PlatformMotion& end);
  /// One tick with the plate tilted about the centre pose as `tilt` (its angle and rate at the
  /// tick's start, its acceleration held over the tick), as the reference controller commands.
  BallSample advance(const TiltMotion& tilt);
  /// One tick with the tilt's acceleration (rad/s^2, B10's axes) held over it, from the angle
  /// and rate the last tick ended with: a controller of one's own chooses only this.
  BallSample advance(const Vector2& tilt_acceleration);

 private:
  /// The kick due at this tick, and the camera's tick.
  void begin_tick();
  BallModel model_;
  Pose centre_;
  double dt_;
  Matrix3 R_error_;
  std::optional<BallKick> kick_;
  BallCamera camera_;
  BallState ball_;
  TiltMotion tilt_;
  std::int64_t k_ = 0;
  std::optional<BallMeasurement> measurement_;
  BallEvent event_ = BallEvent::none;
};

/// Simulates `scenario` on `robot` with RK4 at the controller's tick. The ball's rolling is
/// checked at every tick; the run stops at the first event (contact lost, slipped, left the
/// plate), whose sample is the last. Preconditions: a controlled scenario passes
/// find_tilt_box_fault; the start position is on the face.
BallRun run_ball_scenario(const Robot& robot, const BallScenario& scenario);

/// The platform's motion over one tick in a controlled run: the centre still, the tilt of
/// `tilt` after `s` seconds into the tick (as commanded: BallSimulation applies the level error).
PlatformMotion tilting_platform(const Pose& centre, const TiltMotion& tilt, double s);

}  // namespace hexaglide
