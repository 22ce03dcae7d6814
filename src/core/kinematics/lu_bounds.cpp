#include "lu_bounds.hpp"

#include <algorithm>
#include <cmath>

#include "hexaglide/jacobian.hpp"

namespace hexaglide::detail {

double inverse_l1_norm_bound(const Eigen::PartialPivLU<Matrix6>& lu) {
  const Matrix6& f = lu.matrixLU();  // U on and above the diagonal, L below (unit diagonal)
  // M(U)^T y = e, forward: y_i = (1 + sum_{j<i} |u_ji| y_j) / |u_ii|.
  Vector6 y;
  for (int i = 0; i < 6; ++i) {
    double s = 1.0;
    for (int j = 0; j < i; ++j) s += std::abs(f(j, i)) * y[j];
    y[i] = s / std::abs(f(i, i));
  }
  // M(L)^T w = y, backward: w_i = y_i + sum_{j>i} |l_ji| w_j; ||A^-1||_1 <= max_i w_i.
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

bool derivative_proves_regular(const Robot& robot, const IkResult& ik, const Pose& q,
                               const Eigen::PartialPivLU<Matrix6>& derivative_lu) {
  double inverse_n_z = 0.0, reach = 1.0;
  for (int i = 0; i < kLegs; ++i) {
    const double n_z = (ik.p_WB[i].z() - ik.z[i]) / robot.bar_length();
    inverse_n_z = std::max(inverse_n_z, 1.0 / std::abs(n_z));
    reach = std::max(reach, (ik.p_WC - ik.p_WB[i]).norm() / robot.joint_radius());
  }
  const double e_norm = std::max(1.0, angular_velocity_map(q).cwiseAbs().colwise().sum().maxCoeff());
  const double phi_norm = 6.0 * reach;  // >= ||Phi_q S||_1
  const double inverse_norm = e_norm * inverse_l1_norm_bound(derivative_lu) * inverse_n_z;  // >= ||(Phi_q S)^-1||_1
  // NaN (a horizontal bar, a zero pivot) compares false: the estimate decides.
  return phi_norm * inverse_norm * kBoundMargin * kDirectSingularityReciprocalCondition <= 1.0;
}

}  // namespace hexaglide::detail
