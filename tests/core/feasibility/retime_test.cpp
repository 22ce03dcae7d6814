// Time-optimal retiming (docs/model.md "Retiming"): known answers with one limit at a time,
// the re-check of every result, and the paths no speed can pass.
#include "hexaglide/feasibility/retime.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "feasibility/limited_robot.hpp"
#include "hexaglide/ball/platform_motion.hpp"

namespace hexaglide {
namespace {

/// The sample circle of assets/trajectories/circle.csv: once round 100 mm about (0, 100) in
/// 8 s, level, at rest at both ends (a smooth-step phase).
void circle(int rows, std::vector<double>& t, std::vector<Pose>& q) {
  for (int k = 0; k < rows; ++k) {
    const double s = 8.0 * k / (rows - 1), u = s / 8.0;
    const double phase = 2 * std::numbers::pi * (u - std::sin(2 * std::numbers::pi * u) / (2 * std::numbers::pi));
    t.push_back(s);
    q.emplace_back(100 * std::sin(phase), 100 - 100 * std::cos(phase), 400, 0, 0, 0);
  }
}

/// Whether a checked limit is broken in `uses`.
bool broken_anywhere(const LimitUses& uses, const CheckedLimits& checked) {
  for (int k = 0; k < kLimitCount; ++k)
    if (checked[static_cast<std::size_t>(k)] && exceeds(limit_at(k), uses[static_cast<std::size_t>(k)].use))
      return true;
  return false;
}

/// The thesis' robot with the retiming's limits (nullopt: off).
Robot robot_with(std::optional<double> speed, std::optional<double> acceleration, std::optional<double> force) {
  RobotParameters p;
  p.limits.max_slider_speed = speed;
  p.limits.max_slider_acceleration = acceleration;
  p.limits.max_force = force;
  return Robot(p);
}

// With a speed limit alone the fastest motion runs at it: the duration is the integral of
// max_i |dz_i/ds| / v_max over the path, here by central differences of the inverse
// kinematics on the ball's spline of the same rows, by the trapezoidal rule.
TEST(Retime, WithOnlyASpeedLimitTakesThePathLengthInTheFastestSlider) {
  const Robot robot = robot_with(200.0, std::nullopt, std::nullopt);
  const LimitEvaluator evaluator(robot);
  std::vector<double> t;
  std::vector<Pose> q;
  circle(1001, t, q);
  const Retimed r = retime(evaluator, t, q);
  ASSERT_TRUE(r.retimed());
  const PoseTrajectorySpline path = differentiate_pose_trajectory(t, q);
  const auto rate = [&](double s) {
    const double h = 1e-5;
    const Vector6 dz =
        (inverse_kinematics(robot, path.at(s + h).q).z - inverse_kinematics(robot, path.at(s - h).q).z) / (2 * h);
    return dz.cwiseAbs().maxCoeff() / 200.0;
  };
  double integral = 0.0;
  const int n = 40000;
  for (int k = 0; k < n; ++k) {
    const double a = 8.0 * k / n, b = 8.0 * (k + 1) / n;
    integral += 0.5 * (b - a) * (rate(std::max(a, 1e-4)) + rate(std::min(b, 8.0 - 1e-4)));
  }
  EXPECT_NEAR(r.grid_duration, integral, 0.005 * integral);
  // What the result pays for its smoothness and its re-check: a few per cent at most.
  EXPECT_GE(r.duration, r.grid_duration);
  EXPECT_LE(r.duration, 1.05 * r.grid_duration + 0.01);
  EXPECT_TRUE(r.recheck.feasible());
  EXPECT_TRUE(r.binding[static_cast<std::size_t>(Limit::slider_speed)]);
}

// With an acceleration limit alone on a straight vertical line (every slider moves with the
// platform), the fastest motion from rest to rest is bang-bang: 2 sqrt(L / a).
TEST(Retime, WithOnlyAnAccelerationLimitOnAStraightLineIsBangBang) {
  const Robot robot = robot_with(std::nullopt, 5000.0, std::nullopt);
  const LimitEvaluator evaluator(robot);
  std::vector<double> t;
  std::vector<Pose> q;
  for (int k = 0; k <= 1000; ++k) {
    t.push_back(2.0 * k / 1000);
    q.emplace_back(0, 0, 400 + 300.0 * k / 1000, 0, 0, 0);
  }
  const Retimed r = retime(evaluator, t, q);
  ASSERT_TRUE(r.retimed());
  const double bang_bang = 2 * std::sqrt(300.0 / 5000.0);
  EXPECT_NEAR(r.grid_duration, bang_bang, 0.005 * bang_bang);
  EXPECT_GE(r.duration, r.grid_duration);
  EXPECT_LE(r.duration, 1.05 * r.grid_duration + 0.01);
  EXPECT_TRUE(r.recheck.feasible());
  EXPECT_LE(r.recheck.worst()[static_cast<std::size_t>(Limit::slider_acceleration)].use, 1.0);
  EXPECT_GT(r.recheck.worst()[static_cast<std::size_t>(Limit::slider_acceleration)].use, 0.99);
}

// lab.json's masses, friction and limits on the sample circle, which is feasible as it is: it
// stays feasible (re-checked at every millisecond) and gets no slower.
TEST(Retime, AFeasibleTrajectoryStaysFeasibleAndGetsNoSlower) {
  const Robot robot = testing::limited_robot();
  const LimitEvaluator evaluator(robot);
  std::vector<double> t;
  std::vector<Pose> q;
  circle(401, t, q);
  TrajectoryChecker checker(evaluator);
  TrajectorySampler::Sample s;
  LimitUses u;
  for (std::size_t k = 0; k < t.size(); ++k) checker.push(t[k], q[k]);
  checker.finish();
  while (checker.next(s, u)) {
  }
  ASSERT_TRUE(checker.record().feasible());
  const Retimed r = retime(evaluator, t, q);
  ASSERT_TRUE(r.retimed());
  EXPECT_LE(r.duration, r.original_duration);
  EXPECT_TRUE(r.recheck.feasible());
  EXPECT_EQ(r.recheck.samples(), r.t.size());
  EXPECT_NEAR(r.t.back(), r.duration, 1e-12);
  // From rest to rest: the path speed is 0 at both ends, and the result's ends are the path's.
  EXPECT_EQ(r.s_dot.front(), 0.0);
  EXPECT_EQ(r.s_dot.back(), 0.0);
  EXPECT_LT((r.q.front() - q.front()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((r.q.back() - q.back()).cwiseAbs().maxCoeff(), 1e-6);
}

// The same circle, too slow for nothing but too fast for a tight speed limit: the retimed
// motion is slower than the original, and holds.
TEST(Retime, ATooFastTrajectoryGetsSlowerAndHolds) {
  const Robot robot = robot_with(40.0, 400.0, std::nullopt);
  const LimitEvaluator evaluator(robot);
  std::vector<double> t;
  std::vector<Pose> q;
  circle(401, t, q);
  const Retimed r = retime(evaluator, t, q);
  ASSERT_TRUE(r.retimed());
  EXPECT_GT(r.duration, r.original_duration);
  EXPECT_TRUE(r.recheck.feasible());
}

TEST(Retime, RefusesAPathOutsideTheWorkspaceAndSaysWhere) {
  const Robot robot = robot_with(200.0, std::nullopt, std::nullopt);
  const LimitEvaluator evaluator(robot);
  std::vector<double> t;
  std::vector<Pose> q;
  // Along x from 0 to 500 mm at z = 400 over 5 s: past x of about 330 mm a bar no longer
  // reaches its rail.
  for (int k = 0; k <= 500; ++k) {
    t.push_back(0.01 * k);
    q.emplace_back(1.0 * k, 0, 400, 0, 0, 0);
  }
  const Retimed r = retime(evaluator, t, q);
  ASSERT_EQ(r.fault, RetimeFault::impassable);
  const LimitEvaluator e(robot);
  double first = -1;
  for (int k = 0; k <= 500 && first < 0; ++k)
    if (broken_anywhere(e.pose_uses(Pose(1.0 * k, 0, 400, 0, 0, 0)), e.checked())) first = 0.01 * k;
  EXPECT_DOUBLE_EQ(r.fault_s, first);
  EXPECT_GT(r.fault_use.use, 1.0);
}

TEST(Retime, SaysWhereNoSpeedPassesWhenTheForceLimitCannotHoldTheWeight) {
  // The platform's 3 kg weighs 29.4 N, about 4.9 N an actuator at the reference pose.
  const Robot robot = robot_with(std::nullopt, std::nullopt, 3.0);
  const LimitEvaluator evaluator(robot);
  std::vector<double> t;
  std::vector<Pose> q;
  circle(101, t, q);
  const Retimed r = retime(evaluator, t, q);
  ASSERT_EQ(r.fault, RetimeFault::stuck);
  EXPECT_EQ(r.fault_limit, Limit::force);
  EXPECT_GT(r.fault_use.value, 3.0);
  EXPECT_EQ(r.fault_s, 0.0) << "the weight is too much from the path's first point on";
}

}  // namespace
}  // namespace hexaglide
