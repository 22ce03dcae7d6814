// Offline LQR design for the ball controller: lqr.hpp.
#include "hexaglide/ball/lqr.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace hexaglide {

DiscreteLqr design_discrete_lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  // Structure-preserving doubling (Chu, Fan & Lin, Linear Algebra Appl. 396, 2005):
  // A_k+1 = A_k W^-1 A_k, G_k+1 = G_k + A_k W^-1 G_k A_k^T, H_k+1 = H_k + A_k^T H_k W^-1 A_k
  // with W = I + G_k H_k; H_k converges quadratically to the Riccati solution.
  Eigen::MatrixXd Ak = A;
  Eigen::MatrixXd G = B * R.ldlt().solve(B.transpose());
  Eigen::MatrixXd H = Q;
  DiscreteLqr out;
  for (out.iterations = 1; out.iterations <= 100; ++out.iterations) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + G * H);
    const Eigen::MatrixXd WA = W.solve(Ak);
    const Eigen::MatrixXd WG = W.solve(G);
    const Eigen::MatrixXd H_next = H + Ak.transpose() * H * WA;
    G = G + Ak * WG * Ak.transpose();
    G = 0.5 * (G + G.transpose()).eval();
    Ak = Ak * WA;
    const double change = (H_next - H).cwiseAbs().maxCoeff();
    H = 0.5 * (H_next + H_next.transpose());
    if (change <= 1e-13 * H.cwiseAbs().maxCoeff()) break;
  }
  out.P = H;
  const Eigen::MatrixXd S = R + B.transpose() * H * B;
  out.K = S.ldlt().solve(B.transpose() * H * A);
  const Eigen::MatrixXd dare = A.transpose() * H * A - A.transpose() * H * B * out.K + Q - H;
  out.residual = dare.cwiseAbs().maxCoeff() / H.cwiseAbs().maxCoeff();
  return out;
}

AxisModel discrete_axis_model(double b, double l, double tick) {
  // Continuous chain (B10 plus the integral): i' = p, p' = v, v' = b theta - l u, theta' = w, w' = u.
  Eigen::Matrix<double, 5, 5> Ac = Eigen::Matrix<double, 5, 5>::Zero();
  Ac(0, 1) = 1;
  Ac(1, 2) = 1;
  Ac(2, 3) = b;
  Ac(3, 4) = 1;
  Eigen::Matrix<double, 5, 1> Bc;
  Bc << 0, 0, -l, 0, 1;
  // Ac is nilpotent (Ac^5 = 0): the exponential series ends, so the discretisation is exact.
  AxisModel m;
  Eigen::Matrix<double, 5, 5> term = Eigen::Matrix<double, 5, 5>::Identity();  // Ac^j tick^j / j!
  Eigen::Matrix<double, 5, 5> integral = Eigen::Matrix<double, 5, 5>::Zero();  // sum Ac^j tick^(j+1) / (j+1)!
  m.A.setZero();
  for (int j = 0; j < 5; ++j) {
    m.A += term;
    integral += term * (tick / (j + 1));
    term = (term * Ac * (tick / (j + 1))).eval();
  }
  m.B = integral * Bc;
  return m;
}

}  // namespace hexaglide
