// Calibration (docs/model.md "Calibration: the geometry from measurements") against the truth
// it is simulated from: a perturbed robot (tests/perturbed_robot.hpp) measured at random poses.
// The oracles are the true robot's values, a Monte Carlo over noise draws for the standard
// deviations, and inseparable pairs proven so in the test by inverse kinematics.
//
// Breakages tried, each caught: the whole-pose weight without its (dz/dq)^-1 (Sigma^-1/2
// alone): the Monte Carlo's sd ratios reach 100, the truth falls outside 3 sd, the wrong model
// passes, the plan's prediction disagrees; s^2 taken as 1 instead of chi2/dof: the plan test
// (its scaling by s); every unknown fitted, none fixed: the inseparable pair gets two sd; the
// sign of the target's rotation term in its Jacobian flipped: the targets test. Not caught: the
// threshold 1e-8 moved to 1e-3 or 1e-11 (every combination here is either exactly null or
// above 1e-3).
#include "hexaglide/calibration/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "hexaglide/calibration/calibration_plan.hpp"
#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "perturbed_robot.hpp"
#include "random_poses.hpp"

namespace hexaglide {
namespace {

constexpr int kMonteCarloDraws = 200;
constexpr double kMonteCarloTolerance = 0.25;

constexpr MeasurementNoise kNoise{0.01, 5e-5};

/// A perturbed robot whose platform joints keep their nominal z' (not among the default
/// parameters: a z' off would be a model the defaults cannot express).
RobotParameters true_robot(std::uint32_t seed) {
  RobotParameters p = test::perturbed_robot_parameters(seed);
  const Robot nominal;
  for (int i = 0; i < kLegs; ++i)
    p.leg_overrides[static_cast<std::size_t>(i)].platform_joint->z() = nominal.leg(i).joint_P.z();
  return p;
}

/// Reachable poses well inside the workspace (tilts up to 0.3 rad).
std::vector<Pose> random_poses(const Robot& robot, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Pose> out;
  while (static_cast<int>(out.size()) < count) {
    const Pose q = random_reachable_pose(robot, rng, 0.3);
    if (check_pose(robot, q).inside()) out.push_back(q);
  }
  return out;
}

/// The half-width tests/perturbed_robot.hpp perturbs a group's values within.
double perturbation_scale(GeometryGroup group) {
  const test::PerturbationScales s;
  switch (group) {
    case GeometryGroup::rail_point: return s.rail_point;
    case GeometryGroup::rail_direction: return s.rail_tilt;
    case GeometryGroup::bar_length: return s.bar_length;
    case GeometryGroup::platform_joint: return s.platform_joint;
    case GeometryGroup::encoder_offset: return s.encoder_offset;
  }
  return 0.0;
}

const ParameterEstimate& estimate_of(const CalibrationResult& r, const std::string& name) {
  for (const ParameterEstimate& e : r.parameters)
    if (parameter_name(e.parameter) == name) return e;
  throw std::runtime_error("no parameter " + name);
}

TEST(Calibration, IdentifiesAPerturbedRobotWithinThreeStandardDeviations) {
  const Robot nominal;
  const Robot truth(true_robot(11));
  const std::vector<Pose> poses = random_poses(nominal, 50, 5);
  const SimulatedMeasurements sim = simulate_measurements(truth, poses, kNoise, 3);
  ASSERT_EQ(sim.unreachable, -1);
  CalibrationOptions options;
  options.noise = kNoise;
  const CalibrationResult r = calibrate(nominal, sim.measurements, options);
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_EQ(r.parameters.size(), 48u);
  EXPECT_TRUE(r.unidentifiable.empty());
  EXPECT_TRUE(r.model_explains);
  EXPECT_NEAR(r.chi_square_per_dof, 1.0, 0.25);  // 300 - 48 degrees of freedom: +-0.09 is one sd
  for (const ParameterEstimate& e : r.parameters) {
    const double true_value = parameter_value(truth, e.parameter);
    ASSERT_TRUE(e.sd.has_value()) << parameter_name(e.parameter);
    EXPECT_LE(std::abs(e.identified - true_value), 3.0 * *e.sd)
        << parameter_name(e.parameter) << " nominal " << e.nominal << " identified " << e.identified << " true "
        << true_value << " sd " << *e.sd;
    // The measurements say more than the manufacturing tolerance did (the perturbation's
    // half-width; the bar lengths, nearly collinear with the encoder offsets, least: sd 0.05 mm
    // of 0.1).
    EXPECT_LT(*e.sd, perturbation_scale(e.parameter.group)) << parameter_name(e.parameter);
  }
  // The calibrated robot, as a robot: its readings at new poses are twenty times nearer the
  // truth's than the nominal robot's are.
  const Robot identified(r.identified_robot);
  double identified_error = 0.0, nominal_error = 0.0;
  for (const Pose& q : random_poses(nominal, 20, 99)) {
    const SliderHeights z = inverse_kinematics(truth, q).z;
    identified_error += (inverse_kinematics(identified, q).z - z).squaredNorm();
    nominal_error += (inverse_kinematics(nominal, q).z - z).squaredNorm();
  }
  EXPECT_LT(std::sqrt(identified_error), 0.05 * std::sqrt(nominal_error));
  EXPECT_GT(r.rms_before.position, 50.0 * r.rms_after.position);

  // Validation on other poses: at most twice the noise.
  const SimulatedMeasurements validation = simulate_measurements(truth, random_poses(nominal, 50, 6), kNoise, 4);
  const std::optional<ResidualRms> rms = calibration_residual_rms(identified, validation.measurements, {});
  ASSERT_TRUE(rms.has_value());
  EXPECT_LE(rms->position, 2.0 * kNoise.position);
  EXPECT_LE(rms->angle, 2.0 * kNoise.angle);
  // ... where the nominal robot is far off.
  EXPECT_GT(calibration_residual_rms(nominal, validation.measurements, {})->position, 20.0 * kNoise.position);
}

TEST(Calibration, StandardDeviationsMatchAMonteCarloOverNoiseDraws) {
#ifdef HEXAGLIDE_TESTS_SANITIZED
  // 200 calibrations take minutes under the sanitizers, and fewer draws cannot hold 48 sample
  // deviations to a tolerance (20 draws failed one by 62%, at 2.4 of their own sigma): the
  // Release pass runs it, the other tests here run the same code under the sanitizers.
  GTEST_SKIP() << "the Release pass runs the 200 draws";
#endif
  const Robot nominal;
  const Robot truth(true_robot(21));
  const std::vector<Pose> poses = random_poses(nominal, 50, 8);
  CalibrationOptions options;
  options.noise = kNoise;
  std::vector<Eigen::VectorXd> estimates;
  Eigen::VectorXd reported = Eigen::VectorXd::Zero(48);
  for (int draw = 0; draw < kMonteCarloDraws; ++draw) {
    const SimulatedMeasurements sim =
        simulate_measurements(truth, poses, kNoise, 1000 + static_cast<std::uint32_t>(draw));
    const CalibrationResult r = calibrate(nominal, sim.measurements, options);
    ASSERT_TRUE(r.solved()) << r.message;
    Eigen::VectorXd x(48);
    for (int j = 0; j < 48; ++j) {
      x[j] = r.parameters[static_cast<std::size_t>(j)].identified;
      reported[j] += *r.parameters[static_cast<std::size_t>(j)].sd / kMonteCarloDraws;
    }
    estimates.push_back(x);
  }
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(48);
  for (const Eigen::VectorXd& x : estimates) mean += x / kMonteCarloDraws;
  Eigen::VectorXd variance = Eigen::VectorXd::Zero(48);
  for (const Eigen::VectorXd& x : estimates) variance += (x - mean).cwiseAbs2() / (kMonteCarloDraws - 1);
  const std::vector<GeometryParameter> parameters = default_calibration_parameters();
  for (int j = 0; j < 48; ++j) {
    const double empirical = std::sqrt(variance[j]);
    EXPECT_NEAR(reported[j] / empirical, 1.0, kMonteCarloTolerance)
        << parameter_name(parameters[static_cast<std::size_t>(j)]) << " reported " << reported[j] << " Monte Carlo "
        << empirical;
  }
}

TEST(Calibration, WrongModelIsNotExplained) {
  // Only the bar lengths, on a robot whose rails and joints are off too.
  const Robot nominal;
  const Robot truth(true_robot(31));
  const SimulatedMeasurements sim = simulate_measurements(truth, random_poses(nominal, 50, 9), kNoise, 5);
  CalibrationOptions options;
  options.noise = kNoise;
  const std::array groups{GeometryGroup::bar_length};
  options.parameters = parameters_of(groups);
  const CalibrationResult r = calibrate(nominal, sim.measurements, options);
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_FALSE(r.model_explains);
  EXPECT_GT(r.chi_square_per_dof, 4.0);
  // The same measurements with the default groups are explained.
  options.parameters = default_calibration_parameters();
  EXPECT_TRUE(calibrate(nominal, sim.measurements, options).model_explains);
}

TEST(Calibration, InseparablePairIsNamedAndLeftAtNominal) {
  // At one orientation (level) a joint's x' and its rail's x enter the readings only through
  // their difference: proven here by inverse kinematics, then asked of calibrate.
  const Robot nominal;
  std::vector<Pose> poses;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> xy(-200.0, 200.0), z(200.0, 700.0);
  while (poses.size() < 20) {
    const Pose q(xy(rng), xy(rng), z(rng), 0.0, 0.0, 0.0);
    if (check_pose(nominal, q).inside()) poses.push_back(q);
  }
  const GeometryParameter rail_x = *parameter_named("legs.1.rail_point.x");
  const GeometryParameter joint_x = *parameter_named("legs.1.platform_joint.x");
  RobotParameters moved = nominal.parameters();
  set_parameter(moved, nominal, rail_x, parameter_value(nominal, rail_x) + 0.5);
  set_parameter(moved, nominal, joint_x, parameter_value(nominal, joint_x) + 0.5);
  const Robot both(moved);
  for (const Pose& q : poses) ASSERT_NEAR(inverse_kinematics(both, q).z[0], inverse_kinematics(nominal, q).z[0], 1e-9);

  SimulatedMeasurements sim = simulate_measurements(Robot(true_robot(41)), poses, kNoise, 6);
  // The instrument sees the platform level to the last bit: a noisy orientation would separate
  // the pair by a few parts in 1e5, above the threshold.
  for (CalibrationMeasurement& m : sim.measurements) m.pose->tail<3>().setZero();
  CalibrationOptions options;
  options.noise = kNoise;
  options.parameters = {rail_x, joint_x, *parameter_named("legs.1.bar_length"), *parameter_named("legs.2.bar_length")};
  const CalibrationResult r = calibrate(nominal, sim.measurements, options);
  ASSERT_TRUE(r.solved()) << r.message;
  ASSERT_EQ(r.unidentifiable.size(), 1u);
  const auto& weights = r.unidentifiable[0].weights;
  ASSERT_EQ(weights.size(), 2u);
  std::vector<std::string> names{weights[0].first, weights[1].first};
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"legs.1.platform_joint.x", "legs.1.rail_point.x"}));
  // The direction (1, 1) / sqrt(2) up to the columns' scales (both move the joint against the
  // rail by the same amount) and sign.
  EXPECT_NEAR(std::abs(weights[0].second), std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(weights[0].second, weights[1].second, 1e-6);
  EXPECT_LT(r.unidentifiable[0].singular_value, 1e-8);
  // One of the two left at nominal, without a standard deviation; the rest identified.
  const ParameterEstimate& a = estimate_of(r, "legs.1.rail_point.x");
  const ParameterEstimate& b = estimate_of(r, "legs.1.platform_joint.x");
  EXPECT_NE(a.sd.has_value(), b.sd.has_value());
  const ParameterEstimate& fixed = a.sd ? b : a;
  EXPECT_EQ(fixed.identified, fixed.nominal);
  EXPECT_TRUE(estimate_of(r, "legs.1.bar_length").sd.has_value());
}

