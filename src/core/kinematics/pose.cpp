#include "hexaglide/kinematics/pose.hpp"

#include <algorithm>
#include <cmath>

namespace hexaglide {

Pose reference_pose() {
  Pose q;
  q << 0.0, 0.0, 400.0, 0.0, 0.0, 0.0;
  return q;
}

Matrix3 rotation_from_rpy(double rx, double ry, double rz) {
  const double ca = std::cos(rx), sa = std::sin(rx);
  const double cb = std::cos(ry), sb = std::sin(ry);
  const double cc = std::cos(rz), sc = std::sin(rz);
  Matrix3 R;
  // Rx(rx) Ry(ry) Rz(rz) multiplied out.
  // clang-format off
  R << cb * cc, -cb * sc, sb,
      sa * sb * cc + ca * sc, -sa * sb * sc + ca * cc, -sa * cb,
      -ca * sb * cc + sa * sc, ca * sb * sc + sa * cc, ca * cb;
  // clang-format on
  return R;
}

Vector3 rpy_from_rotation(const Matrix3& R) {
  // From the product of rotation_from_rpy: R02 = sin ry, R12 = -sin rx cos ry,
  // R22 = cos rx cos ry, R01 = -cos ry sin rz, R00 = cos ry cos rz.
  const double ry = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  return Vector3(std::atan2(-R(1, 2), R(2, 2)), ry, std::atan2(-R(0, 1), R(0, 0)));
}

Pose pose_from(const Vector3& p_WC, const Matrix3& R_WP) {
  Pose q;
  q << p_WC, rpy_from_rotation(R_WP);
  return q;
}

Matrix3 angular_velocity_map(const Pose& q) {
  const double ca = std::cos(q[3]), sa = std::sin(q[3]);
  const double cb = std::cos(q[4]), sb = std::sin(q[4]);
  Matrix3 E;
  // Columns: x, Rx(rx) y, Rx(rx) Ry(ry) z.
  // clang-format off
  E << 1.0, 0.0, sb,
      0.0, ca, -sa * cb,
      0.0, sa, ca * cb;
  // clang-format on
  return E;
}

double tilt_angle(const Pose& q) {
  const double cos_tilt = platform_rotation(q)(2, 2);
  return std::acos(std::clamp(cos_tilt, -1.0, 1.0));
}

}  // namespace hexaglide
