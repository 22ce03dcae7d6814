#pragma once
// An independent evaluation of det(Phi_q) in long double, for the certifier's tests: the
// rotation from the Gibbs vector by Cayley's formula, rows [n_i^T, (r_i x n_i)^T] with n_i the
// unit vector from slider i to joint i and r_i = R B'_i (docs/model.md), Eigen's LU.
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "hexaglide/model/robot.hpp"
#include "long_rotation.hpp"

namespace hexaglide {

/// det(Phi_q) (raw, mm^3) with C at (x, y, any height) and orientation of Gibbs vector g;
/// a bar that cannot reach its rail is taken as horizontal (radicand clamped to 0).
inline long double long_det_phi_q(const Robot& robot, long double x, long double y, const LongVector3& g) {
  const LongMatrix3 R = long_rotation_from_gibbs(g);
  const long double l = robot.bar_length(0);
  Eigen::Matrix<long double, 6, 6> phi;
  for (int i = 0; i < kLegs; ++i) {
    const LongVector3 r = R * robot.joints_P()[i].cast<long double>();
    const long double dx = x + r.x() - robot.rail_feet_W()[i].x();
    const long double dy = y + r.y() - robot.rail_feet_W()[i].y();
    const long double rad = l * l - dx * dx - dy * dy;
    const LongVector3 n = LongVector3(dx, dy, -std::sqrt(rad > 0 ? rad : 0.0L)) / l;
    phi.block<1, 3>(i, 0) = n.transpose();
    phi.block<1, 3>(i, 3) = r.cross(n).transpose();
  }
  return phi.determinant();
}

}  // namespace hexaglide
