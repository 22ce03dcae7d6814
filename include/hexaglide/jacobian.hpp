#pragma once
/// The inverse kinematic Jacobian (thesis chapter 5) and the singularity matrices (chapter 7).
#include <optional>

#include "hexaglide/inverse_kinematics.hpp"

namespace hexaglide {

/// The matrices of geometry.md "The actuator coordinate and the Jacobian" at one pose.
/// n_i is the unit vector from slider i to joint B_i; a_i = (0, 0, -1) points down the rail.
struct JacobianAnalysis {
  /// Jinv, printed as `Jac`: lambda_dot = Jinv (v_C, omega_W); rows [n_i^T, (n_i x B_iC)^T] / (a_i^T n_i).
  Matrix6 jac;
  /// Phi_q = rows [n_i^T, (n_i x B_iC)^T]; singular at direct singularities.
  Matrix6 phi_q;
  /// Diagonal of Phi_Lambda = -diag(a_i^T n_i) = diag(n_i,z); zero when a bar is horizontal.
  Vector6 phi_lambda;
  double det_phi_q = 0.0;
  /// 2-norm condition number of Jac with its rotational columns divided by
  /// Robot::joint_radius() (mm per rad), so that every column is unit-free.
  double condition_number = 0.0;
};

/// Jinv (`Jac`) at pose q, or nothing when a leg has no intersection or a bar is horizontal
/// (a_i^T n_i = 0: Jinv is undefined there). No allocation; 1 kHz safe.
std::optional<Matrix6> inverse_jacobian(const Robot& robot, const Pose& q);

/// The same from an inverse-kinematics result already computed (avoids a second IK).
std::optional<Matrix6> inverse_jacobian(const Robot& robot, const IkResult& ik);

/// Jac, Phi_q, Phi_Lambda, det(Phi_q) and the condition number at pose q, or nothing under the
/// conditions of inverse_jacobian.
std::optional<JacobianAnalysis> analyse_jacobian(const Robot& robot, const Pose& q);

/// The same from an inverse-kinematics result already computed.
std::optional<JacobianAnalysis> analyse_jacobian(const Robot& robot, const IkResult& ik);

/// d z / d q: derivative of the six slider heights with respect to the pose coordinates
/// (x, y, z, rx, ry, rz), = -Jinv * blockdiag(I, E(q)) since z_i = -lambda_i + const.
/// Precondition: the Jinv of the same pose.
Matrix6 slider_height_derivative(const Matrix6& jac, const Pose& q);

}  // namespace hexaglide
