// The excitation and the log's filter against what is known of them (docs/model.md
// "Identification"): the series starts and ends at rest at the reference pose, its derivatives
// are its finite differences, a planned excitation keeps within the limits as measured here
// from its readings and forces, and its condition number is the one of the stacked regressor
// computed here; the zero-phase filter passes a ramp exactly, delays nothing and has the
// Butterworth magnitude.
#include "hexaglide/identification/excitation.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/identification/log_motion.hpp"
#include "hexaglide/identification/regressor.hpp"
#include "hexaglide/kinematics/inverse_kinematics.hpp"

namespace hexaglide {
namespace {

FourierExcitation random_series(unsigned seed, double period = 5.0, int harmonics = 5) {
  FourierExcitation series(period, harmonics);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd c(series.free_coefficients());
  for (int k = 0; k < c.size(); ++k) c[k] = normal(rng) * ((k / (2 * (harmonics - 1))) < 3 ? 5.0 : 0.01);
  series.set_free(c);
  return series;
}

TEST(FourierExcitation, StartsAndEndsAtRestAtTheReferencePose) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const FourierExcitation series = random_series(seed, 4.0 + seed, 2 + static_cast<int>(seed));
    for (const double t : {0.0, series.period(), 3.0 * series.period()}) {
      EXPECT_LE((series.pose(t) - reference_pose()).cwiseAbs().maxCoeff(), 1e-9) << t;
      EXPECT_LE(series.velocity(t).cwiseAbs().maxCoeff(), 1e-9) << t;
      EXPECT_LE(series.acceleration_of_coordinates(t).cwiseAbs().maxCoeff(), 1e-9) << t;
    }
    // ... and moves in between.
    EXPECT_GT((series.pose(0.3 * series.period()) - reference_pose()).norm(), 1e-3);
  }
}

TEST(FourierExcitation, DerivativesAreTheCentralDifferencesOfThePose) {
  const FourierExcitation series = random_series(9);
  const double h = 1e-4;
  for (double t = 0.1; t < 5.0; t += 0.37) {
    const Vector6 v = (series.pose(t + h) - series.pose(t - h)) / (2.0 * h);
    const Vector6 a = (series.pose(t + h) - 2.0 * series.pose(t) + series.pose(t - h)) / (h * h);
    EXPECT_LE((v - series.velocity(t)).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + v.norm()));
    EXPECT_LE((a - series.acceleration_of_coordinates(t)).cwiseAbs().maxCoeff(), 1e-3 * (1.0 + a.norm()));
  }
}

/// lab.json's limits (assets/robots/lab.json) on the thesis' geometry with its masses.
Robot lab_robot() {
  RobotParameters p;
  p.legs = LegParameters{.slider_mass = 1.2, .bar_mass = 0.35, .viscous_friction = 20.0, .coulomb_friction = 2.0};
  p.limits.max_slider_speed = 500.0;
  p.limits.max_slider_acceleration = 10000.0;
  p.limits.max_force = 140.0;
  return Robot(p);
}

