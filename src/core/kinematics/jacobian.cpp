#include "hexaglide/kinematics/jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "lu_bounds.hpp"

namespace hexaglide {

namespace {

/// Phi_q = rows [n_i^T, (n_i x B_iC)^T] and the diagonal a_i^T n_i of Phi_Lambda (a_i the rail's
/// upward direction; n_i,z for a vertical rail), with n_i from slider S_i to joint B_i
/// (docs/model.md "The machine as built").
void constraint_matrices(const Robot& robot, const IkResult& ik, Matrix6& phi_q, Vector6& a_n) {
  for (int i = 0; i < kLegs; ++i) {
    const Leg& leg = robot.leg(i);
    const Vector3& a = leg.rail_direction_W;
    const double inv_l = 1.0 / leg.bar_length;
    // B - S = d_perp - sqrt(radicand) a with d = B - P and d_perp its part across the rail
    // (eq. 4.4 generalised), taken from the radicand rather than by subtracting two points:
    // a^T n = -sqrt(radicand) / l is then nonzero whenever the radicand is positive, however
    // small, and Jinv stays finite wherever it is defined. For a vertical rail d_perp =
    // (B_x - G_x, B_y - G_y, 0) to the last bit.
    const Vector3 d = ik.p_WB[i] - leg.rail_point_W;
    const double root = std::sqrt(std::max(ik.radicand[i], 0.0));
    const Vector3 n =
        leg.vertical ? Vector3(Vector3(d.x(), d.y(), -root) * inv_l) : Vector3((d - a.dot(d) * a - root * a) * inv_l);
    const Vector3 p_BC = ik.p_WC - ik.p_WB[i];
    phi_q.block<1, 3>(i, 0) = n.transpose();
    phi_q.block<1, 3>(i, 3) = n.cross(p_BC).transpose();
    a_n[i] = -root * inv_l;
  }
}

/// The matrix with its rotational columns divided by the joint radius s_2 (docs/model.md
/// "Singularities"): a rotation of 1 rad moves a joint by about s_2 mm.
Matrix6 unit_free(Matrix6 m, double s2) {
  m.rightCols<3>() /= s2;
  return m;
}

/// Jinv is defined where every bar reaches its rail and none is perpendicular to it (a^T n != 0).
bool jacobian_defined(const IkResult& ik) { return ik.intersects() && (ik.radicand.array() > 0.0).all(); }

/// Jinv = rows [n_i^T, (n_i x B_iC)^T] / (a_i^T n_i) with the actuator's direction a_i = -rail's:
/// the thesis' eq. 5.12 divides by it (its eq. 5.13 misprints a product).
Matrix6 jinv_from(const Matrix6& phi_q, const Vector6& a_n) { return (-a_n.cwiseInverse()).asDiagonal() * phi_q; }

}  // namespace

std::optional<Matrix6> inverse_jacobian(const Robot& robot, const IkResult& ik) {
  if (!jacobian_defined(ik)) return std::nullopt;
  Matrix6 phi_q;
  Vector6 a_n;
  constraint_matrices(robot, ik, phi_q, a_n);
  return jinv_from(phi_q, a_n);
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
  Vector6 a_n;
  constraint_matrices(robot, ik, phi_q, a_n);
  return unit_free(phi_q, robot.joint_radius());
}

double condition_number(const Matrix6& m) {
  const Vector6 sigma = Eigen::JacobiSVD<Matrix6>(m).singularValues();
  const double c = sigma[0] / sigma[5];
  return std::isfinite(c) ? c : std::numeric_limits<double>::infinity();
}

namespace {

/// p(x) = det(T - x I) and its first two derivatives for the symmetric tridiagonal block
/// rows first..last-1 of T, with diagonal d and squared off-diagonal e2 (the three-term
/// recurrence of its leading minors).
void tridiagonal_characteristic(const Vector6& d, const Eigen::Matrix<double, 5, 1>& e2, int first, int last, double x,
                                double& p, double& dp, double& ddp) {
  double p0 = 1.0, p1 = d[first] - x, q0 = 0.0, q1 = -1.0, r0 = 0.0, r1 = 0.0;
  for (int k = first + 1; k < last; ++k) {
    const double a = d[k] - x;
    const double p2 = a * p1 - e2[k - 1] * p0;
    const double q2 = a * q1 - p1 - e2[k - 1] * q0;
    const double r2 = a * r1 - 2.0 * q1 - e2[k - 1] * r0;
    p0 = p1, p1 = p2, q0 = q1, q1 = q2, r0 = r1, r1 = r2;
  }
  p = p1, dp = q1, ddp = r1;
}

/// The eigenvalue of the block nearest x from outside its spectrum, by Laguerre's iteration:
/// for a polynomial whose roots are all real it converges monotonically from any start beyond
/// them, cubically to a simple root (Wilkinson, The Algebraic Eigenvalue Problem, 1965, 7.10).
/// An unreduced block (no zero off-diagonal) has simple eigenvalues only.
double extreme_eigenvalue(const Vector6& d, const Eigen::Matrix<double, 5, 1>& e2, int first, int last, double x) {
  const double n = last - first;
  if (n == 1) return d[first];
  for (int iteration = 0; iteration < 60; ++iteration) {
    double p, dp, ddp;
    tridiagonal_characteristic(d, e2, first, last, x, p, dp, ddp);
    if (p == 0.0) break;
    const double g = dp / p, h = g * g - ddp / p;
    const double root = std::sqrt(std::max(0.0, (n - 1.0) * (n * h - g * g)));
    const double denominator = std::abs(g + root) > std::abs(g - root) ? g + root : g - root;
    if (denominator == 0.0) break;
    const double step = n / denominator;
    x -= step;
    // The error after a step of e is about e^3: past 1e-6 it is below rounding.
    if (!(std::abs(step) > 1e-6 * std::abs(x))) break;
  }
  return x;
}

/// The diagonal d and sub-diagonal e of a tridiagonal matrix similar to the symmetric g, by
/// Householder reflections (Golub and Van Loan, Matrix Computations, 4th ed., algorithm
/// 8.3.1), written out for 6 x 6: a third of Eigen's general Tridiagonalization's time.
void tridiagonalise(Matrix6 g, Vector6& d, Eigen::Matrix<double, 5, 1>& e) {
  for (int k = 0; k < 4; ++k) {
    const int m = 5 - k;  // rows below the diagonal in column k
    Vector6 v = Vector6::Zero();
    double sigma = 0.0;
    for (int i = 1; i < m; ++i) sigma += g(k + 1 + i, k) * g(k + 1 + i, k);
    const double x0 = g(k + 1, k);
    if (sigma == 0.0) {
      e[k] = x0;
      continue;
    }
    const double norm = std::sqrt(x0 * x0 + sigma);
    const double v0 = x0 <= 0.0 ? x0 - norm : -sigma / (x0 + norm);
    const double beta = 2.0 * v0 * v0 / (sigma + v0 * v0);
    v[0] = 1.0;
    for (int i = 1; i < m; ++i) v[i] = g(k + 1 + i, k) / v0;
    // p = beta A v and w = p - (beta p.v / 2) v on the trailing block; A -= v w^T + w v^T.
    Vector6 w = Vector6::Zero();
    for (int i = 0; i < m; ++i) {
      double sum = 0.0;
      for (int j = 0; j < m; ++j) sum += g(k + 1 + i, k + 1 + j) * v[j];
      w[i] = beta * sum;
    }
    double pv = 0.0;
    for (int i = 0; i < m; ++i) pv += w[i] * v[i];
    for (int i = 0; i < m; ++i) w[i] -= 0.5 * beta * pv * v[i];
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) g(k + 1 + i, k + 1 + j) -= v[i] * w[j] + w[i] * v[j];
    e[k] = norm;
  }
  e[4] = g(5, 4);
  d = g.diagonal();
}

}  // namespace

