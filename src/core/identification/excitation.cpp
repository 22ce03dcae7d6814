#include "hexaglide/identification/excitation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "hexaglide/feasibility/limits.hpp"
#include "hexaglide/feasibility/trajectory_check.hpp"
#include "hexaglide/identification/identification.hpp"

namespace hexaglide {

FourierExcitation::FourierExcitation(double period, int harmonics, const Pose& centre)
    : period_(period), harmonics_(harmonics), centre_(centre), free_(Eigen::VectorXd::Zero(12 * (harmonics - 1))) {}

void FourierExcitation::set_free(const Eigen::VectorXd& c) { free_ = c; }

double FourierExcitation::coefficient_a(int j, int k) const {
  const int base = j * 2 * (harmonics_ - 1);
  if (k >= 2) return free_[base + k - 2];
  // sum_k k a_jk = 0: at rest at t = 0.
  double sum = 0.0;
  for (int h = 2; h <= harmonics_; ++h) sum += h * free_[base + h - 2];
  return -sum;
}

double FourierExcitation::coefficient_b(int j, int k) const {
  const int base = j * 2 * (harmonics_ - 1) + harmonics_ - 1;
  if (k >= 2) return free_[base + k - 2];
  // sum_k k^2 b_jk = 0: no acceleration at t = 0.
  double sum = 0.0;
  for (int h = 2; h <= harmonics_; ++h) sum += h * h * free_[base + h - 2];
  return -sum;
}

Pose FourierExcitation::pose(double t) const {
  Pose q = centre_;
  const double w = 2.0 * std::numbers::pi / period_;
  for (int j = 0; j < 6; ++j)
    for (int k = 1; k <= harmonics_; ++k)
      q[j] += coefficient_a(j, k) * std::sin(k * w * t) + coefficient_b(j, k) * (std::cos(k * w * t) - 1.0);
  return q;
}

Vector6 FourierExcitation::velocity(double t) const {
  Vector6 v = Vector6::Zero();
  const double w = 2.0 * std::numbers::pi / period_;
  for (int j = 0; j < 6; ++j)
    for (int k = 1; k <= harmonics_; ++k)
      v[j] += k * w * (coefficient_a(j, k) * std::cos(k * w * t) - coefficient_b(j, k) * std::sin(k * w * t));
  return v;
}

Vector6 FourierExcitation::acceleration_of_coordinates(double t) const {
  Vector6 a = Vector6::Zero();
  const double w = 2.0 * std::numbers::pi / period_;
  for (int j = 0; j < 6; ++j)
    for (int k = 1; k <= harmonics_; ++k)
      a[j] -=
          (k * w) * (k * w) * (coefficient_a(j, k) * std::sin(k * w * t) + coefficient_b(j, k) * std::cos(k * w * t));
  return a;
}

namespace {

/// Samples of one period at which a candidate is judged.
constexpr int kPlanSamples = 100;
/// The coefficients' scale per pose coordinate: mm for the position, rad for the angles
/// (a unit direction moves each about as much as the workspace allows).
constexpr double kCoordinateScale[6] = {100.0, 100.0, 100.0, 0.2, 0.2, 0.2};

/// The series' motion at times t, from its exact derivatives.
LoggedMotion motion_at(const FourierExcitation& series, const std::vector<double>& times) {
  LoggedMotion m;
  for (const double t : times) {
    TrajectorySampler::Sample sample;
    sample.t = t;
    sample.q = series.pose(t);
    sample.q_dot = series.velocity(t);
    sample.q_ddot = series.acceleration_of_coordinates(t);
    const SampleMotion motion = sample_motion(sample);
    m.t.push_back(t);
    m.q.push_back(sample.q);
    m.twist.push_back(motion.twist);
    m.acceleration.push_back(motion.acceleration);
  }
  return m;
}

/// A candidate's samples over one period.
LoggedMotion period_motion(const FourierExcitation& series) {
  std::vector<double> t(kPlanSamples);
  for (int k = 0; k < kPlanSamples; ++k) t[static_cast<std::size_t>(k)] = series.period() * k / kPlanSamples;
  return motion_at(series, t);
}

/// The largest use of any checked limit over the motion's samples (+infinity where one is
/// not defined: a bar that does not reach).
double largest_use(const LimitEvaluator& evaluator, const LoggedMotion& m) {
  double worst = 0.0;
  for (std::size_t k = 0; k < m.t.size(); ++k) {
    const LimitUses uses = evaluator.uses(m.q[k], m.twist[k], m.acceleration[k]);
    for (int l = 0; l < kLimitCount; ++l) {
      if (!evaluator.checked()[static_cast<std::size_t>(l)]) continue;
      const double u = uses[static_cast<std::size_t>(l)].use;
      if (std::isnan(u)) continue;
      worst = std::max(worst, u);
    }
  }
  return worst;
}

struct Candidate {
  Eigen::VectorXd free;
  double condition = std::numeric_limits<double>::infinity();
};

}  // namespace

ExcitationPlan plan_excitation(const Robot& robot, const ExcitationOptions& options, const ProgressSink& progress) {
  ExcitationPlan plan;
  const int periods = std::max(1, static_cast<int>(std::lround(options.duration / kExcitationPeriod)));
  plan.period = options.duration / periods;
  FourierExcitation series(plan.period, options.harmonics);
  const int n = series.free_coefficients();
  const LimitEvaluator evaluator(robot);
  const std::vector<int> parameters = all_dynamic_parameters();
  Eigen::VectorXd scale(n);
  for (int j = 0; j < 6; ++j)
    scale.segment(j * 2 * (options.harmonics - 1), 2 * (options.harmonics - 1)).setConstant(kCoordinateScale[j]);

  // A direction scaled to the limits: the largest multiple whose largest use is at most
  // max_use (by bisection on the factor), judged by the conditioning of its regressor.
  const auto judge = [&](const Eigen::VectorXd& direction) {
    Candidate c;
    double lo = 0.0, hi = 1.0;
    const auto use_at = [&](double f) {
      series.set_free(f * direction.cwiseProduct(scale));
      return largest_use(evaluator, period_motion(series));
    };
    while (use_at(hi) <= options.max_use && hi < 64.0) lo = hi, hi *= 2.0;
    // To 1/128 of the factor: a finer scale moves the condition number by less than that.
    for (int step = 0; step < 7; ++step) {
      const double mid = 0.5 * (lo + hi);
      (use_at(mid) <= options.max_use ? lo : hi) = mid;
    }
    if (lo == 0.0) return c;
    c.free = lo * direction.cwiseProduct(scale);
    series.set_free(c.free);
    c.condition = base_condition_number(robot, period_motion(series), parameters);
    ++plan.evaluations;
    if (progress) progress({"excitation: candidates", plan.evaluations, options.max_evaluations});
    return c;
  };

  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto random_direction = [&] {
    Eigen::VectorXd d(n);
    for (int k = 0; k < n; ++k) d[k] = normal(rng);
    return Eigen::VectorXd(d / d.norm());
  };
  // Random directions first, then a (1+1) evolution strategy from the best, its step adapted
  // by the one-fifth rule.
  Candidate best;
  Eigen::VectorXd best_direction;
  const int starts = std::max(1, options.max_evaluations / 5);
  for (int s = 0; s < starts; ++s) {
    const Eigen::VectorXd d = random_direction();
    const Candidate c = judge(d);
    if (c.condition < best.condition) best = c, best_direction = d;
  }
  double step = 0.3;
  while (plan.evaluations < options.max_evaluations && std::isfinite(best.condition)) {
    Eigen::VectorXd d = best_direction + step * random_direction();
    d /= d.norm();
    const Candidate c = judge(d);
    if (c.condition < best.condition) {
      best = c, best_direction = d;
      step = std::min(step * 1.5, 1.0);
    } else {
      step *= std::pow(1.5, -0.25);
    }
    if (step < 1e-3) break;
  }
  if (!std::isfinite(best.condition)) {
    plan.message = "no excitation of these harmonics stays within the robot's limits around the reference pose";
    return plan;
  }
  // The samples written, and the check's verdict on them; a plan the check finds over a limit
  // between its samples shrinks until it passes.
  const std::size_t samples = static_cast<std::size_t>(std::lround(options.duration * options.rate)) + 1;
  for (int attempt = 0; attempt < 20; ++attempt) {
    series.set_free(best.free);
    plan.t.resize(samples);
    plan.q.resize(samples);
    TrajectoryChecker checker(evaluator);
    for (std::size_t k = 0; k < samples; ++k) {
      plan.t[k] = options.duration * static_cast<double>(k) / static_cast<double>(samples - 1);
      plan.q[k] = series.pose(plan.t[k]);
      checker.push(plan.t[k], plan.q[k]);
    }
    checker.finish();
    TrajectorySampler::Sample sample;
    LimitUses uses;
    while (checker.next(sample, uses)) {
    }
    plan.feasible = checker.record().feasible();
    if (plan.feasible) break;
    best.free *= 0.95;
  }
  plan.series = series;
  plan.condition_number = base_condition_number(robot, motion_at(series, plan.t), parameters);
  plan.found = plan.feasible;
  if (!plan.found) plan.message = "the excitation found breaks a limit between its samples";
  return plan;
}

}  // namespace hexaglide
