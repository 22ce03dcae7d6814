#include "hexaglide/jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

namespace hexaglide {

namespace {

/// Phi_q = rows [n_i^T, (n_i x B_iC)^T] and the diagonal n_i,z of Phi_Lambda, with n_i from
/// slider S_i = (G_x, G_y, z_i) to joint B_i (geometry.md).
void constraint_matrices(const Robot& robot, const IkResult& ik, Matrix6& phi_q, Vector6& n_z) {
  const double inv_l = 1.0 / robot.bar_length();
  for (int i = 0; i < kLegs; ++i) {
    const Vector3& p_WG = robot.rail_feet_W()[i];
    const Vector3 p_WS(p_WG.x(), p_WG.y(), ik.z[i]);
    const Vector3 n = (ik.p_WB[i] - p_WS) * inv_l;
    const Vector3 p_BC = ik.p_WC - ik.p_WB[i];
    phi_q.block<1, 3>(i, 0) = n.transpose();
    phi_q.block<1, 3>(i, 3) = n.cross(p_BC).transpose();
    n_z[i] = n.z();
  }
}

/// The matrix with its rotational columns divided by the joint radius s_2 (geometry.md
/// "Singularities"): a rotation of 1 rad moves a joint by about s_2 mm.
Matrix6 unit_free(Matrix6 m, double s2) {
  m.rightCols<3>() /= s2;
  return m;
}

/// 2-norm condition number, +infinity for a singular matrix (never NaN).
double condition_number(const Matrix6& m) {
  const Vector6 sigma = Eigen::JacobiSVD<Matrix6>(m).singularValues();
  if (!(sigma[5] > 0.0)) return std::numeric_limits<double>::infinity();
  return sigma[0] / sigma[5];
}

/// Jinv is defined where every bar reaches its rail and none is horizontal (n_z != 0).
bool jacobian_defined(const IkResult& ik) { return ik.intersects() && (ik.radicand.array() > 0.0).all(); }

/// Jinv = rows [n_i^T, (n_i x B_iC)^T] / (a_i^T n_i) with a_i^T n_i = -n_z: the thesis'
/// eq. 5.12 divides by it (its eq. 5.13 misprints a product).
Matrix6 jac_from(const Matrix6& phi_q, const Vector6& n_z) { return (-n_z.cwiseInverse()).asDiagonal() * phi_q; }

}  // namespace

std::optional<Matrix6> inverse_jacobian(const Robot& robot, const IkResult& ik) {
  if (!jacobian_defined(ik)) return std::nullopt;
  Matrix6 phi_q;
  Vector6 n_z;
  constraint_matrices(robot, ik, phi_q, n_z);
  return jac_from(phi_q, n_z);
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
  a.jac = jac_from(a.phi_q, a.phi_lambda);
  a.det_phi_q = a.phi_q.determinant();
  const double s2 = robot.joint_radius();
  a.scaled_det_phi_q = a.det_phi_q / (s2 * s2 * s2);
  a.condition_number = condition_number(unit_free(a.jac, s2));
  a.phi_q_condition_number = condition_number(unit_free(a.phi_q, s2));
  return a;
}

Matrix6 scaled_phi_q(const Robot& robot, const IkResult& ik) {
  Matrix6 phi_q;
  Vector6 n_z;
  constraint_matrices(robot, ik, phi_q, n_z);
  return unit_free(phi_q, robot.joint_radius());
}

double phi_q_reciprocal_condition(const Robot& robot, const IkResult& ik) {
  const double r = Eigen::PartialPivLU<Matrix6>(scaled_phi_q(robot, ik)).rcond();
  return std::isfinite(r) ? r : 0.0;  // a NaN estimate comes from a singular factor
}

namespace {

/// An upper bound of ||A^-1||_1 from the factors of P A = L U: |T^-1| <= M(T)^-1 entrywise for
/// a triangular T and its comparison matrix M(T) (|t_ii| on the diagonal, -|t_ij| off it;
/// Higham, Accuracy and Stability of Numerical Algorithms, 2002, Thm. 8.12), so ||A^-1||_1 =
/// ||U^-1 L^-1||_1 <= ||M(U)^-1 M(L)^-1||_1, the largest entry of w in M(L)^T w = y,
/// M(U)^T y = e (all entries >= 0). Two triangular solves; infinite or NaN for a zero or
/// non-finite pivot.
double inverse_l1_norm_bound(const Eigen::PartialPivLU<Matrix6>& lu) {
  const Matrix6& f = lu.matrixLU();  // U on and above the diagonal, L below (unit diagonal)
  Vector6 y;
  for (int i = 0; i < 6; ++i) {
    double s = 1.0;
    for (int j = 0; j < i; ++j) s += std::abs(f(j, i)) * y[j];
    y[i] = s / std::abs(f(i, i));
  }
  double largest = 0.0;
  Vector6 w;
  for (int i = 5; i >= 0; --i) {
    double s = y[i];
    for (int j = i + 1; j < 6; ++j) s += std::abs(f(j, i)) * w[j];
    w[i] = s;
    largest = std::max(largest, s);
  }
  return largest;
}

/// How far below the bound's reciprocal condition the threshold must be for the bound alone
/// to decide: room for the rounding of the bound and of the estimate it stands in for.
constexpr double kBoundMargin = 100.0;

}  // namespace

bool at_direct_singularity(const Robot& robot, const IkResult& ik) {
  const Matrix6 a = scaled_phi_q(robot, ik);
  const Eigen::PartialPivLU<Matrix6> lu(a);
  // rcond estimate >= true 1-norm reciprocal condition (the estimate of ||A^-1||_1 is a lower
  // bound of it) >= 1 / (||A||_1 * bound): far above the threshold, no estimate is needed.
  const double norm = a.cwiseAbs().colwise().sum().maxCoeff();
  if (norm * inverse_l1_norm_bound(lu) * kBoundMargin * kDirectSingularityReciprocalCondition <= 1.0) return false;
  const double r = lu.rcond();  // what phi_q_reciprocal_condition computes
  return !((std::isfinite(r) ? r : 0.0) >= kDirectSingularityReciprocalCondition);
}

Matrix6 slider_height_derivative(const Matrix6& jac, const Pose& q) {
  Matrix6 d;
  d.leftCols<3>() = -jac.leftCols<3>();
  d.rightCols<3>() = -jac.rightCols<3>() * angular_velocity_map(q);
  return d;
}

}  // namespace hexaglide
