#include "lu_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hexaglide/kinematics/jacobian.hpp"

namespace hexaglide::detail {

bool lu_says_direct_singularity(const Matrix6& a, const Eigen::PartialPivLU<Matrix6>& lu) {
  const double norm = a.cwiseAbs().colwise().sum().maxCoeff();
  if (norm * inverse_l1_norm_bound(lu) * kBoundMargin * kDirectSingularityReciprocalCondition <= 1.0) return false;
  const double r = lu.rcond();
  return !((std::isfinite(r) ? r : 0.0) >= kDirectSingularityReciprocalCondition);
}

double inverse_l1_norm_bound(const Eigen::PartialPivLU<Matrix6>& lu) {
  // U on and above the diagonal, L below (unit diagonal), all as magnitudes.
  const Matrix6 f = lu.matrixLU().cwiseAbs();
  // The pivots' reciprocals first: six independent divisions instead of a chain of them.
  const Vector6 inverse_pivot = f.diagonal().cwiseInverse();
  // M(U)^T y = e, forward: y_i = (1 + sum_{j<i} |u_ji| y_j) / |u_ii|.
  Vector6 y;
  for (int i = 0; i < 6; ++i) {
    double s = 1.0;
    for (int j = 0; j < i; ++j) s += f(j, i) * y[j];
    y[i] = s * inverse_pivot[i];
  }
  // M(L)^T w = y, backward: w_i = y_i + sum_{j>i} |l_ji| w_j; ||A^-1||_1 <= max_i w_i.
  Vector6 w;
  for (int i = 5; i >= 0; --i) {
    double s = y[i];
    for (int j = i + 1; j < 6; ++j) s += f(j, i) * w[j];
    w[i] = s;
  }
  return w.maxCoeff();
}

bool derivative_proves_regular(const Robot& robot, const IkResult& ik,
                               const Eigen::PartialPivLU<Matrix6>& derivative_lu) {
  double inverse_n_z = 0.0, max_reach_sq = 0.0;
  for (int i = 0; i < kLegs; ++i) {
    // |a_i^T n_i| l_i = sqrt(radicand) (jacobian.cpp), the bar's extent along its rail.
    inverse_n_z = std::max(inverse_n_z, robot.bar_length(i) / std::sqrt(std::max(ik.radicand[i], 0.0)));
    max_reach_sq = std::max(max_reach_sq, robot.joints_P()[i].squaredNorm());  // |p_BC|^2
  }
  const double phi_norm = 6.0 * std::max(1.0, std::sqrt(max_reach_sq) / robot.joint_radius());  // >= ||Phi_q S||_1
  // The columns of E are unit vectors (x, Rx y, Rx Ry z), so ||blockdiag(I, E)||_1 <= sqrt(3).
  const double inverse_norm =
      std::sqrt(3.0) * inverse_l1_norm_bound(derivative_lu) * inverse_n_z;  // >= ||(Phi_q S)^-1||_1
  // NaN (a zero pivot) compares false: the estimate decides. A horizontal bar (a zero radicand)
  // makes the product infinite: the same.
  return phi_norm * inverse_norm * kBoundMargin * kDirectSingularityReciprocalCondition <= 1.0;
}

}  // namespace hexaglide::detail
