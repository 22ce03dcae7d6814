#pragma once
/// The inverse kinematic Jacobian (thesis chapter 5) and the singularity matrices (chapter 7).
#include <optional>

#include "hexaglide/kinematics/inverse_kinematics.hpp"

namespace hexaglide {

/// The matrices of docs/model.md "The actuator coordinate and the Jacobian" at one pose.
/// n_i is the unit vector from slider i to joint B_i; the actuator's a_i points down the rail:
/// (0, 0, -1) for a vertical one, minus the rail's direction of docs/model.md "The machine as
/// built" for any.
struct JacobianAnalysis {
  /// The inverse Jacobian Jinv, printed as `Jac` (and the JSON key `jacobian`, docs/interface.md):
  /// lambda_dot = Jinv (v_C, omega_W); rows [n_i^T, (n_i x B_iC)^T] / (a_i^T n_i).
  Matrix6 jinv;
  /// Phi_q = rows [n_i^T, (n_i x B_iC)^T]; singular at direct singularities.
  Matrix6 phi_q;
  /// Diagonal of Phi_Lambda = -diag(a_i^T n_i): the rail's upward direction times n_i (n_i,z for
  /// a vertical rail); zero when a bar is perpendicular to its rail.
  Vector6 phi_lambda;
  /// det(Phi_q), raw (mm^3): what option 4 prints.
  double det_phi_q = 0.0;
  /// det(Phi_q) with its rotational columns divided by the joint radius s_2: unit-free
  /// (docs/model.md "Singularities": -2.204756 at the Fig. 5.2 pose).
  double scaled_det_phi_q = 0.0;
  /// 2-norm condition number of Jac with its rotational columns divided by
  /// Robot::joint_radius() (mm per rad), so that every column is unit-free (option 4's
  /// figure: 4.509585 at the Fig. 5.2 pose). +infinity when that matrix is singular.
  double condition_number = 0.0;
  /// 2-norm condition number of Phi_q scaled the same way: the closeness to a direct
  /// singularity (docs/model.md "Singularities"; unlike Jac's it stays bounded where a bar
  /// turns horizontal). +infinity at a direct singularity.
  double phi_q_condition_number = 0.0;
};

/// Above this 2-norm condition number of the scaled Phi_q a pose is close to a direct
/// singularity (option 4 warns): a slider error of 1 mm can move the platform by that many
/// times more than at a well-conditioned pose (the reference pose has 2.6; 99% of the
/// workspace at tilts up to 0.8 rad stays below about 130). The default of the robot file's
/// `max_condition_number`, which the commands use.
inline constexpr double kNearDirectSingularityCondition = LimitParameters{}.max_condition_number;

/// Below this reciprocal condition number of the scaled Phi_q a pose counts as a direct
/// singularity: solving with it would lose more than 10 of double's 16 digits.
inline constexpr double kDirectSingularityReciprocalCondition = 1e-10;

/// Jinv (printed `Jac`) at pose q, or nothing when a leg has no intersection, a bar is
/// horizontal (a_i^T n_i = 0: Jinv is undefined there) or q is not finite (NaN or infinite).
/// A matrix returned is always finite. No allocation; 1 kHz safe.
std::optional<Matrix6> inverse_jacobian(const Robot& robot, const Pose& q);

/// The same from an inverse-kinematics result already computed (avoids a second IK).
std::optional<Matrix6> inverse_jacobian(const Robot& robot, const IkResult& ik);

/// Jinv, Phi_q, Phi_Lambda, det(Phi_q) and the condition numbers at pose q, or nothing under
/// the conditions of inverse_jacobian. Every figure returned is finite except the condition
/// numbers, which are +infinity (never NaN) for a singular matrix.
std::optional<JacobianAnalysis> analyse_jacobian(const Robot& robot, const Pose& q);

/// The same from an inverse-kinematics result already computed.
std::optional<JacobianAnalysis> analyse_jacobian(const Robot& robot, const IkResult& ik);

/// Phi_q = rows [n_i^T, (n_i x B_iC)^T] at the pose of `ik` with its three rotational columns
/// divided by the joint radius s_2 (unit-free). Precondition: ik.intersects().
Matrix6 scaled_phi_q(const Robot& robot, const IkResult& ik);

/// 2-norm condition number of `m`, the largest over the smallest singular value, by the SVD:
/// its relative error is about 1e-16 times the condition number, where from the eigenvalues of
/// m^T m it would be 1e-16 times its square (no digit left from 1e8 on). +infinity (never NaN)
/// for a singular matrix or one whose singular values leave double's range. No allocation.
double condition_number(const Matrix6& m);

/// The condition number of scaled_phi_q: analyse_jacobian's phi_q_condition_number, in a
/// third of its time, for figures at every millisecond of a motion (the feasibility check).
/// From the extreme eigenvalues of the Gram matrix A^T A (Laguerre's iteration on its
/// tridiagonal form), whose rounding costs about 1e-16 times the square of the condition number
/// (relative; 1e-11 where two singular values coincide, as at the symmetric poses); above 1e4,
/// where that would pass 1e-8, by the SVD as analyse_jacobian. +infinity (never NaN) at a direct singularity.
/// Precondition: ik.intersects(). No allocation.
double phi_q_condition_number(const Robot& robot, const IkResult& ik);
/// An estimate (LU, 1-norm: cheap, no SVD) of the reciprocal condition number of
/// scaled_phi_q, in [0, 1]; 0 at a direct singularity, and 0 (never NaN) for the result of a
/// pose that is not finite. Compare it with kDirectSingularityReciprocalCondition.
/// Precondition: ik.intersects() (else the figure means nothing). No allocation.
double phi_q_reciprocal_condition(const Robot& robot, const IkResult& ik);

/// Whether the pose of `ik` is a direct singularity: exactly
/// `!(phi_q_reciprocal_condition(robot, ik) >= kDirectSingularityReciprocalCondition)`, in
/// about two thirds of its time where the pose is far from one (a rigorous bound on the
/// reciprocal condition from the LU factors decides without the estimate; BM_AtDirectSingularity
/// in tests/bench). Precondition:
/// ik.intersects(). No allocation; forward kinematics asks it at every iterate.
bool at_direct_singularity(const Robot& robot, const IkResult& ik);

/// d z / d q: derivative of the six slider heights with respect to the pose coordinates
/// (x, y, z, rx, ry, rz), = -Jinv * blockdiag(I, E(q)) since z_i = -lambda_i + const.
/// Precondition: `jinv` is inverse_jacobian at the same pose q.
Matrix6 slider_height_derivative(const Matrix6& jinv, const Pose& q);

}  // namespace hexaglide
