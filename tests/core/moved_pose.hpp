#pragma once
// The pose a twist moves a pose to, for the Jacobian's finite-difference tests.
#include <Eigen/Geometry>

#include "hexaglide/kinematics/pose.hpp"

namespace hexaglide {

/// The pose reached from q by the twist (v_C, omega_W) applied for time h (rotation about the
/// world axis omega through C).
inline Pose moved(const Pose& q, const Vector6& twist, double h) {
  const Vector3 w = twist.tail<3>();
  const Matrix3 dR = Eigen::AngleAxisd(h * w.norm(), w.normalized()).toRotationMatrix();
  return pose_from(q.head<3>() + h * twist.head<3>(), dR * platform_rotation(q));
}

}  // namespace hexaglide
