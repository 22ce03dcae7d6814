#include <algorithm>
#include <cstddef>

#include <Eigen/Geometry>

#include "hexaglide/ball_platform_motion.hpp"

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
  m.w_WP = E * rate;
  const Vector3 w1 = rate[0] * e1;
  const Vector3 w12 = w1 + rate[1] * e2;
  m.alpha_WP = E * q_ddot.tail<3>() + rate[1] * w1.cross(e2) + rate[2] * w12.cross(e3);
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
  const std::size_t j = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const double h = t_[j + 1] - t_[j];
  const double a = (t_[j + 1] - t) / h, b = (t - t_[j]) / h;
  // The cubic with second derivatives m_j, m_j+1 at the ends (Numerical Recipes 3.3).
  const Vector6& y0 = q_[j];
  const Vector6& y1 = q_[j + 1];
  const Vector6& m0 = m_[j];
  const Vector6& m1 = m_[j + 1];
  r.q = Pose(a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * (h * h / 6.0));
  r.q_dot = (y1 - y0) / h - ((3 * a * a - 1) * m0 - (3 * b * b - 1) * m1) * (h / 6.0);
  r.q_ddot = a * m0 + b * m1;
  return r;
}

PoseTrajectorySpline differentiate_pose_trajectory(std::span<const double> t, std::span<const Pose> q) {
  PoseTrajectorySpline s;
  const std::size_t n = t.size();
  s.t_.assign(t.begin(), t.end());
  s.q_.assign(q.begin(), q.end());
  s.m_.assign(n, Vector6::Zero());
  if (n < 3) return s;
  // Natural spline: tridiagonal system for the inner second derivatives (Thomas algorithm).
  std::vector<double> diag(n, 0.0), upper(n, 0.0);
  std::vector<Vector6> rhs(n, Vector6::Zero());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    const double lower = h0 / 6.0;
    diag[i] = (h0 + h1) / 3.0;
    upper[i] = h1 / 6.0;
    rhs[i] = (q[i + 1] - q[i]) / h1 - (q[i] - q[i - 1]) / h0;
    if (i > 1) {
      const double f = lower / diag[i - 1];
      diag[i] -= f * upper[i - 1];
      rhs[i] -= f * rhs[i - 1];
    }
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    s.m_[i] = (rhs[i] - upper[i] * s.m_[i + 1]) / diag[i];
    if (i == 1) break;
  }
  return s;
}

}  // namespace hexaglide
