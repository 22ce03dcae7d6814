#include "calibration/identifiability.hpp"

#include <algorithm>
#include <cmath>

namespace hexaglide::calibration_detail {
namespace {

/// The right singular vectors and singular values of A (tall) through its QR's R: the same as
/// A's, from a square matrix of the unknowns' size (the SVD of a 600 x 48 Jacobian costs ten
/// times that of its 48 x 48 factor).
Eigen::JacobiSVD<Eigen::MatrixXd> svd_of(const Eigen::MatrixXd& A) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
  const Eigen::Index n = A.cols();
  const Eigen::Index rows = std::min(A.rows(), n);
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n, n);
  R.topRows(rows) = qr.matrixQR().topRows(rows).triangularView<Eigen::Upper>();
  return Eigen::JacobiSVD<Eigen::MatrixXd>(R, Eigen::ComputeFullV);
}

}  // namespace

Identifiability analyse_identifiability(const Eigen::MatrixXd& J, const Eigen::VectorXd& prior_weight,
                                        double relative_threshold) {
  Identifiability out;
  const Eigen::Index n = J.cols();
  out.column_scale = J.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < n; ++j)
    if (!(out.column_scale[j] > 0.0)) out.column_scale[j] = 1.0;
  const Eigen::MatrixXd Js = J * out.column_scale.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd = svd_of(Js);
  const Eigen::VectorXd& sigma = svd.singularValues();
  if (n == 0) return out;
  const double largest = sigma.size() > 0 ? sigma[0] : 0.0;
  const Eigen::VectorXd scaled_prior = prior_weight.cwiseQuotient(out.column_scale);
  double smallest_kept = largest;
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::VectorXd v = svd.matrixV().col(k);
    const double prior_along = scaled_prior.cwiseProduct(v).norm();
    const bool null = !(sigma[k] >= relative_threshold * largest) || (prior_along > 0.0 && sigma[k] < prior_along);
    if (null)
      out.null_combinations.push_back({v, largest > 0.0 ? sigma[k] / largest : 0.0});
    else
      smallest_kept = std::min(smallest_kept, sigma[k]);
  }
  out.condition_number = smallest_kept > 0.0 ? largest / smallest_kept : INFINITY;
  const Eigen::Index rank = n - static_cast<Eigen::Index>(out.null_combinations.size());
  if (out.null_combinations.empty()) {
    for (Eigen::Index j = 0; j < n; ++j) out.free.push_back(static_cast<int>(j));
    return out;
  }
  // The unknowns to keep: the rank-revealing QR's first pivots, the most independent columns
  // once the others are fixed (each null combination then has a fixed unknown in it).
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Js);
  for (Eigen::Index k = 0; k < rank; ++k) out.free.push_back(static_cast<int>(qr.colsPermutation().indices()[k]));
  std::sort(out.free.begin(), out.free.end());
  return out;
}

Eigen::MatrixXd free_covariance(const Eigen::MatrixXd& J, const Eigen::VectorXd& prior_weight,
                                const Identifiability& analysis, double s2) {
  const Eigen::Index n = J.cols();
  const Eigen::Index f = static_cast<Eigen::Index>(analysis.free.size());
  if (f == 0) return Eigen::MatrixXd::Zero(n, n);  // nothing fitted, nothing uncertain
  Eigen::MatrixXd A(J.rows() + f, f);
  A.bottomRows(f).setZero();
  for (Eigen::Index c = 0; c < f; ++c) {
    const int j = analysis.free[static_cast<std::size_t>(c)];
    A.col(c).head(J.rows()) = J.col(j) / analysis.column_scale[j];
    A(J.rows() + c, c) = prior_weight[j] / analysis.column_scale[j];
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd = svd_of(A);
  const Eigen::MatrixXd V = svd.matrixV();
  const Eigen::VectorXd inv2 = svd.singularValues().array().square().inverse();
  const Eigen::MatrixXd scaled = V * inv2.asDiagonal() * V.transpose();
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index a = 0; a < f; ++a)
    for (Eigen::Index b = 0; b < f; ++b) {
      const int ja = analysis.free[static_cast<std::size_t>(a)], jb = analysis.free[static_cast<std::size_t>(b)];
      cov(ja, jb) = s2 * scaled(a, b) / (analysis.column_scale[ja] * analysis.column_scale[jb]);
    }
  return cov;
}

}  // namespace hexaglide::calibration_detail