TEST(Calibration, TargetsLeaveThePlatformFrameUndetermined) {
  // From targets alone the platform frame is free: moving every joint B'_i and every target t'_k
  // by one rigid motion of the platform frame changes no target's world position. With the
  // joints' x', y' and z' that is six combinations (three shifts, three turns), each of joints
  // and targets only; with whole poses none.
  const Robot nominal;
  // Only the bars and the joints off: the model of the parameters below.
  const Robot truth(test::perturbed_robot_parameters(51, {}, 1.0, {0.0, 0.0, 0.1, 0.3, 0.0}));
  const std::vector<Pose> poses = random_poses(nominal, 30, 10);
  CalibrationOptions options;
  options.noise = kNoise;
  const std::array groups{GeometryGroup::bar_length, GeometryGroup::platform_joint};
  options.parameters = parameters_of(groups);
  for (const int targets : {1, 3}) {
    std::vector<Vector3> targets_P{{50, 20, 30}, {-80, 60, 20}, {10, -90, 40}};
    targets_P.resize(static_cast<std::size_t>(targets));
    const SimulatedMeasurements sim = simulate_measurements(truth, poses, kNoise, 7, targets_P);
    const CalibrationResult r = calibrate(nominal, sim.measurements, options);
    ASSERT_TRUE(r.solved()) << r.message;
    EXPECT_EQ(r.unidentifiable.size(), 6u) << targets << " targets";
    for (const UnidentifiableCombination& u : r.unidentifiable)
      for (const auto& [name, weight] : u.weights)
        EXPECT_TRUE(name.find("platform_joint") != std::string::npos || name.starts_with("targets."))
            << name << " " << weight;
    EXPECT_EQ(r.targets.size(), static_cast<std::size_t>(targets));
    // Apart from the frame, the model explains the measurements.
    EXPECT_TRUE(r.model_explains) << r.chi_square_per_dof;
  }
  const SimulatedMeasurements whole = simulate_measurements(truth, poses, kNoise, 7);
  EXPECT_TRUE(calibrate(nominal, whole.measurements, options).unidentifiable.empty());
}