double phi_q_condition_number(const Robot& robot, const IkResult& ik) {
  const Matrix6 a = scaled_phi_q(robot, ik);
  // sigma_max / sigma_min = sqrt(lambda_max / lambda_min) of the Gram matrix A^T A, reduced to
  // a tridiagonal T (Householder), whose extreme eigenvalues Laguerre's iteration finds from
  // outside the spectrum.
  Vector6 d;
  Eigen::Matrix<double, 5, 1> e;
  tridiagonalise(a.transpose() * a, d, e);
  const Eigen::Matrix<double, 5, 1> e2 = e.cwiseAbs2();
  // Split where an off-diagonal is negligible (coinciding singular values, at the symmetric
  // poses, make one): each block's extreme eigenvalues are simple roots, where Laguerre's
  // iteration is cubic; from its Gershgorin bounds above and below (0 at the least: the Gram
  // matrix is positive semi-definite).
  double largest = 0.0, smallest = std::numeric_limits<double>::infinity();
  for (int first = 0; first < 6;) {
    int last = first + 1;
    while (last < 6 && std::abs(e[last - 1]) > 1e-15 * (std::abs(d[last - 1]) + std::abs(d[last]))) ++last;
    double above = 0.0, below = std::numeric_limits<double>::infinity();
    for (int i = first; i < last; ++i) {
      const double radius = (i > first ? std::abs(e[i - 1]) : 0.0) + (i + 1 < last ? std::abs(e[i]) : 0.0);
      above = std::max(above, d[i] + radius);
      below = std::min(below, d[i] - radius);
    }
    largest = std::max(largest, extreme_eigenvalue(d, e2, first, last, above));
    smallest = std::min(smallest, extreme_eigenvalue(d, e2, first, last, std::max(0.0, below)));
    first = last;
  }
  constexpr double kGramLimit = 1e4;
  if (smallest > 0.0) {
    const double c = std::sqrt(largest / smallest);
    if (c <= kGramLimit) return c;
  }
  return condition_number(a);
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
