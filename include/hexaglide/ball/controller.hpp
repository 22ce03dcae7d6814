#pragma once
/// The reference controller that balances the ball (docs/ball.md "The reference controller: what it is and why"): every
/// control tick it estimates the ball (BallEstimator), chooses the platform's tilt by LQI state feedback on the linear
/// model B10 (docs/ball_model.md) with feed-forward along the target's path, keeps the tilt, the slider speeds and
/// accelerations within their limits, maps the pose through IK to slider set-points and checks it (check_pose). One
/// step allocates nothing.
#include <array>
#include <optional>

#include <Eigen/Core>

#include "hexaglide/ball/estimator.hpp"
#include "hexaglide/ball/path.hpp"
#include "hexaglide/ball/reference_blend.hpp"
#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide {

/// Per-axis LQI weights on the states (integral of the position error, position error,
/// velocity error, tilt error, tilt-rate error) and the input (tilt acceleration). Bryson's
/// rule: each weight is 1 / (the largest acceptable value)^2.
struct LqiWeights {
  double integral = 1.0 / (10.0 * 10.0);         ///< mm s
  double position = 1.0 / (15.0 * 15.0);         ///< mm
  double velocity = 1.0 / (60.0 * 60.0);         ///< mm/s
  double tilt = 1.0 / (0.04 * 0.04);             ///< rad
  double tilt_rate = 1.0 / (0.4 * 0.4);          ///< rad/s
  double tilt_acceleration = 1.0 / (2.0 * 2.0);  ///< rad/s^2 (the input)
};

/// The controller's parameters (the defaults are docs/ball.md's).
struct BallControllerOptions {
  double tick = 0.001;  ///< control period, s (1 kHz)
  /// The pose the platform is held at: its centre's position and its yaw stay; only the tilt
  /// (rx, ry) changes, about axes turned with the yaw (world_tilt), so that the controller's
  /// axes are the plate's at any yaw. Default the reference pose.
  Pose centre = reference_pose();
  /// Largest angle between the plate's normal and the vertical, rad (each of rx, ry is kept
  /// within max_tilt / sqrt(2), which guarantees it).
  double max_tilt = 0.15;
  double max_slider_speed = 400.0;          ///< mm/s, each slider
  double max_slider_acceleration = 5000.0;  ///< mm/s^2, each slider
  /// Over the whole tilt box the scaled Phi_q's condition number must stay below
  /// kNearDirectSingularityCondition / singularity_margin (checked at construction).
  double singularity_margin = 4.0;
  /// The integral of the position error only runs within this distance of the reference (mm),
  /// so that a large error does not wind it up (conditional integration).
  double integral_zone = 15.0;
  /// A jump of the target (a step, the start of a path away from the ball) is blended in by a
  /// smooth move (ReferenceBlend) that needs at most this share of the tilt, tilt-rate and
  /// tilt-acceleration limits, and lasts at least min_blend_time (s).
  double blend_share = 0.6;
  double min_blend_time = 0.2;
  LqiWeights weights;
  EstimatorOptions estimator;
};

/// Why the controller cannot work from `options` on `robot`: a pose of its tilt box that is
/// outside the workspace or too close to a direct singularity.
struct TiltBoxFault {
  Pose pose;               ///< the offending pose
  PoseCheck check;         ///< its pose check (inside() when the fault is the conditioning)
  double condition = 0.0;  ///< its scaled Phi_q condition number
  double condition_limit = 0.0;
};

/// The first pose of the tilt box (|rx|, |ry| <= max_tilt / sqrt(2) about `options.centre`,
/// on a 9 x 9 grid and its corners) that fails check_pose with reject_singular or whose scaled
/// Phi_q condition number (analyse_jacobian) exceeds the limit; nothing when the box is sound.
std::optional<TiltBoxFault> find_tilt_box_fault(const Robot& robot, const BallControllerOptions& options);