TEST(ExcitationPlan, KeepsWithinTheLimitsAsItsReadingsAndForcesShowAndReportsItsConditionNumber) {
  const Robot robot = lab_robot();
  ExcitationOptions options;
  options.duration = 5.0;
  options.rate = 500.0;
#ifdef HEXAGLIDE_TESTS_SANITIZED
  options.max_evaluations = 20;
#else
  options.max_evaluations = 120;
#endif
  const ExcitationPlan plan = plan_excitation(robot, options);
  ASSERT_TRUE(plan.found) << plan.message;
  EXPECT_TRUE(plan.feasible);
  ASSERT_EQ(plan.t.size(), 2501u);
  EXPECT_DOUBLE_EQ(plan.t.back(), 5.0);
  EXPECT_LE((plan.q.front() - reference_pose()).norm(), 1e-9);
  EXPECT_LE((plan.q.back() - reference_pose()).norm(), 1e-9);
  // The sliders' speeds and accelerations from the readings by differences, the forces by
  // inverse dynamics on differenced twists: within the limits, and using them (a plan scaled to
  // its limits, not a timid one).
  const double h = plan.t[1] - plan.t[0];
  std::vector<SliderHeights> z;
  for (const Pose& q : plan.q) z.push_back(inverse_kinematics(robot, q).z);
  double speed = 0.0, acceleration = 0.0, force = 0.0;
  for (std::size_t k = 1; k + 1 < z.size(); ++k) {
    speed = std::max(speed, ((z[k + 1] - z[k - 1]) / (2.0 * h)).cwiseAbs().maxCoeff());
    acceleration = std::max(acceleration, ((z[k + 1] - 2.0 * z[k] + z[k - 1]) / (h * h)).cwiseAbs().maxCoeff());
  }
  std::vector<Vector6> twist(plan.t.size()), accel(plan.t.size());
  std::vector<Matrix3> rotations(plan.t.size());
  differentiate_trajectory(plan.t, plan.q, rotations, {twist, accel});
  for (std::size_t k = 0; k < plan.t.size(); ++k)
    force = std::max(force, actuator_loads(robot, plan.q[k], twist[k], accel[k])->forces.cwiseAbs().maxCoeff());
  EXPECT_LE(speed, 500.0 * 1.001);
  EXPECT_LE(acceleration, 10000.0 * 1.001);
  EXPECT_LE(force, 140.0 * 1.001);
  EXPECT_GT(std::max({speed / 500.0, acceleration / 10000.0, force / 140.0}), 0.8);
  // The condition number: the stacked regressor along the samples, each column scaled to unit
  // length (all 34 are separated by such a motion), by an SVD here.
  Eigen::MatrixXd W(6 * plan.t.size(), kDynamicParameters);
  for (std::size_t k = 0; k < plan.t.size(); ++k)
    W.middleRows(6 * static_cast<Eigen::Index>(k), 6) = *dynamics_regressor(robot, plan.q[k], twist[k], accel[k]);
  const Eigen::VectorXd norms = W.colwise().norm();  // (apart: the product below overwrites W)
  W = W * norms.cwiseInverse().asDiagonal();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(W).singularValues();
  EXPECT_NEAR(plan.condition_number, sv[0] / sv[sv.size() - 1], 0.01 * plan.condition_number);
}

TEST(ZeroPhaseLowpass, PassesARampAndAConstantExactly) {
  std::vector<double> ramp(1500);
  for (std::size_t k = 0; k < ramp.size(); ++k) ramp[k] = 1157.646 + 0.37 * static_cast<double>(k);
  const std::vector<double> y = zero_phase_lowpass(ramp, 10.0, 1000.0);
  for (std::size_t k = 0; k < ramp.size(); ++k) EXPECT_NEAR(y[k], ramp[k], 1e-9) << k;
  // The shortest signal it takes.
  const std::vector<double> three = {5.0, 5.0, 5.0};
  for (const double v : zero_phase_lowpass(three, 10.0, 1000.0)) EXPECT_NEAR(v, 5.0, 1e-12);
}

TEST(ZeroPhaseLowpass, HasTheButterworthMagnitudeSquaredAndNoDelay) {
  // A sine of frequency f through the filter forward and backward: its amplitude times
  // |H(f)|^2 = 1 / (1 + (tan(pi f / rate) / tan(pi fc / rate))^4) (the bilinear second-order
  // Butterworth), and no phase: the peak where it was.
  const double rate = 1000.0, cutoff = 10.0;
  for (const double f : {1.0, 5.0, 10.0, 20.0, 40.0}) {
    std::vector<double> x(4000);
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::sin(2.0 * std::numbers::pi * f * k / rate);
    const std::vector<double> y = zero_phase_lowpass(x, cutoff, rate);
    const double ratio = std::tan(std::numbers::pi * f / rate) / std::tan(std::numbers::pi * cutoff / rate);
    const double gain = 1.0 / (1.0 + std::pow(ratio, 4));
    // Away from the ends: the middle half.
    double in = 0.0, out = 0.0, cross = 0.0;
    for (std::size_t k = 1000; k < 3000; ++k) in += x[k] * x[k], out += y[k] * y[k], cross += x[k] * y[k];
    EXPECT_NEAR(std::sqrt(out / in), gain, 0.002 + 1e-3 * gain) << f << " Hz";
    // In phase: the correlation of x and y is |x| |y|.
    EXPECT_NEAR(cross / std::sqrt(in * out), 1.0, 1e-6) << f << " Hz";
  }
}

}  // namespace
}  // namespace hexaglide
