#pragma once
/// The platform's motion as the ball sees it: pose, twist and acceleration (docs/ball_model.md
/// "Notation"), from pose rates or from a sampled pose trajectory.
///
/// Conventions (the same as the dynamics' twist (v_WC, w_W) and acceleration (a_WC, alpha_W),
/// docs/model.md "Rigid-body dynamics of the platform"): mm, s, rad; the velocity and acceleration of C and the
/// angular velocity and acceleration in the world frame W.
#include <span>
#include <vector>

#include "hexaglide/kinematics/pose.hpp"

namespace hexaglide {

/// Where the platform is and how it moves at one instant.
struct PlatformMotion {
  Vector3 p_WC = Vector3::Zero();      ///< centre C (mm)
  Matrix3 R_WP = Matrix3::Identity();  ///< orientation
  Vector3 v_WC = Vector3::Zero();      ///< velocity of C (mm/s)
  Vector3 w_W = Vector3::Zero();       ///< angular velocity, world frame (rad/s)
  Vector3 a_WC = Vector3::Zero();      ///< acceleration of C (mm/s^2)
  Vector3 alpha_W = Vector3::Zero();   ///< angular acceleration d(w_W)/dt, world frame (rad/s^2)
};

/// The platform at rest at pose q.
PlatformMotion platform_at_rest(const Pose& q);

/// The motion of a platform whose pose coordinates (x, y, z, rx, ry, rz) and their first and
/// second time derivatives are q, q_dot, q_ddot (mm, rad, s): w = E(q) rpy_dot and
/// alpha = E(q) rpy_ddot + dE/dt rpy_dot with E = angular_velocity_map(q). No allocation.
PlatformMotion platform_motion(const Pose& q, const Vector6& q_dot, const Vector6& q_ddot);

/// A pose, its rate and its second rate at one time (pose coordinates per s, per s^2).
struct PoseRates {
  Pose q;
  Vector6 q_dot = Vector6::Zero();
  Vector6 q_ddot = Vector6::Zero();
};

/// A pose trajectory known at samples, made smooth: each of the six pose coordinates is a
/// natural cubic spline through its samples (continuous position, velocity and acceleration;
/// zero second derivative at both ends). Before the first sample and after the last the
/// platform rests at the first and last pose.
class PoseTrajectorySpline {
 public:
  PoseTrajectorySpline() = default;
  /// The pose, rate and second rate at time t (s). No allocation.
  PoseRates at(double t) const;
  double start_time() const { return t_.empty() ? 0.0 : t_.front(); }
  double end_time() const { return t_.empty() ? 0.0 : t_.back(); }
  std::size_t samples() const { return t_.size(); }

 private:
  friend PoseTrajectorySpline differentiate_pose_trajectory(std::span<const double>, std::span<const Pose>);
  std::vector<double> t_;
  std::vector<Vector6> q_;
  std::vector<Vector6> m_;  // second derivatives at the samples
};

/// The interpolation of a sampled pose trajectory that drives the ball (`ball --controller off
/// --trajectory FILE`): the spline through the samples `q` at times `t`. Preconditions:
/// t.size() == q.size() >= 1 and t strictly increasing (the caller checks its file). One
/// sample is a platform at rest there. Not the same job as inverse dynamics'
/// differentiate_trajectory (inverse_dynamics.hpp), which gives the motion at the samples
/// only, by finite differences: the ball's RK4 needs the platform's
/// pose, twist and acceleration between the samples too, at every millisecond and its middle,
/// and a C2 spline gives them continuous.
PoseTrajectorySpline differentiate_pose_trajectory(std::span<const double> t, std::span<const Pose> q);

}  // namespace hexaglide
