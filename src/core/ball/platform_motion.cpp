#include "hexaglide/ball/platform_motion.hpp"

#include <algorithm>
#include <cstddef>

#include <Eigen/Geometry>

#include "numerics/natural_spline.hpp"

namespace hexaglide {

PlatformMotion platform_at_rest(const Pose& q) {
  PlatformMotion m;
  m.p_WC = q.position();
  m.R_WP = platform_rotation(q);
  return m;
}

PlatformMotion platform_motion(const Pose& q, const Vector6& q_dot, const Vector6& q_ddot) {
  PlatformMotion m;
  m.p_WC = q.position();
  m.R_WP = platform_rotation(q);
  m.v_WC = q_dot.head<3>();
  m.a_WC = q_ddot.head<3>();
  // R = Rx(rx) Ry(ry) Rz(rz): w = rx_dot e1 + ry_dot e2 + rz_dot e3 with e1 = x, e2 = Rx y,
  // e3 = Rx Ry z (the columns of E(q), pose.hpp). Each e_j turns with the rates of the
  // rotations before it: de2/dt = (rx_dot e1) x e2, de3/dt = (rx_dot e1 + ry_dot e2) x e3.
  const Matrix3 E = angular_velocity_map(q);
  const Vector3 rate = q_dot.tail<3>();
  const Vector3 e1 = E.col(0), e2 = E.col(1), e3 = E.col(2);
  m.w_W = E * rate;
  const Vector3 w1 = rate[0] * e1;
  const Vector3 w12 = w1 + rate[1] * e2;
  m.alpha_W = E * q_ddot.tail<3>() + rate[1] * w1.cross(e2) + rate[2] * w12.cross(e3);
  return m;
}

PoseRates PoseTrajectorySpline::at(double t) const {
  PoseRates r;
  if (t_.empty()) return r;
  if (t <= t_.front() || t_.size() == 1) {
    r.q = Pose(q_.front());
    return r;
  }
  if (t >= t_.back()) {
    r.q = Pose(q_.back());
    return r;
  }
  Vector6 q, third;
  detail::natural_spline_at<Vector6>(t_, q_, m_, t, q, r.q_dot, r.q_ddot, third);
  r.q = Pose(q);
  return r;
}

PoseTrajectorySpline differentiate_pose_trajectory(std::span<const double> t, std::span<const Pose> q) {
  PoseTrajectorySpline s;
  s.t_.assign(t.begin(), t.end());
  s.q_.assign(q.begin(), q.end());
  s.m_ = detail::natural_spline_second_derivatives<Vector6>(s.t_, s.q_);
  return s;
}

}  // namespace hexaglide
