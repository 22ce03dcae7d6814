// Dynamic identification against what is known independently of it (docs/model.md
// "Identification"): a simulated log of a machine whose per-leg masses and friction are known
// (the excitation of a 20 s plan at 1 kHz, 0.2 N of force noise) gives every base parameter
// within 3 standard deviations of its true combination, the standard deviations agree with a
// Monte Carlo over 100 noise draws, and another trajectory's forces are predicted to the noise;
// the base parameters of a static log are the combinations derived by hand; a slow vertical
// bounce says what it cannot determine; bad logs are refused with their sample.
#include "hexaglide/identification/identification.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "as_built_robot.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/identification/excitation.hpp"
#include "hexaglide/identification/log_simulation.hpp"
#include "hexaglide/identification/regressor.hpp"
#include "random_poses.hpp"

namespace hexaglide {
namespace {

#ifdef HEXAGLIDE_TESTS_SANITIZED
// Ten times slower: a shorter plan, searched less, at a lower rate runs the same code.
constexpr double kPlanSeconds = 4.0, kRate = 250.0;
constexpr int kPlanEvaluations = 30;
#else
constexpr double kPlanSeconds = 20.0, kRate = 1000.0;
constexpr int kPlanEvaluations = ExcitationOptions{}.max_evaluations;
#endif
constexpr double kForceNoise = 0.2;  // N

/// The machine as built (truth: assets/robots/lab.json's masses and friction varied per leg,
/// a payload, the plate's centre of mass off C, a full inertia tensor) and the robot file the
/// lab starts from: the same geometry, lab.json's symmetric masses, friction and limits.
struct Lab {
  Robot truth, nominal;
};

const Lab& lab() {
  static const Lab lab = [] {
    RobotParameters truth = test::as_built_parameters(11);
    truth.limits.max_slider_speed = 500.0;
    truth.limits.max_slider_acceleration = 10000.0;
    truth.limits.max_force = 140.0;
    RobotParameters nominal = truth;
    for (LegOverrides& o : nominal.leg_overrides)
      o.slider_mass = o.bar_mass = o.viscous_friction = o.coulomb_friction = std::nullopt;
    nominal.legs =
        LegParameters{.slider_mass = 1.2, .bar_mass = 0.35, .viscous_friction = 20.0, .coulomb_friction = 2.0};
    nominal.platform.centre_of_mass.reset();
    nominal.platform.inertia.reset();
    return Lab{Robot(truth), Robot(nominal)};
  }();
  return lab;
}

const ExcitationPlan& plan() {
  static const ExcitationPlan plan = [] {
    ExcitationOptions options;
    options.duration = kPlanSeconds;
    options.rate = kRate;
    options.max_evaluations = kPlanEvaluations;
    return plan_excitation(lab().nominal, options);
  }();
  return plan;
}

/// A log split into the columns the core takes.
struct Log {
  std::vector<double> t;
  std::vector<SliderHeights> z;
  std::vector<Vector6> forces;
};

Log log_of(const Robot& robot, std::span<const double> t, std::span<const Pose> q, double noise, unsigned seed) {
  LogSimulationOptions options;
  options.force_noise = noise;
  options.seed = seed;
  const LogSimulation simulation = simulate_log(robot, t, q, options);
  EXPECT_TRUE(simulation.done) << simulation.message;
  Log log;
  for (const LogRow& row : simulation.rows) {
    log.t.push_back(row.t);
    log.z.push_back(row.z);
    log.forces.push_back(row.forces);
  }
  return log;
}

LoggedMotion motion_of(const Robot& robot, const Log& log) {
  LogMotionResult result = logged_motion(robot, log.t, log.z);
  EXPECT_EQ(result.status, LogMotionStatus::done) << result.message;
  return std::move(result.motion);
}

TEST(Identification, EveryBaseParameterOfAnExcitingLogIsWithinThreeSdOfTheTruth) {
  ASSERT_TRUE(plan().found) << plan().message;
  EXPECT_TRUE(plan().feasible);
  const Log log = log_of(lab().truth, plan().t, plan().q, kForceNoise, 1);
  const LoggedMotion motion = motion_of(lab().nominal, log);
  const IdentificationResult id = identify_dynamics(lab().nominal, motion, log.forces);
  ASSERT_TRUE(id.solved()) << id.message;
  const DynamicParameterVector truth = dynamic_parameters(lab().truth);
  // The excitation separates all 34: each base parameter is one parameter. (The sanitizers'
  // short plan, searched 30 times, can leave a bar's mass too little excited to determine:
  // named so, and the others still checked below.)
#ifdef HEXAGLIDE_TESTS_SANITIZED
  EXPECT_GE(id.base.size(), static_cast<std::size_t>(kDynamicParameters - 3));
  EXPECT_EQ(id.base.size() + id.not_determined.size(), static_cast<std::size_t>(kDynamicParameters));
#else
  EXPECT_EQ(id.base.size(), static_cast<std::size_t>(kDynamicParameters));
#endif
  EXPECT_TRUE(id.not_separable.empty());
  for (const BaseParameter& b : id.base) {
    EXPECT_GT(b.sd, 0.0) << b.name;
    EXPECT_LE(std::abs(b.identified - b.true_value(truth)), 3.0 * b.sd)
        << b.name << " = " << b.identified << " +- " << b.sd << ", true " << b.true_value(truth);
  }
  // The residual is the noise; each leg's estimated noise too.
  EXPECT_NEAR(id.residual_rms, kForceNoise, 0.05 * kForceNoise);
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(id.force_sd[i], kForceNoise, 0.1 * kForceNoise);
  // The identified robot file is the truth's dynamics to within what the sd allow: its
  // forces along another excitation are the truth's to the noise (validation).
  ExcitationOptions other;
  other.duration = kPlanSeconds;
  other.rate = kRate;
  other.seed = 7;
  other.harmonics = 4;
  other.max_evaluations = 30;  // another motion, not another optimum
  const ExcitationPlan validation_plan = plan_excitation(lab().nominal, other);
  ASSERT_TRUE(validation_plan.found) << validation_plan.message;
  const Log validation = log_of(lab().truth, validation_plan.t, validation_plan.q, kForceNoise, 2);
  const LoggedMotion validation_motion = motion_of(lab().nominal, validation);
  const std::optional<std::vector<Vector6>> predicted = predicted_forces(Robot(id.identified_robot), validation_motion);
  ASSERT_TRUE(predicted);
  const double rms = force_rms(validation.forces, *predicted);
  EXPECT_LE(rms, 1.5 * kForceNoise);
  // ... where the robot file the lab started from is far off.
  EXPECT_GT(force_rms(validation.forces, *predicted_forces(lab().nominal, validation_motion)), 10.0 * kForceNoise);
}

TEST(Identification, StandardDeviationsMatchAMonteCarloOverNoiseDraws) {
#ifdef HEXAGLIDE_TESTS_SANITIZED
  GTEST_SKIP() << "the Release pass runs the 100 draws; the other tests run the same code here";
#endif
  ASSERT_TRUE(plan().found) << plan().message;
  // The noise-free log: its motion (from the encoders' quantised readings) is every draw's,
  // and each draw adds its own Gaussian noise to the forces.
  const Log clean = log_of(lab().truth, plan().t, plan().q, 0.0, 1);
  const LoggedMotion motion = motion_of(lab().nominal, clean);
  const FactoredRegressor factored = factor_regressor(lab().nominal, motion, all_dynamic_parameters());
  std::mt19937_64 rng(99);
  std::normal_distribution<double> normal(0.0, kForceNoise);
  constexpr int kDraws = 100;
  Eigen::MatrixXd estimates(kDraws, kDynamicParameters);
  Eigen::VectorXd reported = Eigen::VectorXd::Zero(kDynamicParameters);
  std::vector<Vector6> forces(clean.forces.size());
  for (int d = 0; d < kDraws; ++d) {
    for (std::size_t k = 0; k < forces.size(); ++k)
      for (int i = 0; i < kLegs; ++i) forces[k][i] = clean.forces[k][i] + normal(rng);
    const IdentificationResult id = identify_dynamics(lab().nominal, factored, forces);
    ASSERT_TRUE(id.solved()) << id.message;
    ASSERT_EQ(id.base.size(), static_cast<std::size_t>(kDynamicParameters));
    for (int j = 0; j < kDynamicParameters; ++j) {
      estimates(d, j) = id.base[static_cast<std::size_t>(j)].identified;
      reported[j] += id.base[static_cast<std::size_t>(j)].sd / kDraws;
    }
  }
  for (int j = 0; j < kDynamicParameters; ++j) {
    const Eigen::VectorXd c = estimates.col(j).array() - estimates.col(j).mean();
    const double monte_carlo = std::sqrt(c.squaredNorm() / (kDraws - 1));
    EXPECT_NEAR(reported[j] / monte_carlo, 1.0, 0.25)
        << dynamic_parameter_name(j) << ": reported " << reported[j] << ", Monte Carlo " << monte_carlo;
  }
}

/// Static poses: the forces hold the mechanism still, so only the weights enter.
LoggedMotion static_motion(const Robot& robot, int poses, unsigned seed) {
  std::mt19937_64 rng(seed);
  LoggedMotion m;
  for (int k = 0; k < poses; ++k) {
    m.t.push_back(k);
    m.q.push_back(random_reachable_pose(robot, rng, 0.3));
    m.twist.push_back(Vector6::Zero());
    m.acceleration.push_back(Vector6::Zero());
  }
  return m;
}

TEST(Identification, TheBaseParametersOfAStaticLogAreTheCombinationsDerivedByHand) {
  // Held still, a bar's weight acts at its centre, half through its slider and half through
  // its platform joint B_i (docs/model.md "Identification"), a point of the platform: so bar i
  // cannot be told from 0.5 kg more on slider i and 0.5 kg more on the platform at B'_i. The
  // base parameters are then, by hand:
  //   platform.mass + 0.5 sum_i m_b,i,
  //   platform.first_moment.k + 0.5 sum_i B'_i,k m_b,i (k = x, y, z),
  //   legs.i.slider_mass + 0.5 legs.i.bar_mass,
  // and nothing determines the inertia (no rotation) or the friction (no speed).
  for (const Robot& robot : {lab().truth, Robot(test::strongly_tilted_parameters(4))}) {
    const LoggedMotion motion = static_motion(robot, 60, 5);
    const std::optional<std::vector<Vector6>> forces = predicted_forces(robot, motion);
    ASSERT_TRUE(forces);
    const IdentificationResult id = identify_dynamics(robot, motion, *forces);
    ASSERT_TRUE(id.solved()) << id.message;
    std::vector<std::vector<std::pair<int, double>>> expected;
    std::vector<std::pair<int, double>> mass = {{kPlatformMassIndex, 1.0}};
    for (int i = 0; i < kLegs; ++i) mass.emplace_back(leg_parameter_index(i, DynamicGroup::bar_mass), 0.5);
    expected.push_back(mass);
    for (int k = 0; k < 3; ++k) {
      std::vector<std::pair<int, double>> moment = {{kFirstMomentIndex + k, 1.0}};
      for (int i = 0; i < kLegs; ++i)
        moment.emplace_back(leg_parameter_index(i, DynamicGroup::bar_mass), 0.5 * robot.leg(i).joint_P[k]);
      expected.push_back(moment);
    }
    for (int i = 0; i < kLegs; ++i)
      expected.push_back({{leg_parameter_index(i, DynamicGroup::slider_mass), 1.0},
                          {leg_parameter_index(i, DynamicGroup::bar_mass), 0.5}});
    ASSERT_EQ(id.base.size(), expected.size());
    const DynamicParameterVector truth = dynamic_parameters(robot);
    for (std::size_t b = 0; b < expected.size(); ++b) {
      const BaseParameter& base = id.base[b];
      ASSERT_EQ(base.terms.size(), expected[b].size()) << base.name;
      for (std::size_t t = 0; t < expected[b].size(); ++t) {
        EXPECT_EQ(base.terms[t].first, expected[b][t].first) << base.name;
        EXPECT_NEAR(base.terms[t].second, expected[b][t].second, 1e-6 * std::max(1.0, std::abs(expected[b][t].second)))
            << base.name;
      }
      // Noise-free forces: the combination's value exactly.
      double value = 0.0;
      for (const auto& [j, w] : expected[b]) value += w * truth[j];
      EXPECT_NEAR(base.identified, value, 1e-7 * std::max(1.0, std::abs(value))) << base.name;
    }
    EXPECT_EQ(id.not_separable.size(), static_cast<std::size_t>(6 + 6 + 12));
    // The robot it writes predicts the same forces at other static poses.
    const LoggedMotion other = static_motion(robot, 20, 6);
    EXPECT_LE(force_rms(*predicted_forces(robot, other), *predicted_forces(Robot(id.identified_robot), other)), 1e-7);
  }
}

TEST(Identification, ASlowVerticalBounceSaysWhatItCannotDetermine) {
  // 20 mm up and down at 0.2 Hz, level: no rotation, accelerations of 3 % of g.
  const Robot& robot = lab().nominal;
  std::vector<double> t;
  std::vector<Pose> q;
  for (int k = 0; k <= 20 * static_cast<int>(kRate / 4); ++k) {
    const double s = k / (kRate / 4);
    t.push_back(s);
    q.push_back(Pose(0.0, 0.0, 400.0 + 20.0 * std::sin(2.0 * std::numbers::pi * 0.2 * s), 0.0, 0.0, 0.0));
  }
  const Log log = log_of(lab().truth, t, q, kForceNoise, 3);
  const IdentificationResult id = identify_dynamics(robot, motion_of(robot, log), log.forces);
  ASSERT_TRUE(id.solved()) << id.message;
  const auto cannot = [&](int j) {
    return std::find(id.not_separable.begin(), id.not_separable.end(), j) != id.not_separable.end() ||
           std::find(id.not_determined.begin(), id.not_determined.end(), j) != id.not_determined.end();
  };
  // No rotation: no inertia; a level platform's c'_z has no moment; the bars are half slider,
  // half platform (each leg's slider and bar move alike).
  for (int k = 0; k < 6; ++k) EXPECT_TRUE(cannot(kInertiaIndex + k)) << dynamic_parameter_name(kInertiaIndex + k);
  EXPECT_TRUE(cannot(kFirstMomentIndex + 2));
  for (int i = 0; i < kLegs; ++i) EXPECT_TRUE(cannot(leg_parameter_index(i, DynamicGroup::bar_mass))) << i;
  // What it does report, it determines: each combination within 3 sd of the truth's.
  const DynamicParameterVector truth = dynamic_parameters(lab().truth);
  for (const BaseParameter& b : id.base)
    EXPECT_LE(std::abs(b.identified - b.true_value(truth)), 3.0 * b.sd)
        << b.name << " = " << b.identified << " +- " << b.sd << ", true " << b.true_value(truth);
  // The friction is excited (speeds up to 25 mm/s): each leg's own.
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_FALSE(cannot(leg_parameter_index(i, DynamicGroup::viscous_friction)));
    EXPECT_FALSE(cannot(leg_parameter_index(i, DynamicGroup::coulomb_friction)));
  }
}

TEST(Identification, BadLogsAreRefusedWithTheirSample) {
  const Robot& robot = lab().nominal;
  std::vector<double> t;
  std::vector<SliderHeights> z;
  const SliderHeights rest = inverse_kinematics(robot, reference_pose()).z;
  for (int k = 0; k < 20; ++k) {
    t.push_back(0.001 * k);
    z.push_back(rest);
  }
  EXPECT_EQ(logged_motion(robot, t, z).status, LogMotionStatus::done);
  std::vector<double> uneven = t;
  uneven[7] += 0.0002;  // a step 20 % long and the next 20 % short
  LogMotionResult r = logged_motion(robot, uneven, z);
  EXPECT_EQ(r.status, LogMotionStatus::uneven_times);
  EXPECT_EQ(r.sample, 7);
  std::vector<SliderHeights> bad = z;
  bad[11][3] = std::numeric_limits<double>::quiet_NaN();
  r = logged_motion(robot, t, bad);
  EXPECT_EQ(r.status, LogMotionStatus::non_finite);
  EXPECT_EQ(r.sample, 11);
  bad = z;
  bad[13][2] = 5000.0;  // off the rail
  r = logged_motion(robot, t, bad);
  EXPECT_EQ(r.status, LogMotionStatus::no_pose);
  EXPECT_EQ(r.sample, 13);
  EXPECT_NE(r.message.find("z3"), std::string::npos) << r.message;
  bad = z;
  bad[15] = SliderHeights(1800.0, 300.0, 1800.0, 300.0, 1800.0, 300.0);  // on the rails, no pose
  r = logged_motion(robot, t, bad);
  EXPECT_EQ(r.status, LogMotionStatus::no_pose);
  EXPECT_EQ(r.sample, 15);
  EXPECT_EQ(logged_motion(robot, std::span(t).first(5), std::span(z).first(5)).status,
            LogMotionStatus::too_few_samples);
  // Too few forces for the parameters: 5 samples give 30 forces, fewer than 34 unknowns.
  const LoggedMotion still = static_motion(robot, 5, 1);
  const std::vector<Vector6> forces(5, Vector6::Constant(-20.0));
  EXPECT_EQ(identify_dynamics(robot, still, forces).status, IdentificationStatus::too_few_samples);
  std::vector<Vector6> non_finite(5, Vector6::Constant(-20.0));
  non_finite[2][0] = std::numeric_limits<double>::infinity();
  IdentificationOptions two;
  two.parameters = {kPlatformMassIndex, leg_parameter_index(0, DynamicGroup::slider_mass)};
  const IdentificationResult id = identify_dynamics(robot, still, non_finite, two);
  EXPECT_EQ(id.status, IdentificationStatus::invalid_input);
  EXPECT_EQ(id.sample, 2);
}

}  // namespace
}  // namespace hexaglide
