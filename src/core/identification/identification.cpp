#include "hexaglide/identification/identification.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <variant>

#include <Eigen/QR>
#include <Eigen/SVD>

#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/identification/regressor.hpp"
#include "model/message_text.hpp"

namespace hexaglide {
namespace {

using detail::short_text;
using Eigen::MatrixXd;
using Eigen::VectorXd;

/// Each leg's rows of the stacked regressor reduced by a QR, W_i = Q_i R_i: everything the
/// solves need (docs/model.md "Identification": the stacked regressor's Gram matrix, the
/// projections of the forces and their norms), so that the log's rows are factored once.
struct ReducedRegressor {
  std::array<MatrixXd, kLegs> R;      ///< p x p
  std::array<VectorXd, kLegs> Qty;    ///< Q_i^T y_i
  Vector6 y_norm2 = Vector6::Zero();  ///< |y_i|^2
  VectorXd column_norm;               ///< of the stacked W's columns
  int samples = 0;
};

/// The reduction of `forces` (minus the held parameters' share) on the factored regressor.
ReducedRegressor reduced(const FactoredRegressor& f, std::span<const Vector6> forces) {
  const int n = f.samples, p = static_cast<int>(f.parameters.size()), m = std::min(n, p);
  ReducedRegressor out;
  out.samples = n;
  out.column_norm = f.column_norm;
  VectorXd y(n);
  for (int i = 0; i < kLegs; ++i) {
    for (int k = 0; k < n; ++k)
      y[k] = forces[static_cast<std::size_t>(k)][i] - f.held_forces[static_cast<std::size_t>(k)][i];
    out.y_norm2[i] = y.squaredNorm();
    const Eigen::HouseholderQR<MatrixXd>& qr = f.legs[static_cast<std::size_t>(i)];
    out.R[i] = MatrixXd::Zero(p, p);
    out.R[i].topRows(m) = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();
    y.applyOnTheLeft(qr.householderQ().transpose());
    out.Qty[i] = VectorXd::Zero(p);
    out.Qty[i].head(m) = y.head(m);
  }
  return out;
}

/// The stacked reduced system [R_i / sigma_i] x = [Q_i^T y_i / sigma_i] (6 p rows).
std::pair<MatrixXd, VectorXd> stacked(const ReducedRegressor& r, const Vector6& sigma) {
  const int p = static_cast<int>(r.column_norm.size());
  MatrixXd A(kLegs * p, p);
  VectorXd b(kLegs * p);
  for (int i = 0; i < kLegs; ++i) {
    A.middleRows(i * p, p) = r.R[i] / sigma[i];
    b.segment(i * p, p) = r.Qty[i] / sigma[i];
  }
  return {A, b};
}

/// The base columns: QR of the column-scaled stacked regressor with the pivot taken, at each
/// step, as the first column in catalogue order that has more than `threshold` of its length
/// outside the span of those before it (docs/model.md "Identification": so that a combination
/// is named after its platform or slider parameter, as derived by hand, rather than after
/// whichever column rounding makes longest). Returns the base columns in order.
std::vector<int> base_columns(const MatrixXd& A_scaled, double threshold) {
  const int p = static_cast<int>(A_scaled.cols());
  std::vector<int> base;
  MatrixXd basis(A_scaled.rows(), 0);
  for (int c = 0; c < p; ++c) {
    const double length = A_scaled.col(c).norm();
    if (length == 0.0) continue;
    VectorXd rest = A_scaled.col(c);
    // Twice, for orthogonality to rounding (Gram-Schmidt reorthogonalised).
    for (int pass = 0; pass < 2; ++pass) rest -= basis * (basis.transpose() * rest);
    if (rest.norm() <= threshold * length) continue;
    basis.conservativeResize(Eigen::NoChange, basis.cols() + 1);
    basis.col(basis.cols() - 1) = rest / rest.norm();
    base.push_back(c);
  }
  return base;
}

IdentificationResult failed(IdentificationResult& out, IdentificationStatus status, std::string message, int sample) {
  out.status = status;
  out.message = std::move(message);
  out.sample = sample;
  return out;
}

MatrixXd columns_of(const MatrixXd& A, const std::vector<int>& cols) {
  MatrixXd S(A.rows(), static_cast<int>(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k) S.col(static_cast<int>(k)) = A.col(cols[k]);
  return S;
}

/// The base of the ordinary (unit-weight) stacked regressor with its columns scaled to unit
/// length (a column that moves nothing keeps scale 1 and is never a base column).
struct ScaledBase {
  VectorXd scale;
  MatrixXd A_scaled;
  std::vector<int> base, dependent;
  double condition_number = 0.0;  ///< of the scaled base columns
};

ScaledBase scaled_base(const ReducedRegressor& r, double threshold) {
  ScaledBase out;
  const int p = static_cast<int>(r.column_norm.size());
  out.scale = r.column_norm;
  for (int c = 0; c < p; ++c) out.scale[c] = out.scale[c] > 0.0 ? out.scale[c] : 1.0;
  out.A_scaled = stacked(r, Vector6::Ones()).first * out.scale.cwiseInverse().asDiagonal();
  out.base = base_columns(out.A_scaled, threshold);
  for (int c = 0, k = 0; c < p; ++c) {
    if (k < static_cast<int>(out.base.size()) && out.base[static_cast<std::size_t>(k)] == c)
      ++k;
    else
      out.dependent.push_back(c);
  }
  if (out.base.empty()) return out;
  const Eigen::JacobiSVD<MatrixXd> svd(columns_of(out.A_scaled, out.base));
  out.condition_number = svd.singularValues()[0] / svd.singularValues()[svd.singularValues().size() - 1];
  return out;
}

std::string combination_name(const std::vector<std::pair<int, double>>& terms) {
  std::string name = dynamic_parameter_name(terms.front().first);
  for (std::size_t k = 1; k < terms.size(); ++k) {
    const double w = terms[k].second;
    name += w < 0.0 ? " - " : " + ";
    if (std::abs(std::abs(w) - 1.0) > 1e-9) name += short_text(std::abs(w)) + " ";
    name += dynamic_parameter_name(terms[k].first);
  }
  return name;
}

}  // namespace

FactoredRegressor factor_regressor(const Robot& robot, const LoggedMotion& motion, std::span<const int> parameters) {
  FactoredRegressor f;
  f.parameters.assign(parameters.begin(), parameters.end());
  std::sort(f.parameters.begin(), f.parameters.end());
  const int n = static_cast<int>(motion.t.size()), p = static_cast<int>(f.parameters.size());
  f.samples = n;
  DynamicParameterVector held = dynamic_parameters(robot);
  for (const int j : f.parameters) held[j] = 0.0;
  std::array<MatrixXd, kLegs> W;
  for (MatrixXd& w : W) w.resize(n, p);
  f.held_forces.resize(motion.t.size());
  for (int k = 0; k < n; ++k) {
    const std::optional<DynamicsRegressor> Y =
        dynamics_regressor(robot, motion.q[k], motion.twist[k], motion.acceleration[k]);
    if (!Y) {
      f.singular_sample = k;
      return f;
    }
    f.held_forces[static_cast<std::size_t>(k)] = *Y * held;
    for (int i = 0; i < kLegs; ++i)
      for (int c = 0; c < p; ++c) W[i](k, c) = (*Y)(i, f.parameters[static_cast<std::size_t>(c)]);
  }
  f.column_norm = VectorXd::Zero(p);
  for (int i = 0; i < kLegs; ++i) {
    f.column_norm += W[i].colwise().squaredNorm().transpose();
    f.legs[static_cast<std::size_t>(i)].compute(W[i]);
  }
  f.column_norm = f.column_norm.cwiseSqrt();
  return f;
}

std::vector<int> all_dynamic_parameters() {
  std::vector<int> all(kDynamicParameters);
  std::iota(all.begin(), all.end(), 0);
  return all;
}

double BaseParameter::true_value(const DynamicParameterVector& theta) const {
  double v = 0.0;
  for (const auto& [j, w] : terms) v += w * theta[j];
  return v;
}

IdentificationResult identify_dynamics(const Robot& robot, const LoggedMotion& motion, std::span<const Vector6> forces,
                                       const IdentificationOptions& options) {
  IdentificationResult out;
  const auto fail = [&out](IdentificationStatus status, std::string message, int sample = -1) {
    return failed(out, status, std::move(message), sample);
  };
  // Catalogue order, whatever the order given: the pivot rule's preference.
  std::vector<int> chosen = options.parameters;
  std::sort(chosen.begin(), chosen.end());
  if (chosen.empty()) return fail(IdentificationStatus::invalid_input, "no parameter to identify");
  if (chosen.front() < 0 || chosen.back() >= kDynamicParameters)
    return fail(IdentificationStatus::invalid_input, "a parameter index is out of range");
  if (std::adjacent_find(chosen.begin(), chosen.end()) != chosen.end())
    return fail(IdentificationStatus::invalid_input,
                dynamic_parameter_name(*std::adjacent_find(chosen.begin(), chosen.end())) + " is given twice");
  if (forces.size() != motion.t.size() || motion.q.size() != motion.t.size() ||
      motion.twist.size() != motion.t.size() || motion.acceleration.size() != motion.t.size())
    return fail(IdentificationStatus::invalid_input, "the motion and the forces have different numbers of samples");
  if (kLegs * motion.t.size() <= chosen.size()) {
    // Too few to factor: the second stage says so.
    FactoredRegressor none;
    none.parameters = chosen;
    none.samples = static_cast<int>(motion.t.size());
    return identify_dynamics(robot, none, forces, options.separability_threshold);
  }
  const FactoredRegressor factored = factor_regressor(robot, motion, chosen);
  if (factored.singular_sample >= 0)
    return fail(IdentificationStatus::singular_pose,
                "the regressor is undefined at this sample: a bar is horizontal or the pose is singular",
                factored.singular_sample);
  return identify_dynamics(robot, factored, forces, options.separability_threshold);
}

IdentificationResult identify_dynamics(const Robot& robot, const FactoredRegressor& factored,
                                       std::span<const Vector6> forces, double separability_threshold) {
  IdentificationResult out;
  const auto fail = [&out](IdentificationStatus status, std::string message, int sample = -1) {
    return failed(out, status, std::move(message), sample);
  };
  const std::vector<int>& chosen = factored.parameters;
  const int n = factored.samples, p = static_cast<int>(chosen.size());
  if (static_cast<int>(forces.size()) != n)
    return fail(IdentificationStatus::invalid_input, "the motion and the forces have different numbers of samples");
  for (int k = 0; k < n; ++k)
    if (!forces[k].allFinite()) return fail(IdentificationStatus::invalid_input, "a force is not finite", k);
  if (kLegs * n <= p)
    return fail(IdentificationStatus::too_few_samples, std::to_string(n) + " samples give " +
                                                           std::to_string(kLegs * n) + " forces, not more than the " +
                                                           std::to_string(p) + " parameters identified");
  const DynamicParameterVector nominal = dynamic_parameters(robot);
  const ReducedRegressor r = reduced(factored, forces);
  out.samples = n;
  const ScaledBase sb = scaled_base(r, separability_threshold);
  const VectorXd& scale = sb.scale;
  const std::vector<int>&base = sb.base, &dependent = sb.dependent;
  const int nb = static_cast<int>(base.size());
  for (const int c : dependent) out.not_separable.push_back(chosen[static_cast<std::size_t>(c)]);
  if (nb == 0) return fail(IdentificationStatus::too_few_samples, "the motion moves no force by any parameter");
  out.condition_number = sb.condition_number;
  // Each dependent column as a combination of the base ones (scaled): W_D = W_B beta.
  const MatrixXd beta =
      Eigen::ColPivHouseholderQR<MatrixXd>(columns_of(sb.A_scaled, base)).solve(columns_of(sb.A_scaled, dependent));
  // The dependent parameters are held at the robot's values: their share leaves the forces.
  VectorXd held_dependent(static_cast<int>(dependent.size()));
  for (std::size_t d = 0; d < dependent.size(); ++d)
    held_dependent[static_cast<int>(d)] = nominal[chosen[static_cast<std::size_t>(dependent[d])]];
  const VectorXd base_scale = scale(base);
  // The least-squares solve on the base columns (scaled to unit length) with each leg's rows
  // over sigma_i; returns the unscaled base values and the scaled R (for the covariance).
  const auto solve = [&](const Vector6& sigma, Vector6& rss) {
    auto [A, b] = stacked(r, sigma);
    b -= columns_of(A, dependent) * held_dependent;
    const MatrixXd AB = columns_of(A, base) * base_scale.cwiseInverse().asDiagonal();
    const Eigen::HouseholderQR<MatrixXd> qr(AB);
    const VectorXd x_scaled = qr.solve(b);
    // Each leg's residual sum of squares: the part of y_i outside range(W_i) (which the held
    // dependent share does not leave), plus the reduced residual.
    const VectorXd reduced_residual = b - AB * x_scaled;
    for (int i = 0; i < kLegs; ++i) {
      const double outside = std::max(r.y_norm2[i] - r.Qty[i].squaredNorm(), 0.0);
      rss[i] = sigma[i] * sigma[i] * reduced_residual.segment(i * p, p).squaredNorm() + outside;
    }
    return std::pair{VectorXd(x_scaled.cwiseQuotient(base_scale)),
                     MatrixXd(qr.matrixQR().topRows(nb).triangularView<Eigen::Upper>())};
  };
  // Ordinary least squares, then weighted by each leg's noise estimated from its residuals.
  Vector6 rss;
  solve(Vector6::Ones(), rss);
  const double dof_share = static_cast<double>(kLegs * n - nb) / (kLegs * n);
  for (int i = 0; i < kLegs; ++i) out.force_sd[i] = std::sqrt(rss[i] / (n * dof_share));
  Vector6 sigma = out.force_sd;
  const double floor = std::max(sigma.maxCoeff() * 1e-6, 1e-300);
  for (int i = 0; i < kLegs; ++i) sigma[i] = std::max(sigma[i], floor);
  const auto [x, R] = solve(sigma, rss);
  // The covariance s^2 (A^T A)^-1 of the weighted solve (s^2 its residual per degree of
  // freedom), from the scaled R: var(x_c) = s^2 |row c of R^-1|^2 / scale_c^2.
  double weighted_rss = 0.0;
  for (int i = 0; i < kLegs; ++i) weighted_rss += rss[i] / (sigma[i] * sigma[i]);
  const double s2 = weighted_rss / (kLegs * n - nb);
  const MatrixXd R_inv = R.triangularView<Eigen::Upper>().solve(MatrixXd::Identity(nb, nb));
  const VectorXd var = s2 * R_inv.rowwise().squaredNorm().cwiseQuotient(base_scale.cwiseAbs2());
  out.residual_rms = std::sqrt(rss.sum() / (kLegs * n));

  out.theta = nominal;
  for (int k = 0; k < nb; ++k) {
    const int c = base[static_cast<std::size_t>(k)];
    const int j = chosen[static_cast<std::size_t>(c)];
    BaseParameter bp;
    bp.terms.emplace_back(j, 1.0);
    out.theta[j] = x[k];
    bp.identified = x[k];
    for (std::size_t d = 0; d < dependent.size(); ++d) {
      // theta_d's weight in the base parameter, unscaled: beta s_d / s_c.
      if (std::abs(beta(k, static_cast<int>(d))) < 1e-9) continue;
      const double w = beta(k, static_cast<int>(d)) * scale[dependent[d]] / scale[c];
      bp.terms.emplace_back(chosen[static_cast<std::size_t>(dependent[d])], w);
      bp.identified += w * held_dependent[static_cast<int>(d)];
    }
    bp.sd = std::sqrt(var[k]);
    bp.name = combination_name(bp.terms);
    out.base.push_back(bp);
  }
  std::string why;
  const std::optional<RobotParameters> identified = with_dynamic_parameters(robot.parameters(), out.theta, &why);
  if (!identified) return fail(IdentificationStatus::no_robot, "the identified values make no robot: " + why);
  out.identified_robot = *identified;
  out.status = IdentificationStatus::solved;
  return out;
}

std::optional<std::vector<Vector6>> predicted_forces(const Robot& robot, const LoggedMotion& motion, int* sample) {
  std::vector<Vector6> out(motion.t.size());
  for (std::size_t k = 0; k < motion.t.size(); ++k) {
    const std::optional<ActuatorLoads> loads =
        actuator_loads(robot, motion.q[k], motion.twist[k], motion.acceleration[k]);
    if (!loads) {
      if (sample != nullptr) *sample = static_cast<int>(k);
      return std::nullopt;
    }
    out[k] = loads->forces;
  }
  return out;
}

double base_condition_number(const Robot& robot, const LoggedMotion& motion, std::span<const int> parameters,
                             double separability_threshold) {
  std::vector<int> chosen(parameters.begin(), parameters.end());
  std::sort(chosen.begin(), chosen.end());
  const FactoredRegressor factored = factor_regressor(robot, motion, chosen);
  if (factored.singular_sample >= 0) return std::numeric_limits<double>::infinity();
  const std::vector<Vector6> no_forces(motion.t.size(), Vector6::Zero());
  return scaled_base(reduced(factored, no_forces), separability_threshold).condition_number;
}

double force_rms(std::span<const Vector6> measured, std::span<const Vector6> predicted) {
  double sum = 0.0;
  for (std::size_t k = 0; k < measured.size(); ++k) sum += (measured[k] - predicted[k]).squaredNorm();
  return measured.empty() ? 0.0 : std::sqrt(sum / (kLegs * static_cast<double>(measured.size())));
}

}  // namespace hexaglide
