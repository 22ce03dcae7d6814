#pragma once
/// Jinv^T tau = sigma at one pose, factored once for any number of wrenches (the actuator
/// forces of one wrench, platform_dynamics.hpp; a regressor's columns, regressor.hpp).
#include <Eigen/LU>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide::detail {

class ActuatorWrenchSolver {
 public:
  /// Factors at the pose of `ik` with its Jinv; false where Phi_q is (numerically) singular,
  /// judged as at_direct_singularity judges it. No allocation.
  bool factor(const Robot& robot, const IkResult& ik, const Matrix6& jinv);

  /// tau for each column of sigma (N, N mm). Precondition: factor returned true.
  template <int Cols>
  Eigen::Matrix<double, 6, Cols> forces(const Eigen::Matrix<double, 6, Cols>& sigma) const {
    // Jinv = D Phi_q with D = diag(1 / a_i^T n_i), and Phi_q = Phi_s C with Phi_s the scaled
    // Phi_q (rotational columns / s_2, docs/model.md) and C = diag(1, 1, 1, s_2, s_2, s_2). So
    // Jinv^T tau = sigma is Phi_s^T (D tau) = C^-1 sigma.
    Eigen::Matrix<double, 6, Cols> rhs = sigma;
    rhs.template bottomRows<3>() /= s2_;
    Eigen::Matrix<double, 6, Cols> d_tau = lu_.transpose().solve(rhs);
    return a_n_.asDiagonal() * d_tau;
  }

 private:
  double s2_ = 1.0;
  Vector6 a_n_ = Vector6::Ones();  ///< a_i^T n_i = sqrt(radicand) / l_i, minus the rail's direction's
  Eigen::PartialPivLU<Matrix6> lu_;
};

}  // namespace hexaglide::detail