TEST(Calibration, AWidePriorChangesNothingAndAnyPriorStaysSolvable) {
  // A prior of 1 m on one bar: the same fit as without. A prior of 1e-9 mm: whatever the
  // combinations it holds, the fit returns (no combination left to fit is no solve at all).
  const Robot nominal;
  const SimulatedMeasurements sim =
      simulate_measurements(Robot(true_robot(81)), random_poses(nominal, 20, 13), kNoise, 10);
  CalibrationOptions options;
  options.noise = kNoise;
  options.parameters = parameters_of(std::array{GeometryGroup::bar_length, GeometryGroup::encoder_offset});
  const CalibrationResult plain = calibrate(nominal, sim.measurements, options);
  options.prior_sd.assign(options.parameters.size(), INFINITY);
  options.prior_sd[0] = 1e3;  // legs.1.bar_length
  const CalibrationResult wide = calibrate(nominal, sim.measurements, options);
  ASSERT_TRUE(plain.solved() && wide.solved());
  EXPECT_TRUE(wide.unidentifiable.empty());
  for (std::size_t j = 0; j < plain.parameters.size(); ++j)
    EXPECT_NEAR(wide.parameters[j].identified, plain.parameters[j].identified, 1e-3 * *plain.parameters[j].sd);
  options.prior_sd[0] = 1e-9;
  const CalibrationResult tight = calibrate(nominal, sim.measurements, options);
  ASSERT_TRUE(tight.solved());
  EXPECT_EQ(tight.parameters[0].identified, tight.parameters[0].nominal);
}

