// Calibration's fit (docs/model.md "Calibration: the geometry from measurements"): the one
// file of the core that includes Ceres Solver (Levenberg-Marquardt, dense QR, the analytic
// Jacobian of identification_model.cpp).
#include "hexaglide/calibration/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <ceres/ceres.h>

#include "calibration/identifiability.hpp"
#include "calibration/identification_model.hpp"

namespace hexaglide {
namespace {

using calibration_detail::analyse_identifiability;
using calibration_detail::free_covariance;
using calibration_detail::Identifiability;
using calibration_detail::IdentificationModel;

/// The whole fit as one residual block over the free unknowns: each evaluation builds the
/// robot once for all measurements.
class FitCost final : public ceres::CostFunction {
 public:
  FitCost(const IdentificationModel& model, const Eigen::VectorXd& x0, const std::vector<int>& free,
          const Eigen::VectorXd& prior_weight, std::vector<Pose>& warm)
      : model_(model), x0_(x0), free_(free), prior_weight_(prior_weight), warm_(warm) {
    for (const int j : free_)
      if (prior_weight_[j] > 0.0) priors_.push_back(j);
    set_num_residuals(model_.residual_count() + static_cast<int>(priors_.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(free_.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    Eigen::VectorXd x = x0_;
    for (std::size_t c = 0; c < free_.size(); ++c) x[free_[c]] = parameters[0][c];
    Eigen::VectorXd r;
    int failed = -1;
    const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    if (!model_.evaluate(x, r, want_jacobian ? &J_ : nullptr, warm_, failed)) return false;
    const int m = model_.residual_count();
    const int f = static_cast<int>(free_.size());
    Eigen::Map<Eigen::VectorXd>(residuals, m) = r;
    for (std::size_t p = 0; p < priors_.size(); ++p) {
      const int j = priors_[p];
      residuals[m + static_cast<int>(p)] = prior_weight_[j] * (x[j] - x0_[j]);
    }
    if (!want_jacobian) return true;
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    Eigen::Map<RowMajor> out(jacobians[0], num_residuals(), f);
    out.setZero();
    for (int c = 0; c < f; ++c) out.col(c).head(m) = J_.col(free_[static_cast<std::size_t>(c)]);
    for (std::size_t p = 0; p < priors_.size(); ++p) {
      const int c = static_cast<int>(std::find(free_.begin(), free_.end(), priors_[p]) - free_.begin());
      out(m + static_cast<int>(p), c) = prior_weight_[priors_[p]];
    }
    return true;
  }

 private:
  const IdentificationModel& model_;
  const Eigen::VectorXd& x0_;
  const std::vector<int>& free_;
  const Eigen::VectorXd& prior_weight_;
  std::vector<int> priors_;
  std::vector<Pose>& warm_;
  mutable Eigen::MatrixXd J_;
};

/// Levenberg-Marquardt over the free unknowns from x0; the others stay at x0.
Eigen::VectorXd solve(const IdentificationModel& model, const Eigen::VectorXd& x0, const std::vector<int>& free,
                      const Eigen::VectorXd& prior_weight, int max_iterations, std::vector<Pose>& warm,
                      int& iterations) {
  if (free.empty()) return x0;  // nothing the measurements determine: all stays nominal
  std::vector<double> beta(free.size());
  for (std::size_t c = 0; c < free.size(); ++c) beta[c] = x0[free[c]];
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  FitCost cost(model, x0, free, prior_weight, warm);
  problem.AddResidualBlock(&cost, nullptr, beta.data());
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = max_iterations;
  // Converged when a step changes the cost by a part in 1e12: the noise's own scale is far above.
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  iterations += static_cast<int>(summary.iterations.size());
  Eigen::VectorXd x = x0;
  for (std::size_t c = 0; c < free.size(); ++c) x[free[c]] = beta[c];
  return x;
}

CalibrationResult failure(CalibrationStatus status, std::string message, int measurement = -1) {
  CalibrationResult r;
  r.status = status;
  r.message = std::move(message);
  r.measurement = measurement;
  return r;
}

}  // namespace

std::vector<GeometryParameter> default_calibration_parameters() {
  std::vector<GeometryParameter> out = parameters_of(kGeometryGroups);
  std::erase_if(
      out, [](const GeometryParameter& p) { return p.group == GeometryGroup::platform_joint && p.component == 2; });
  return out;
}

CalibrationResult calibrate(const Robot& nominal, std::span<const CalibrationMeasurement> measurements,
                            const CalibrationOptions& options) {
  if (measurements.empty()) return failure(CalibrationStatus::invalid_input, "no measurement");
  if (options.parameters.empty()) return failure(CalibrationStatus::invalid_input, "no parameter to identify");
  if (!(options.noise.position > 0.0 && std::isfinite(options.noise.position) && options.noise.angle > 0.0 &&
        std::isfinite(options.noise.angle)))
    return failure(CalibrationStatus::invalid_input, "the noise must be finite and above 0");
  if (!options.prior_sd.empty() && options.prior_sd.size() != options.parameters.size())
    return failure(CalibrationStatus::invalid_input, "one prior standard deviation per parameter");
  for (std::size_t a = 0; a < options.parameters.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (options.parameters[a] == options.parameters[b])
        return failure(CalibrationStatus::invalid_input,
                       "the parameter " + parameter_name(options.parameters[a]) + " is listed twice");
  const bool whole = measurements.front().pose.has_value();
  for (std::size_t m = 0; m < measurements.size(); ++m) {
    if (measurements[m].pose.has_value() != whole)
      return failure(CalibrationStatus::mixed_measurements,
                     "whole poses and targets in one set of measurements: calibrate them apart", static_cast<int>(m));
    const bool finite = measurements[m].z.allFinite() && measurements[m].p_target.allFinite() &&
                        (!whole || measurements[m].pose->allFinite());
    if (!finite) return failure(CalibrationStatus::invalid_input, "a value is not finite", static_cast<int>(m));
  }

  CalibrationResult result;
  bool ok = false;
  const IdentificationModel model(nominal, measurements, options.parameters, options.noise, result, ok);
  if (!ok) return result;
  const int n = model.unknown_count();
  if (model.residual_count() <= n)
    return failure(CalibrationStatus::too_few_measurements,
                   std::to_string(measurements.size()) + " measurements give " +
                       std::to_string(model.residual_count()) + " residuals, not more than the " + std::to_string(n) +
                       " unknowns: at least " + std::to_string(n / model.residuals_per_measurement() + 1) +
                       " measurements are needed");
  Eigen::VectorXd prior_weight = Eigen::VectorXd::Zero(n);
  for (std::size_t j = 0; j < options.prior_sd.size(); ++j)
    if (std::isfinite(options.prior_sd[j]) && options.prior_sd[j] > 0.0)
      prior_weight[static_cast<Eigen::Index>(j)] = 1.0 / options.prior_sd[j];

  const Eigen::VectorXd& x0 = model.x0();
  std::vector<Pose> warm = model.initial_poses();
  Eigen::VectorXd r0;
  Eigen::MatrixXd J;
  int failed = -1;
  model.evaluate(x0, r0, &J, warm, failed);
  model.residual_sizes(r0, result.residual_before, result.rms_before);

  // Fix the unidentifiable combinations where the nominal robot says, fit, and look again at
  // the solution: where the analysis there finds another set, fit once more with it.
  Identifiability analysis = analyse_identifiability(J, prior_weight, options.relative_threshold);
  Eigen::VectorXd x = x0;
  Eigen::VectorXd r;
  for (int round = 0; round < 2; ++round) {
    warm = model.initial_poses();
    x = solve(model, x0, analysis.free, prior_weight, options.max_iterations, warm, result.iterations);
    if (!model.evaluate(x, r, &J, warm, failed))
      return failure(CalibrationStatus::no_forward_kinematics,
                     "the readings have no pose on the identified robot (forward kinematics did not converge)", failed);
    Identifiability at_solution = analyse_identifiability(J, prior_weight, options.relative_threshold);
    const bool same = at_solution.free == analysis.free;
    analysis = std::move(at_solution);
    if (same) break;
  }

  model.residual_sizes(r, result.residual_after, result.rms_after);
  const double chi2 = r.squaredNorm();
  result.degrees_of_freedom = model.residual_count() - static_cast<int>(analysis.free.size());
  result.chi_square_per_dof = chi2 / result.degrees_of_freedom;
  result.model_explains = result.chi_square_per_dof <= 4.0;
  result.condition_number = analysis.condition_number;
  result.whole_poses = model.whole_poses();
  const Eigen::MatrixXd cov = free_covariance(J, prior_weight, analysis, result.chi_square_per_dof);

  const Robot identified = model.robot_of(x);
  result.identified_robot = identified.parameters();
  const std::set<int> free(analysis.free.begin(), analysis.free.end());
  for (int j = 0; j < model.parameter_count(); ++j) {
    ParameterEstimate e;
    e.parameter = options.parameters[static_cast<std::size_t>(j)];
    e.nominal = x0[j];
    e.identified = x[j];
    if (free.contains(j)) e.sd = std::sqrt(cov(j, j));
    result.parameters.push_back(e);
  }
  for (std::size_t k = 0; k < model.target_ids().size(); ++k)
    result.targets.emplace_back(model.target_ids()[k], x.segment<3>(model.parameter_count() + 3 * static_cast<int>(k)));
  std::sort(result.targets.begin(), result.targets.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& combination : analysis.null_combinations) {
    UnidentifiableCombination u;
    u.singular_value = combination.relative_singular_value;
    const double largest = combination.direction.cwiseAbs().maxCoeff();
    std::vector<int> order;
    for (int j = 0; j < n; ++j)
      if (std::abs(combination.direction[j]) >= 0.1 * largest) order.push_back(j);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return std::abs(combination.direction[a]) > std::abs(combination.direction[b]); });
    for (const int j : order) u.weights.emplace_back(model.unknown_name(j), combination.direction[j]);
    result.unidentifiable.push_back(std::move(u));
  }
  for (int a = 0; a < model.parameter_count(); ++a)
    for (int b = a + 1; b < model.parameter_count(); ++b) {
      if (!free.contains(a) || !free.contains(b)) continue;
      const double rho = cov(a, b) / std::sqrt(cov(a, a) * cov(b, b));
      if (std::abs(rho) > 0.9) result.correlated.push_back({a, b, rho});
    }
  result.status = CalibrationStatus::solved;
  return result;
}

std::optional<ResidualRms> calibration_residual_rms(const Robot& robot,
                                                    std::span<const CalibrationMeasurement> measurements,
                                                    std::span<const std::pair<int, Vector3>> targets) {
  if (measurements.empty()) return std::nullopt;
  // The residuals of `robot` itself: no parameter varies, so the model needs none.
  CalibrationResult error;
  bool ok = false;
  const IdentificationModel model(robot, measurements, {}, MeasurementNoise{1.0, 1.0}, error, ok);
  if (!ok) return std::nullopt;
  Eigen::VectorXd x = model.x0();
  for (std::size_t k = 0; k < model.target_ids().size(); ++k) {
    const auto it =
        std::find_if(targets.begin(), targets.end(), [&](const auto& t) { return t.first == model.target_ids()[k]; });
    x.segment<3>(3 * static_cast<int>(k)) = it == targets.end() ? Vector3::Constant(std::nan("")) : it->second;
  }
  std::vector<Pose> warm = model.initial_poses();
  Eigen::VectorXd r;
  int failed = -1;
  if (!model.evaluate(x, r, nullptr, warm, failed)) return std::nullopt;
  ResidualRms rms;
  std::vector<double> sizes;
  model.residual_sizes(r, sizes, rms);
  return rms;
}

}  // namespace hexaglide
