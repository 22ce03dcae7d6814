#pragma once
// Rigorous bounds from LU factors (internal to the core): how far a matrix is from singular,
// known without the reciprocal-condition estimate where it is far from it.
#include <Eigen/LU>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/model/robot.hpp"
#include "hexaglide/model/types.hpp"

namespace hexaglide::detail {

/// An upper bound of ||A^-1||_1 from the factors of P A = L U: |T^-1| <= M(T)^-1 entrywise for
/// a triangular T and its comparison matrix M(T) (|t_ii| on the diagonal, -|t_ij| off it;
/// Higham, Accuracy and Stability of Numerical Algorithms, 2002, Thm. 8.12), so ||A^-1||_1 =
/// ||U^-1 L^-1||_1 <= ||M(U)^-1 M(L)^-1||_1: two triangular solves. Infinite or NaN for a zero
/// or non-finite pivot. No allocation.
double inverse_l1_norm_bound(const Eigen::PartialPivLU<Matrix6>& lu);

/// How far below a bound's reciprocal condition the threshold must be for the bound alone to
/// decide that a matrix is regular: room for the rounding of the bound and of the estimate it
/// stands in for.
inline constexpr double kBoundMargin = 100.0;

/// Whether `a`, factored as `lu`, counts as a direct singularity: its reciprocal-condition
/// estimate (lu.rcond(), 1-norm) below kDirectSingularityReciprocalCondition, a non-finite
/// estimate included. Far from a singularity the bound 1 / (||A||_1 inverse_l1_norm_bound)
/// decides without the estimate (the estimate of ||A^-1||_1 is a lower bound of it, so the
/// estimated reciprocal condition is at least the bound's): about a third of a solve's time.
bool lu_says_direct_singularity(const Matrix6& a, const Eigen::PartialPivLU<Matrix6>& lu);

/// Whether the LU of the analytic derivative dz/dq at `ik` (slider_height_derivative of its
/// Jinv, rotational columns divided by s_2) proves the pose far from a direct singularity, so
/// that at_direct_singularity(robot, ik) is false: dz/dq = diag(1/n_z) Phi_q blockdiag(I, E),
/// so with the scaling S (1/s_2 on the rotational columns) (Phi_q S)^-1 = blockdiag(I, E)
/// (dz/dq S)^-1 diag(1/n_z), the columns of E are unit vectors, and every entry of Phi_q S
/// is at most max(1, |p_BC| / s_2) (rows [n^T, (n x p_BC)^T] with |n| = 1, |p_BC| = |p_PB|). False (ask the estimate)
/// near a singularity or for a horizontal bar. Forward kinematics saves the LU of Phi_q with it at every iterate.
bool derivative_proves_regular(const Robot& robot, const IkResult& ik,
                               const Eigen::PartialPivLU<Matrix6>& derivative_lu);

}  // namespace hexaglide::detail