TEST(Calibration, RefusesWhatItCannotFit) {
  const Robot nominal;
  const Robot truth(true_robot(61));
  const SimulatedMeasurements sim = simulate_measurements(truth, random_poses(nominal, 8, 11), kNoise, 8);
  CalibrationOptions options;
  // 8 poses give 48 residuals for 48 parameters.
  EXPECT_EQ(calibrate(nominal, sim.measurements, options).status, CalibrationStatus::too_few_measurements);
  std::vector<CalibrationMeasurement> bad = sim.measurements;
  bad[3].z[2] = std::nan("");
  options.parameters = parameters_of(std::array{GeometryGroup::bar_length});
  CalibrationResult r = calibrate(nominal, bad, options);
  EXPECT_EQ(r.status, CalibrationStatus::invalid_input);
  EXPECT_EQ(r.measurement, 3);
  bad = sim.measurements;
  bad[5].pose = Pose(4000, 0, 400, 0, 0, 0);  // far outside the bars' reach
  r = calibrate(nominal, bad, options);
  EXPECT_EQ(r.status, CalibrationStatus::unreachable_pose);
  EXPECT_EQ(r.measurement, 5);
  bad = sim.measurements;
  bad[2].pose.reset();
  EXPECT_EQ(calibrate(nominal, bad, options).status, CalibrationStatus::mixed_measurements);
  options.noise.angle = 0.0;
  EXPECT_EQ(calibrate(nominal, sim.measurements, options).status, CalibrationStatus::invalid_input);
}

