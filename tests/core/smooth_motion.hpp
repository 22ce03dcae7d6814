#pragma once
// A smooth pose trajectory with its exact twist and acceleration, for the dynamics tests: every
// coordinate is at rest at t = 0 (a sum of (1 - cos) terms), so forward dynamics started at
// rest there can follow it.
#include <cmath>
#include <numbers>

#include "central_difference.hpp"
#include "hexaglide/kinematics/pose.hpp"

namespace hexaglide::testing {

/// q(t) = reference + sum_k A_k (1 - cos(omega_k t)) per coordinate: at rest at t = 0, moving
/// in all six coordinates (mm, rad; about 40 mm and 0.1 rad at the most).
struct SmoothMotion {
  Vector6 amplitude = (Vector6() << 30.0, -20.0, 25.0, 0.06, -0.05, 0.08).finished();
  Vector6 omega = (Vector6() << 2.1, 3.3, 4.0, 2.7, 3.9, 1.7).finished() * std::numbers::pi / 2.0;

  Pose pose(double t) const {
    return Pose(reference_pose() + amplitude.cwiseProduct((Vector6::Ones() - (omega * t).array().cos().matrix())));
  }
  /// d q / dt.
  Vector6 rate(double t) const {
    return amplitude.cwiseProduct(omega).cwiseProduct((omega * t).array().sin().matrix());
  }
  /// d^2 q / dt^2.
  Vector6 rate2(double t) const {
    return amplitude.cwiseProduct(omega).cwiseProduct(omega).cwiseProduct((omega * t).array().cos().matrix());
  }
  /// (v_WC, w_W) with w_W = E(q) rpy_dot (pose.hpp).
  Vector6 twist(double t) const {
    const Vector6 r = rate(t);
    Vector6 tw;
    tw << r.head<3>(), angular_velocity_map(pose(t)) * r.tail<3>();
    return tw;
  }
  /// (a_WC, alpha_W); alpha_W by a central difference of w_W with a step of 1e-5 s (error
  /// about 1e-10 of its size: exact for the tests' tolerances).
  Vector6 acceleration(double t) const {
    constexpr double h = 1e-5;
    Vector6 a;
    a << rate2(t).head<3>(), central_difference([this](double s) { return Vector3(twist(s).tail<3>()); }, t, h);
    return a;
  }
};

}  // namespace hexaglide::testing
