// The pose error that tolerances buy (docs/accuracy.md): the linear model against forward
// kinematics on machines drawn at random (Monte Carlo, in this file), against the analytic case
// of encoder offsets alone (the covariance s^2 J J^T with J = dq/dz by central differences of
// forward kinematics), its scaling and additivity, the robot's third-turn symmetry, and the
// map's sums.
//
// Breakages tried, each caught: the solve's sign flipped (a covariance cannot see it) by the
// encoder case's sign check alone; Jinv^T in place of Jinv^-1 by the encoder case and Monte
// Carlo; the worst as 3 times the RMS instead of the largest eigenvalue by Monte Carlo's worst;
// the sd applied squared by the encoder case, the scaling and Monte Carlo; the angle taken from
// the position rows by the encoder case and Monte Carlo; each parameter given its neighbour's sd
// by Monte Carlo and the symmetry; the map's contributions from the angle rows by the map test.
#include "hexaglide/calibration/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/workspace/workspace.hpp"

namespace hexaglide {
namespace {

/// docs/interface.md's example tolerances, by group, on every leg.
Tolerances example_tolerances() {
  Tolerances t;
  for (const GeometryParameter& p : parameters_of(kGeometryGroups)) {
    t.parameters.push_back(p);
    switch (p.group) {
      case GeometryGroup::bar_length: t.sd.push_back(0.05); break;
      case GeometryGroup::rail_point: t.sd.push_back(0.1); break;
      case GeometryGroup::platform_joint: t.sd.push_back(0.05); break;
      case GeometryGroup::rail_direction: t.sd.push_back(0.0005); break;
      case GeometryGroup::encoder_offset: t.sd.push_back(0.01); break;
    }
  }
  return t;
}

/// Poses inside the thesis robot's workspace, level and tilted, central and off-centre.
std::vector<Pose> test_poses() {
  return {Pose(0, 0, 450, 0, 0, 0), Pose(200, 100, 400, std::numbers::pi / 6, 0, 0),
          Pose(60, -40, 450, 0.1, -0.05, 0.2)};
}

/// The rotation vector of R (rad).
Vector3 rotation_vector(const Matrix3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

/// The oracle: machines drawn at random, each solved by forward kinematics from the nominal
/// readings; the sample covariance of the position error and the sum of squared angles.
struct Sampled {
  Matrix3 position_covariance = Matrix3::Zero();
  double angle_mean_square = 0.0;
};

Sampled sample_errors(const Robot& robot, const Tolerances& t, const Pose& q, int draws, unsigned seed) {
  const SliderHeights z = inverse_kinematics(robot, q).z;
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Sampled s;
  FkOptions options;
  options.initial_pose = q;
  for (int d = 0; d < draws; ++d) {
    RobotParameters p = robot.parameters();
    for (std::size_t k = 0; k < t.parameters.size(); ++k)
      set_parameter(p, robot, t.parameters[k], parameter_value(robot, t.parameters[k]) + t.sd[k] * normal(rng));
    const FkResult fk = forward_kinematics(Robot(p), z, options);
    EXPECT_EQ(fk.status, FkStatus::converged);
    const Vector3 dp = fk.pose.position() - q.position();
    s.position_covariance += dp * dp.transpose() / draws;
    const double angle = rotation_vector(platform_rotation(fk.pose) * platform_rotation(q).transpose()).norm();
    s.angle_mean_square += angle * angle / draws;
  }
  return s;
}

TEST(Accuracy, TheLinearPredictionAgreesWithMonteCarloForwardKinematics) {
  const Robot robot;
  const Tolerances t = example_tolerances();
  PoseErrorModel model(robot, t);
  constexpr int kDraws = 400;  // the RMS's sampling error: about 1 / sqrt(2 kDraws) = 3.5%
  unsigned seed = 11;
  for (const Pose& q : test_poses()) {
    ASSERT_TRUE(inverse_kinematics(robot, q).reachable());
    const std::optional<PoseError> e = model.evaluate(q);
    ASSERT_TRUE(e.has_value());
    const Sampled s = sample_errors(robot, t, q, kDraws, seed++);
    const double rms = std::sqrt(s.position_covariance.trace());
    EXPECT_NEAR(e->position_rms / rms, 1.0, 0.10) << "at " << q.transpose();
    EXPECT_NEAR(e->angle_rms / std::sqrt(s.angle_mean_square), 1.0, 0.10) << "at " << q.transpose();
    Eigen::SelfAdjointEigenSolver<Matrix3> eigen(s.position_covariance);
    EXPECT_NEAR(e->position_worst / (3.0 * std::sqrt(eigen.eigenvalues()(2))), 1.0, 0.10) << "at " << q.transpose();
    // The core's own Monte Carlo (what the report prints) agrees too.
    const MonteCarloPoseError mc = monte_carlo_pose_error(robot, t, q, kDraws, seed++);
    EXPECT_EQ(mc.solved, kDraws);
    EXPECT_NEAR(mc.position_rms / e->position_rms, 1.0, 0.10);
    EXPECT_NEAR(mc.angle_rms / e->angle_rms, 1.0, 0.10);
  }
}

TEST(Accuracy, EncoderOffsetsAloneGiveSSquaredJJTransposeWithJTheDerivativeOfForwardKinematics) {
  const Robot robot;
  constexpr double s = 0.02;
  Tolerances t;
  const GeometryGroup group[] = {GeometryGroup::encoder_offset};
  t.parameters = parameters_of(group);
  t.sd.assign(6, s);
  PoseErrorModel model(robot, t);
  for (const Pose& q : test_poses()) {
    const SliderHeights z = inverse_kinematics(robot, q).z;
    FkOptions options;
    options.initial_pose = q;
    options.tolerance = 1e-11;
    // J = dq/dz column by column: position and the world-frame rotation vector.
    Eigen::Matrix<double, 6, 6> J;
    constexpr double h = 1e-3;
    for (int i = 0; i < 6; ++i) {
      SliderHeights up = z, down = z;
      up[i] += h;
      down[i] -= h;
      const FkResult a = forward_kinematics(robot, up, options), b = forward_kinematics(robot, down, options);
      ASSERT_EQ(a.status, FkStatus::converged);
      ASSERT_EQ(b.status, FkStatus::converged);
      J.col(i).head<3>() = (a.pose.position() - b.pose.position()) / (2 * h);
      J.col(i).tail<3>() = rotation_vector(platform_rotation(a.pose) * platform_rotation(b.pose).transpose()) / (2 * h);
    }
    // A reading too high by o_i is the slider o_i too low: the pose moves as for dz_i = -o_i.
    const Eigen::Matrix<double, 6, 6> expected = s * s * J * J.transpose();
    const std::optional<PoseError> e = model.evaluate(q);
    ASSERT_TRUE(e.has_value());
    const Eigen::Matrix<double, 6, 6> covariance =
        model.weighted_sensitivity() * model.weighted_sensitivity().transpose();
    EXPECT_LE((covariance - expected).norm(), 1e-6 * expected.norm()) << "at " << q.transpose();
    EXPECT_NEAR(e->position_rms, s * J.topRows<3>().norm(), 1e-6 * e->position_rms);
    EXPECT_NEAR(e->angle_rms, s * J.bottomRows<3>().norm(), 1e-6 * e->angle_rms);
    // Each offset's own effect is minus its column: the sign, which no covariance sees.
    EXPECT_LE((model.weighted_sensitivity() + s * J).norm(), 1e-6 * s * J.norm()) << "at " << q.transpose();
  }
}

TEST(Accuracy, TheFiguresScaleWithTheTolerancesAndIndependentErrorsAddInSquares) {
  const Robot robot;
  const Tolerances t = example_tolerances();
  Tolerances tripled = t, bars, rest;
  for (double& sd : tripled.sd) sd *= 3.0;
  for (std::size_t k = 0; k < t.parameters.size(); ++k) {
    Tolerances& part = t.parameters[k].group == GeometryGroup::bar_length ? bars : rest;
    part.parameters.push_back(t.parameters[k]);
    part.sd.push_back(t.sd[k]);
  }
  PoseErrorModel all(robot, t), three(robot, tripled), only_bars(robot, bars), others(robot, rest);
  for (const Pose& q : test_poses()) {
    const PoseError e = *all.evaluate(q), e3 = *three.evaluate(q), b = *only_bars.evaluate(q), r = *others.evaluate(q);
    EXPECT_NEAR(e3.position_rms, 3.0 * e.position_rms, 1e-12 * e3.position_rms);
    EXPECT_NEAR(e3.position_worst, 3.0 * e.position_worst, 1e-12 * e3.position_worst);
    EXPECT_NEAR(e3.angle_rms, 3.0 * e.angle_rms, 1e-12 * e3.angle_rms);
    EXPECT_NEAR(e3.angle_worst, 3.0 * e.angle_worst, 1e-12 * e3.angle_worst);
    EXPECT_NEAR(e.position_rms * e.position_rms, b.position_rms * b.position_rms + r.position_rms * r.position_rms,
                1e-12 * e.position_rms * e.position_rms);
    EXPECT_NEAR(e.angle_rms * e.angle_rms, b.angle_rms * b.angle_rms + r.angle_rms * r.angle_rms,
                1e-12 * e.angle_rms * e.angle_rms);
    // The worst direction's 3 sigma lies between the RMS's and 3 times it (trace >= largest
    // eigenvalue >= trace / 3).
    EXPECT_LE(e.position_worst, 3.0 * e.position_rms * (1 + 1e-12));
    EXPECT_GE(e.position_worst, std::sqrt(3.0) * e.position_rms * (1 - 1e-12));
  }
}

TEST(Accuracy, TheSymmetricRobotsMapIsSymmetricUnderTheThirdTurnAtTheLevelOrientation) {
  const Robot robot;
  const Tolerances t = example_tolerances();
  const AccuracyMap map = map_accuracy(robot, t, Vector3::Zero(), 60.0);
  ASSERT_GT(map.points.size(), 100u);
  PoseErrorModel model(robot, t);
  // A leg's own tolerance breaks the symmetry: the same check must then fail somewhere.
  Tolerances one_leg = t;
  const auto bar =
      std::find(t.parameters.begin(), t.parameters.end(), GeometryParameter{0, GeometryGroup::bar_length, 0});
  ASSERT_NE(bar, t.parameters.end());
  one_leg.sd[static_cast<std::size_t>(bar - t.parameters.begin())] = 0.2;  // leg 1's bar length
  PoseErrorModel broken(robot, one_leg);
  double broken_difference = 0.0;
  for (std::size_t n = 0; n < map.points.size(); n += 7) {
    const AccuracyPoint& p = map.points[n];
    for (const double turn : {2 * std::numbers::pi / 3, 4 * std::numbers::pi / 3}) {
      const Vector3 r = Eigen::AngleAxisd(turn, Vector3::UnitZ()) * p.position;
      const Pose q(r.x(), r.y(), r.z(), 0, 0, 0);
      const std::optional<PoseError> e = model.evaluate(q);
      ASSERT_TRUE(e.has_value());
      EXPECT_NEAR(e->position_rms, p.error.position_rms, 1e-9 * p.error.position_rms) << p.position.transpose();
      EXPECT_NEAR(e->position_worst, p.error.position_worst, 1e-9 * p.error.position_worst);
      EXPECT_NEAR(e->angle_rms, p.error.angle_rms, 1e-9 * p.error.angle_rms);
      EXPECT_NEAR(e->angle_worst, p.error.angle_worst, 1e-9 * p.error.angle_worst);
      const Pose here(p.position.x(), p.position.y(), p.position.z(), 0, 0, 0);
      broken_difference =
          std::max(broken_difference, std::abs(broken.evaluate(q)->position_rms - broken.evaluate(here)->position_rms));
    }
  }
  EXPECT_GT(broken_difference, 1e-3);
}

TEST(Accuracy, TheMapCoversTheWorkspaceAndItsFiguresAreThePointsOwn) {
  const Robot robot;
  const Tolerances t = example_tolerances();
  const Vector3 rpy(0.1, -0.05, 0.2);
  const AccuracyMap map = map_accuracy(robot, t, rpy, 50.0);
  const Workspace w = compute_workspace(robot, rpy, 50.0);
  EXPECT_EQ(static_cast<std::int64_t>(map.points.size()) + map.singular, w.points);
  EXPECT_EQ(map.singular, 0);
  PoseErrorModel model(robot, t);
  double sum = 0.0, worst = 0.0, worst_angle = 0.0;
  for (const AccuracyPoint& p : map.points) {
    const Pose q(p.position.x(), p.position.y(), p.position.z(), rpy[0], rpy[1], rpy[2]);
    ASSERT_TRUE(check_pose(robot, q).inside());
    sum += p.error.position_rms * p.error.position_rms;
    worst = std::max(worst, p.error.position_worst);
    worst_angle = std::max(worst_angle, p.error.angle_worst);
  }
  EXPECT_NEAR(map.position_rms, std::sqrt(sum / map.points.size()), 1e-12 * map.position_rms);
  EXPECT_EQ(map.position_worst.value, worst);
  EXPECT_EQ(map.angle_worst.value, worst_angle);
  EXPECT_NEAR(model.evaluate(map.position_worst.pose)->position_worst, worst, 1e-12 * worst);
  double contributions = 0.0;
  for (double c : map.position_contribution) contributions += c;
  EXPECT_NEAR(contributions, map.position_rms * map.position_rms, 1e-9 * contributions);
}

}  // namespace
}  // namespace hexaglide