TEST(CalibrationPlan, ChoosesPosesInsideThatDetermineEveryParameter) {
  const Robot nominal;
  CalibrationPlanOptions options;
  options.candidates = 400;
  options.noise = kNoise;
  const CalibrationPlan plan = plan_calibration(nominal, 20, options);
  ASSERT_EQ(plan.poses.size(), 20u);
  for (std::size_t k = 0; k < plan.poses.size(); ++k) {
    EXPECT_TRUE(check_pose(nominal, plan.poses[k]).inside());
    EXPECT_EQ(plan.readings[k], inverse_kinematics(nominal, plan.poses[k]).z);
  }
  // The predicted sd are those a calibration from measurements at these poses reports (scaled
  // by its s), and better than from as many random poses. Measured on the nominal robot itself,
  // so that both Jacobians are taken at the same robot (20 poses for 48 parameters leave the
  // information ill-conditioned enough that a perturbed robot's moves some sd by 10%).
  const SimulatedMeasurements sim = simulate_measurements(nominal, plan.poses, kNoise, 9);
  CalibrationOptions calibration;
  calibration.noise = kNoise;
  const CalibrationResult r = calibrate(nominal, sim.measurements, calibration);
  ASSERT_TRUE(r.solved());
  const SimulatedMeasurements random = simulate_measurements(nominal, random_poses(nominal, 20, 12), kNoise, 9);
  const CalibrationResult from_random = calibrate(nominal, random.measurements, calibration);
  double log_ratio = 0.0;
  for (std::size_t j = 0; j < r.parameters.size(); ++j) {
    ASSERT_TRUE(plan.predicted_sd[j].has_value());
    const double scaled = *plan.predicted_sd[j] * std::sqrt(r.chi_square_per_dof);
    EXPECT_NEAR(*r.parameters[j].sd / scaled, 1.0, 0.05) << parameter_name(r.parameters[j].parameter);
    log_ratio += std::log(*from_random.parameters[j].sd / *r.parameters[j].sd);
  }
  EXPECT_GT(log_ratio / static_cast<double>(r.parameters.size()), 0.0);
}

}  // namespace
}  // namespace hexaglide
