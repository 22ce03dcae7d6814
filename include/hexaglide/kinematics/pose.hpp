#pragma once
/// Platform pose q = (x, y, z, rx, ry, rz) and its rotation (docs/model.md "Pose").
#include "hexaglide/model/types.hpp"

namespace hexaglide {

/// q = (x, y, z, rx, ry, rz): position of the platform centre C in the world (mm, absolute)
/// and roll-pitch-yaw angles (rad) with R_WP = Rx(rx) Ry(ry) Rz(rz) (thesis section 3.1).
/// A type of its own, so that a pose and six slider heights (SliderHeights) cannot be swapped:
/// it is made from a bare 6-vector only explicitly, `Pose(v)`. It is still an Eigen vector
/// (indexing, head<3>(), arithmetic that yields plain Eigen expressions).
class Pose : public Vector6 {
 public:
  /// The zero pose (centre at the world origin, level): not the reference pose.
  Pose() : Vector6(Vector6::Zero()) {}
  Pose(double x, double y, double z, double rx, double ry, double rz) { *this << x, y, z, rx, ry, rz; }
  Pose(const Vector3& p_WC, const Vector3& rpy) { *this << p_WC, rpy; }
  /// From any 6-vector expression, e.g. `Pose(q + step)`.
  template <class Derived>
  explicit Pose(const Eigen::MatrixBase<Derived>& v) : Vector6(v) {}

  /// Position of C in the world (mm).
  Vector3 position() const { return head<3>(); }
  /// The roll-pitch-yaw angles (rx, ry, rz), rad.
  Vector3 rpy() const { return tail<3>(); }
};

/// The reference pose (0, 0, 400, 0, 0, 0) of docs/model.md.
Pose reference_pose();

/// R_WP = Rx(rx) Ry(ry) Rz(rz) for the angles of a pose.
Matrix3 rotation_from_rpy(double rx, double ry, double rz);

/// Rotation of the platform in the world for pose q.
inline Matrix3 platform_rotation(const Pose& q) { return rotation_from_rpy(q[3], q[4], q[5]); }

/// (rx, ry, rz) with R = Rx(rx) Ry(ry) Rz(rz), ry in [-pi/2, pi/2]; the inverse of
/// rotation_from_rpy away from ry = +-pi/2 (gimbal lock, where rx + rz is what is defined).
Vector3 rpy_from_rotation(const Matrix3& R);

/// The pose with centre p_WC and orientation R_WP.
Pose pose_from(const Vector3& p_WC, const Matrix3& R_WP);

/// E(q) with omega_W = E(q) * (rx_dot, ry_dot, rz_dot): maps RPY rates to the world-frame
/// angular velocity. Its columns are x, Rx(rx) y and Rx(rx) Ry(ry) z.
Matrix3 angular_velocity_map(const Pose& q);

/// Angle (rad) between the platform normal R_WP z and the world z axis.
double tilt_angle(const Pose& q);

}  // namespace hexaglide
