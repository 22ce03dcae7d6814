#include "hexaglide/identification/identification.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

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
/// whichever column rounding makes longest). Returns the base columns in order, none of the
/// excluded ones.
std::vector<int> base_columns(const MatrixXd& A_scaled, double threshold, const std::vector<bool>& excluded) {
  const int p = static_cast<int>(A_scaled.cols());
  std::vector<int> base;
  MatrixXd basis(A_scaled.rows(), 0);
  for (int c = 0; c < p; ++c) {
    if (excluded[static_cast<std::size_t>(c)]) continue;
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
/// length (a column that moves nothing keeps scale 1 and is never a base column), leaving the
/// excluded columns out of both the base and the dependent ones.
struct ScaledBase {
  VectorXd scale;
  MatrixXd A_scaled;
  std::vector<int> base, dependent;
  double condition_number = 0.0;  ///< of the scaled base columns
};

ScaledBase scaled_base(const ReducedRegressor& r, double threshold, const std::vector<bool>& excluded) {
  ScaledBase out;
  const int p = static_cast<int>(r.column_norm.size());
  out.scale = r.column_norm;
  for (int c = 0; c < p; ++c) out.scale[c] = out.scale[c] > 0.0 ? out.scale[c] : 1.0;
  out.A_scaled = stacked(r, Vector6::Ones()).first * out.scale.cwiseInverse().asDiagonal();
  out.base = base_columns(out.A_scaled, threshold, excluded);
  for (int c = 0, k = 0; c < p; ++c) {
    if (k < static_cast<int>(out.base.size()) && out.base[static_cast<std::size_t>(k)] == c)
      ++k;
    else if (!excluded[static_cast<std::size_t>(c)])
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

/// A base parameter whose standard deviation is above this share of its scale
/// (dynamic_parameter_scale) is not determined by the motion (docs/model.md "Identification").
constexpr double kDeterminedShare = 0.5;
constexpr double kNegligibleTerm = 1e-4;

/// The weighted least-squares solution on one choice of base columns.
struct Solution {
  std::vector<int> base, dependent, held;  ///< columns; held: dependent and undetermined ones
  MatrixXd beta;                           ///< the dependent columns on the base ones (scaled)
  VectorXd scale;                          ///< every column's
  VectorXd x, var;                         ///< the base columns' values and variances
  Vector6 force_sd = Vector6::Zero();
  double residual_rms = 0.0, condition_number = 0.0;
};

/// The base columns of the columns not undetermined, and their weighted least-squares values
/// with the held columns at the robot's values: ordinary least squares first, then each leg's
/// rows over its noise as estimated from the ordinary residuals.
Solution solve_base(const ReducedRegressor& r, const DynamicParameterVector& nominal, const std::vector<int>& chosen,
                    double threshold, const std::vector<bool>& undetermined) {
  Solution out;
  const int n = r.samples, p = static_cast<int>(chosen.size());
  const ScaledBase sb = scaled_base(r, threshold, undetermined);
  out.base = sb.base;
  out.dependent = sb.dependent;
  out.scale = sb.scale;
  out.condition_number = sb.condition_number;
  const int nb = static_cast<int>(out.base.size());
  if (nb == 0) return out;
  out.held = out.dependent;
  for (int c = 0; c < p; ++c)
    if (undetermined[static_cast<std::size_t>(c)]) out.held.push_back(c);
  // Each dependent column as a combination of the base ones (scaled): W_D = W_B beta (none:
  // Eigen's solve of an empty right-hand side binds a reference to its null data).
  out.beta = MatrixXd::Zero(nb, static_cast<int>(out.dependent.size()));
  if (!out.dependent.empty())
    out.beta = Eigen::ColPivHouseholderQR<MatrixXd>(columns_of(sb.A_scaled, out.base))
                   .solve(columns_of(sb.A_scaled, out.dependent));
  VectorXd held_values(static_cast<int>(out.held.size()));
  for (std::size_t d = 0; d < out.held.size(); ++d)
    held_values[static_cast<int>(d)] = nominal[chosen[static_cast<std::size_t>(out.held[d])]];
  const VectorXd base_scale = out.scale(out.base);
  // On the base columns scaled to unit length, each leg's rows over sigma_i: the unscaled base
  // values and the scaled R (for the covariance).
  const auto solve = [&](const Vector6& sigma, Vector6& rss) {
    auto [A, b] = stacked(r, sigma);
    b -= columns_of(A, out.held) * held_values;
    const MatrixXd AB = columns_of(A, out.base) * base_scale.cwiseInverse().asDiagonal();
    const Eigen::HouseholderQR<MatrixXd> qr(AB);
    const VectorXd x_scaled = qr.solve(b);
    // Each leg's residual sum of squares: the part of y_i outside range(W_i) (which the held
    // share does not leave), plus the reduced residual.
    const VectorXd reduced_residual = b - AB * x_scaled;
    for (int i = 0; i < kLegs; ++i) {
      const double outside = std::max(r.y_norm2[i] - r.Qty[i].squaredNorm(), 0.0);
      rss[i] = sigma[i] * sigma[i] * reduced_residual.segment(i * p, p).squaredNorm() + outside;
    }
    return std::pair{VectorXd(x_scaled.cwiseQuotient(base_scale)),
                     MatrixXd(qr.matrixQR().topRows(nb).triangularView<Eigen::Upper>())};
  };
  Vector6 rss;
  solve(Vector6::Ones(), rss);
  const double dof_share = static_cast<double>(kLegs * n - nb) / (kLegs * n);
  for (int i = 0; i < kLegs; ++i) out.force_sd[i] = std::sqrt(rss[i] / (n * dof_share));
  Vector6 sigma = out.force_sd;
  const double floor = std::max(sigma.maxCoeff() * 1e-6, 1e-300);
  for (int i = 0; i < kLegs; ++i) sigma[i] = std::max(sigma[i], floor);
  const auto [x, R] = solve(sigma, rss);
  out.x = x;
  // The covariance s^2 (A^T A)^-1 of the weighted solve (s^2 its residual per degree of
  // freedom), from the scaled R: var(x_c) = s^2 |row c of R^-1|^2 / scale_c^2.
  double weighted_rss = 0.0;
  for (int i = 0; i < kLegs; ++i) weighted_rss += rss[i] / (sigma[i] * sigma[i]);
  const double s2 = weighted_rss / (kLegs * n - nb);
  const MatrixXd R_inv = R.triangularView<Eigen::Upper>().solve(MatrixXd::Identity(nb, nb));
  out.var = s2 * R_inv.rowwise().squaredNorm().cwiseQuotient(base_scale.cwiseAbs2());
  out.residual_rms = std::sqrt(rss.sum() / (kLegs * n));
  return out;
}

/// The solution as base parameters named as their combinations, theta and the figures.
void write_solution(const Robot& robot, const Solution& s, const std::vector<int>& chosen,
                    const DynamicParameterVector& nominal, IdentificationResult& out) {
  out.condition_number = s.condition_number;
  out.force_sd = s.force_sd;
  out.residual_rms = s.residual_rms;
  out.theta = nominal;
  for (const int c : s.dependent) out.not_separable.push_back(chosen[static_cast<std::size_t>(c)]);
  for (std::size_t k = 0; k < s.base.size(); ++k) {
    const int c = s.base[k];
    const int j = chosen[static_cast<std::size_t>(c)];
    BaseParameter bp;
    bp.terms.emplace_back(j, 1.0);
    out.theta[j] = s.x[static_cast<int>(k)];
    bp.identified = s.x[static_cast<int>(k)];
    for (std::size_t d = 0; d < s.dependent.size(); ++d) {
      // theta_d's weight in the base parameter, unscaled: beta s_d / s_c; a term worth less
      // than kNegligibleTerm of the base parameter's scale (the rounding of an exact
      // dependency, or a near one's) is left out of its name and value.
      const int jd = chosen[static_cast<std::size_t>(s.dependent[d])];
      const double w = s.beta(static_cast<int>(k), static_cast<int>(d)) * s.scale[s.dependent[d]] / s.scale[c];
      if (std::abs(w) * dynamic_parameter_scale(robot, jd) < kNegligibleTerm * dynamic_parameter_scale(robot, j))
        continue;
      bp.terms.emplace_back(jd, w);
      bp.identified += w * nominal[jd];
    }
    bp.sd = std::sqrt(s.var[static_cast<int>(k)]);
    bp.name = combination_name(bp.terms);
    out.base.push_back(bp);
  }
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
  // Columns the motion excites too little to determine (their standard deviation would be
  // more than kDeterminedShare of their scale) are held at the robot's values and left out,
  // the worst first, until every base parameter is determined.
  std::vector<bool> undetermined(static_cast<std::size_t>(p), false);
  for (;;) {
    Solution s = solve_base(r, nominal, chosen, separability_threshold, undetermined);
    if (s.base.empty())
      return fail(IdentificationStatus::too_few_samples, "the motion moves no force by any parameter");
    int worst = -1;
    double worst_share = kDeterminedShare;
    for (std::size_t k = 0; k < s.base.size(); ++k) {
      const int j = chosen[static_cast<std::size_t>(s.base[k])];
      const double share = std::sqrt(s.var[static_cast<int>(k)]) / dynamic_parameter_scale(robot, j);
      if (share > worst_share) worst = s.base[k], worst_share = share;
    }
    if (worst >= 0) {
      undetermined[static_cast<std::size_t>(worst)] = true;
      continue;
    }
    write_solution(robot, s, chosen, nominal, out);
    for (int c = 0; c < p; ++c)
      if (undetermined[static_cast<std::size_t>(c)]) out.not_determined.push_back(chosen[static_cast<std::size_t>(c)]);
    break;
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
  return scaled_base(reduced(factored, no_forces), separability_threshold, std::vector<bool>(chosen.size(), false))
      .condition_number;
}

double force_rms(std::span<const Vector6> measured, std::span<const Vector6> predicted) {
  double sum = 0.0;
  for (std::size_t k = 0; k < measured.size(); ++k) sum += (measured[k] - predicted[k]).squaredNorm();
  return measured.empty() ? 0.0 : std::sqrt(sum / (kLegs * static_cast<double>(measured.size())));
}

}  // namespace hexaglide
