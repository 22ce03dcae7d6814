#pragma once
/// The offline design of the ball controller's gain: the discrete LQR by the doubling
/// algorithm, and the per-axis model B10 (docs/ball_model.md) discretised over one tick.
/// Design time only: allocates.
#include <Eigen/Core>

namespace hexaglide {

/// A discrete LQR design: gain K (u = -K x), the Riccati solution P and how it was found.
struct DiscreteLqr {
  Eigen::MatrixXd K;
  Eigen::MatrixXd P;
  int iterations = 0;     ///< doubling steps taken
  double residual = 0.0;  ///< max |DARE(P)| / max |P|
};

/// The infinite-horizon discrete LQR of x' = A x + B u with cost sum x^T Q x + u^T R u: the
/// discrete algebraic Riccati equation P = A^T P A - A^T P B (R + B^T P B)^-1 B^T P A + Q
/// solved by the structure-preserving doubling iteration (quadratic convergence; a plain
/// Riccati iteration needs tens of thousands of steps at 1 kHz). Design time only: allocates.
/// Preconditions: (A, B) stabilisable, Q >= 0, R > 0.
DiscreteLqr design_discrete_lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                const Eigen::MatrixXd& R);

/// The per-axis model B10 with the integral state, discretised exactly over one tick (zero-order
/// hold on the tilt acceleration): states (integral, p, v, theta, theta_dot), input theta_ddot.
struct AxisModel {
  Eigen::Matrix<double, 5, 5> A;
  Eigen::Matrix<double, 5, 1> B;
};
AxisModel discrete_axis_model(double b, double l, double tick);

}  // namespace hexaglide
