#pragma once
// Poses exactly at a singularity, found from the public API, for the tests that must reach one.
#include <cmath>
#include <optional>

#include "hexaglide/kinematics/jacobian.hpp"

namespace hexaglide::testing {

/// A pose at a direct singularity: the reference position rolled about x by the angle where
/// det(Phi_q) changes sign (between 1.1 and 1.2 rad, every bar reaching its rail), found by
/// bisection to the last bit, so that the scaled Phi_q's reciprocal condition is ~1e-16.
inline Pose direct_singular_pose(const Robot& robot) {
  const auto det_at = [&](double rx) { return analyse_jacobian(robot, Pose(0, 0, 400, rx, 0, 0))->scaled_det_phi_q; };
  double lo = 1.1, hi = 1.2;  // det(lo) < 0 < det(hi)
  for (int k = 0; k < 200 && std::nextafter(lo, hi) < hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (det_at(mid) < 0.0 ? lo : hi) = mid;
  }
  return Pose(0, 0, 400, std::abs(det_at(lo)) < std::abs(det_at(hi)) ? lo : hi, 0, 0);
}

/// A pose where bar 4 is exactly horizontal (radicand exactly 0) while every other bar reaches
/// its rail: the level platform at y where joint B_5 is level with rail 5 in y, moved along +x
/// until B_4 is the bar length from rail 4. The radicand l^2 - dx^2 - dy^2 is exactly 0 only
/// for some doubles: y is stepped one unit in the last place at a time (dy^2 moves by about one
/// of its own, 1/64 of dx^2's) and x over 16 units around its analytic value, until it is.
/// Nothing when no double lands there.
inline std::optional<Pose> horizontal_bar_pose(const Robot& robot) {
  const Vector3 &g4 = robot.rail_feet_W()[3], &b4 = robot.joints_P()[3];
  const Vector3 &g5 = robot.rail_feet_W()[4], &b5 = robot.joints_P()[4];
  const double l = robot.bar_length(0);
  double y = g5.y() - b5.y();
  for (int j = 0; j < 1024; ++j, y = std::nextafter(y, 1e300)) {
    const double dy4 = g4.y() - (y + b4.y());
    double x = g4.x() + std::sqrt(l * l - dy4 * dy4) - b4.x();
    for (int k = 0; k < 8; ++k) x = std::nextafter(x, -1e300);
    for (int k = 0; k < 16; ++k, x = std::nextafter(x, 1e300)) {
      const Pose q(x, y, 400, 0, 0, 0);
      const IkResult ik = inverse_kinematics(robot, q);
      if (ik.radicand[3] == 0.0 && ik.intersects()) return q;
    }
  }
  return std::nullopt;
}

}  // namespace hexaglide::testing
