#include "hexaglide/kinematics/jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "lu_bounds.hpp"

namespace hexaglide {

namespace {

/// Phi_q = rows [n_i^T, (n_i x B_iC)^T] and the diagonal n_i,z of Phi_Lambda, with n_i from
/// slider S_i = (G_x, G_y, z_i) to joint B_i (docs/model.md).
void constraint_matrices(const Robot& robot, const IkResult& ik, Matrix6& phi_q, Vector6& n_z) {
  const double inv_l = 1.0 / robot.bar_length();
  for (int i = 0; i < kLegs; ++i) {
    const Vector3& p_WG = robot.rail_feet_W()[i];
    // B_z - z_i = -sqrt(radicand) (eq. 4.4), taken from the radicand rather than by subtracting
    // two heights: n_z is then nonzero whenever the radicand is positive, however small, and
    // Jinv stays finite wherever it is defined.
    const Vector3 n =
        Vector3(ik.p_WB[i].x() - p_WG.x(), ik.p_WB[i].y() - p_WG.y(), -std::sqrt(std::max(ik.radicand[i], 0.0))) *
        inv_l;
    const Vector3 p_BC = ik.p_WC - ik.p_WB[i];
    phi_q.block<1, 3>(i, 0) = n.transpose();
    phi_q.block<1, 3>(i, 3) = n.cross(p_BC).transpose();
    n_z[i] = n.z();
  }
}

/// The matrix with its rotational columns divided by the joint radius s_2 (docs/model.md
/// "Singularities"): a rotation of 1 rad moves a joint by about s_2 mm.
Matrix6 unit_free(Matrix6 m, double s2) {
  m.rightCols<3>() /= s2;
  return m;
}

/// Jinv is defined where every bar reaches its rail and none is horizontal (n_z != 0).
bool jacobian_defined(const IkResult& ik) { return ik.intersects() && (ik.radicand.array() > 0.0).all(); }

/// Jinv = rows [n_i^T, (n_i x B_iC)^T] / (a_i^T n_i) with a_i^T n_i = -n_z: the thesis'
/// eq. 5.12 divides by it (its eq. 5.13 misprints a product).
Matrix6 jinv_from(const Matrix6& phi_q, const Vector6& n_z) { return (-n_z.cwiseInverse()).asDiagonal() * phi_q; }

}  // namespace

std::optional<Matrix6> inverse_jacobian(const Robot& robot, const IkResult& ik) {
  if (!jacobian_defined(ik)) return std::nullopt;
  Matrix6 phi_q;
  Vector6 n_z;
  constraint_matrices(robot, ik, phi_q, n_z);
  return jinv_from(phi_q, n_z);
}

std::optional<Matrix6> inverse_jacobian(const Robot& robot, const Pose& q) {
  return inverse_jacobian(robot, inverse_kinematics(robot, q));
}

std::optional<JacobianAnalysis> analyse_jacobian(const Robot& robot, const Pose& q) {
  return analyse_jacobian(robot, inverse_kinematics(robot, q));
}

std::optional<JacobianAnalysis> analyse_jacobian(const Robot& robot, const IkResult& ik) {
  if (!jacobian_defined(ik)) return std::nullopt;
  JacobianAnalysis a;
  constraint_matrices(robot, ik, a.phi_q, a.phi_lambda);
  a.jinv = jinv_from(a.phi_q, a.phi_lambda);
  a.det_phi_q = a.phi_q.determinant();
  const double s2 = robot.joint_radius();
  a.scaled_det_phi_q = a.det_phi_q / (s2 * s2 * s2);
  a.condition_number = condition_number(unit_free(a.jinv, s2));
  a.phi_q_condition_number = condition_number(unit_free(a.phi_q, s2));
  return a;
}

Matrix6 scaled_phi_q(const Robot& robot, const IkResult& ik) {
  Matrix6 phi_q;
  Vector6 n_z;
  constraint_matrices(robot, ik, phi_q, n_z);
  return unit_free(phi_q, robot.joint_radius());
}

double condition_number(const Matrix6& m) {
  const Vector6 sigma = Eigen::JacobiSVD<Matrix6>(m).singularValues();
  const double c = sigma[0] / sigma[5];
  return std::isfinite(c) ? c : std::numeric_limits<double>::infinity();
}

double phi_q_reciprocal_condition(const Robot& robot, const IkResult& ik) {
  const double r = Eigen::PartialPivLU<Matrix6>(scaled_phi_q(robot, ik)).rcond();
  return std::isfinite(r) ? r : 0.0;  // a NaN estimate comes from a singular factor
}

bool at_direct_singularity(const Robot& robot, const IkResult& ik) {
  const Matrix6 a = scaled_phi_q(robot, ik);
  // What phi_q_reciprocal_condition's estimate says, without it where a bound decides.
  return detail::lu_says_direct_singularity(a, Eigen::PartialPivLU<Matrix6>(a));
}

Matrix6 slider_height_derivative(const Matrix6& jinv, const Pose& q) {
  Matrix6 d;
  d.leftCols<3>() = -jinv.leftCols<3>();
  d.rightCols<3>() = -jinv.rightCols<3>() * angular_velocity_map(q);
  return d;
}

}  // namespace hexaglide
