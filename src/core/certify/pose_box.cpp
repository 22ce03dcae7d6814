// The Gibbs parametrisation of the rotation: pose_box.hpp.
#include "hexaglide/certify/pose_box.hpp"

#include <cmath>

namespace hexaglide {

Matrix3 rotation_from_gibbs(const Vector3& g) {
  const double s = g.squaredNorm();
  Matrix3 cross;
  cross << 0.0, -g.z(), g.y(), g.z(), 0.0, -g.x(), -g.y(), g.x(), 0.0;
  return ((1.0 - s) * Matrix3::Identity() + 2.0 * g * g.transpose() + 2.0 * cross) / (1.0 + s);
}

Vector3 gibbs_from_rotation(const Matrix3& R) {
  return Vector3(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1)) / (1.0 + R.trace());
}

double rotation_angle_of_gibbs(const Vector3& g) { return 2.0 * std::atan(g.norm()); }

Pose pose_from_gibbs(double x, double y, double z, const Vector3& g) {
  return pose_from(Vector3(x, y, z), rotation_from_gibbs(g));
}

}  // namespace hexaglide
