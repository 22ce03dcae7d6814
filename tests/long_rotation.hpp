#pragma once
// The tests' own rotations in long double, written from docs/model.md and not from the core's
// code, so that an oracle built on them does not share the core's rounding or its mistakes.
#include <cmath>

#include <Eigen/Core>

namespace hexaglide {

using LongVector3 = Eigen::Matrix<long double, 3, 1>;
using LongMatrix3 = Eigen::Matrix<long double, 3, 3>;

/// Rx(rx) Ry(ry) Rz(rz) (docs/model.md "Pose"): exact to long double's last bit at ry = pi/2
/// too, where the angles of a rotation are ill-conditioned.
inline LongMatrix3 long_rpy_rotation(long double rx, long double ry, long double rz) {
  const auto about = [](long double a, int k) {
    LongMatrix3 m = LongMatrix3::Identity();
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    m(i, i) = m(j, j) = std::cos(a);
    m(j, i) = std::sin(a);
    m(i, j) = -m(j, i);
    return m;
  };
  return about(rx, 0) * about(ry, 1) * about(rz, 2);
}

/// Cayley's formula: the rotation by 2 atan |g| about the Gibbs vector g = tan(theta/2) u (the
/// certifier's orientation coordinates).
inline LongMatrix3 long_rotation_from_gibbs(const LongVector3& g) {
  LongMatrix3 cross;
  cross << 0, -g.z(), g.y(), g.z(), 0, -g.x(), -g.y(), g.x(), 0;
  const long double s = g.squaredNorm();
  return ((1 - s) * LongMatrix3::Identity() + 2 * g * g.transpose() + 2 * cross) / (1 + s);
}

}  // namespace hexaglide