/// A tilt `angle` about B10's axes (docs/ball_model.md), which are the platform's, as a tilt
/// about the world's: (the change of ry, minus the change of rx). The two differ by the
/// centre's yaw; platform_tilt is the inverse.
Vector2 world_tilt(const Pose& centre, const Vector2& angle);
Vector2 platform_tilt(const Pose& centre, const Vector2& world);

/// The pose `centre` with the plate tilted by `angle` (rad, B10's axes): world_tilt(centre,
/// angle).x added to ry, .y subtracted from rx; with no yaw, angle.x is about the y axis and
/// angle.y about -x.
Pose tilted_pose(const Pose& centre, const Vector2& angle);

/// What one controller step decided.
struct BallCommand {
  /// The tilt's motion over this tick (the plant applies it); `tilt.angle` is at its start.
  TiltMotion tilt;
  /// The pose at the end of the tick and the slider set-points for it.
  Pose pose;
  SliderHeights z;
  /// The estimate the decision was made on (at the tick's start).
  BallEstimate estimate;
  /// The reference the LQI tracked: the target with a jump blended in (ReferenceBlend).
  BallReference reference;
  /// A limit (tilt, tilt rate, tilt acceleration) cut the LQI's request this tick.
  bool limited = false;
  /// The pose failed check_pose: the platform was held at the previous pose instead.
  bool held = false;
};

/// The controller. Construct once (designs the gains, checks the tilt box, sizes the filter's
/// history); then call step() every tick. Not thread-safe; copyable.
class BallController {
 public:
  /// Preconditions: !find_tilt_box_fault(robot, options); the camera's latency plus two frames
  /// at most `history_ticks` ticks (BallEstimator).
  BallController(const Robot& robot, const BallControllerOptions& options, const CameraOptions& camera);

  /// Back to the start: the platform at the centre pose, level and still; no estimate.
  void reset();
  /// Tick k: takes the camera's measurement delivered now (if any), estimates, chooses the tilt
  /// acceleration for this tick towards `target`, limits it, and returns the pose and set-points
  /// at the end of the tick. No allocation (its cost: tests/bench/README.md).
  BallCommand step(std::int64_t k, const BallReference& target, const std::optional<BallMeasurement>& measurement);

  const BallControllerOptions& options() const { return options_; }
  /// Per-axis LQI gain (1 x 5) on (integral, p, v, theta, theta_dot) errors.
  const Eigen::Matrix<double, 1, 5>& gain() const { return K_; }
  /// The limits in tilt coordinates the slider limits were turned into (per axis).
  double max_axis_tilt() const { return max_axis_tilt_; }
  double max_tilt_rate() const { return max_tilt_rate_; }
  double max_tilt_acceleration() const { return max_tilt_acceleration_; }
  /// The pose the platform is at now (the last command's end pose) and its slider set-points.
  const Pose& pose() const { return pose_; }
  const SliderHeights& set_points() const { return z_; }

 private:
  Pose pose_at(const Vector2& angle) const;
  /// A hand-over from `from` (the ball, or the last reference) to `target`, starting at time t,
  /// as short as the blend_share of the limits allows.
  ReferenceBlend plan_blend(double t, const BallReference& from, const BallReference& target) const;

  Robot robot_;
  BallControllerOptions options_;
  BallEstimator estimator_;
  double b_ = 0.0, l_ = 0.0;
  Eigen::Matrix<double, 1, 5> K_;
  double max_axis_tilt_ = 0.0, max_tilt_rate_ = 0.0, max_tilt_acceleration_ = 0.0;
  // State of the plant as commanded.
  Vector2 angle_ = Vector2::Zero(), rate_ = Vector2::Zero();
  Vector2 integral_ = Vector2::Zero();
  ReferenceBlend blend_;
  BallReference last_target_, last_reference_;
  bool tracking_ = false;  // the LQI has run (the estimate was valid) since reset()
  Pose pose_;
  SliderHeights z_;
};

}  // namespace hexaglide
