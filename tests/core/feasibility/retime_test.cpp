// Time-optimal retiming (docs/model.md "Retiming"): known answers with one limit at a time, from
// formulas written here; the re-check of every result; the reproductions of what was wrong
// (a 2-row path lost its start, friction refused a feasible motion, a looser limit gave a
// longer motion); and the paths no speed can pass. Generated paths against an independent
// solver: tests/property/retime_property_test.cpp.
#include "hexaglide/feasibility/retime.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "feasibility/limited_robot.hpp"

namespace hexaglide {
namespace {

/// The sample circle of assets/trajectories/circle.csv: once round 100 mm about (0, 100) in
/// 8 s, level, at rest at both ends (a smooth-step phase).
Pose circle_pose(double s) {
  const double u = s / 8.0;
  const double phase = 2 * std::numbers::pi * (u - std::sin(2 * std::numbers::pi * u) / (2 * std::numbers::pi));
  return Pose(100 * std::sin(phase), 100 - 100 * std::cos(phase), 400, 0, 0, 0);
}

void circle(int rows, std::vector<double>& t, std::vector<Pose>& q) {
  for (int k = 0; k < rows; ++k) {
    t.push_back(8.0 * k / (rows - 1));
    q.push_back(circle_pose(t.back()));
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

/// The feasibility check of rows (t, q).
FeasibilityRecord check(const LimitEvaluator& evaluator, const std::vector<double>& t, const std::vector<Pose>& q) {
  TrajectoryChecker checker(evaluator);
  TrajectorySampler::Sample s;
  LimitUses u;
  for (std::size_t k = 0; k < t.size(); ++k) {
    checker.push(t[k], q[k]);
    while (checker.next(s, u)) {
    }
  }
  checker.finish();
  while (checker.next(s, u)) {
  }
  return checker.record();
}

/// Every input pose is a row of the result, bit for bit, in order, the first and last its ends.
void expect_every_row_kept(const std::vector<Pose>& input, const Retimed& r) {
  ASSERT_FALSE(r.q.empty());
  EXPECT_EQ(r.q.front(), input.front());
  EXPECT_EQ(r.q.back(), input.back());
  EXPECT_EQ(r.t.front(), 0.0);
  std::size_t at = 0;
  for (const Pose& p : input) {
    while (at < r.q.size() && r.q[at] != p) ++at;
    ASSERT_LT(at, r.q.size()) << "input pose " << p.transpose() << " is not among the rows";
  }
}

// With a speed limit alone the fastest motion runs at it: the duration is the integral of
// max_i |dz_i/ds| / v_max over the path, here by central differences of the inverse kinematics
// on the circle's own formula, by the trapezoidal rule on 40,000 intervals.
TEST(Retime, WithOnlyASpeedLimitTakesThePathLengthInTheFastestSlider) {
  const Robot robot = robot_with(200.0, std::nullopt, std::nullopt);
  const LimitEvaluator evaluator(robot);
  std::vector<double> t;
  std::vector<Pose> q;
  circle(1001, t, q);
  const Retimed r = retime(evaluator, t, q);
  ASSERT_TRUE(r.retimed());
  const auto rate = [&](double s) {
    const double h = 1e-5;
    const Vector6 dz =
        (inverse_kinematics(robot, circle_pose(s + h)).z - inverse_kinematics(robot, circle_pose(s - h)).z) / (2 * h);
    return dz.cwiseAbs().maxCoeff() / 200.0;
  };
  double integral = 0.0;
  const int n = 40000;
  for (int k = 0; k < n; ++k) {
    const double a = 8.0 * k / n, b = 8.0 * (k + 1) / n;
    integral += 0.5 * (b - a) * (rate(a) + rate(b));
  }
  EXPECT_NEAR(r.duration, integral, 0.002 * integral);
  EXPECT_GE(r.duration, integral * (1 - 1e-4)) << "faster than the speed limit allows";
  EXPECT_TRUE(r.recheck.feasible());
  EXPECT_TRUE(r.binding[static_cast<std::size_t>(Limit::slider_speed)]);
}

// With an acceleration limit alone on a straight vertical line (every slider moves with the
// platform), the fastest motion from rest to rest is bang-bang: 2 sqrt(L / a). The grid's
// answer converges to it in the first order of the interval (0.46% at 1,000 intervals, 0.23%
// at 2,000, 0.12% at 4,000: each interval's acceleration holds at both its ends).
TEST(Retime, WithOnlyAnAccelerationLimitOnAStraightLineIsBangBang) {
  const Robot robot = robot_with(std::nullopt, 5000.0, std::nullopt);
  const LimitEvaluator evaluator(robot);
  std::vector<double> t;
  std::vector<Pose> q;
  // At rest at both ends: a smooth step in z along the line.
  for (int k = 0; k <= 1000; ++k) {
    const double u = k / 1000.0;
    t.push_back(2.0 * u);
    q.emplace_back(0, 0, 400 + 300.0 * (u - std::sin(2 * std::numbers::pi * u) / (2 * std::numbers::pi)), 0, 0, 0);
  }
  const Retimed r = retime(evaluator, t, q);
  ASSERT_TRUE(r.retimed());
  EXPECT_TRUE(r.starts_at_rest && r.ends_at_rest);
  const double bang_bang = 2 * std::sqrt(300.0 / 5000.0);
  EXPECT_NEAR(r.duration, bang_bang, 0.003 * bang_bang);
  EXPECT_GE(r.duration, bang_bang) << "faster than the acceleration limit allows";
  EXPECT_TRUE(r.recheck.feasible());
  EXPECT_LE(r.recheck.worst()[static_cast<std::size_t>(Limit::slider_acceleration)].use, 1.0);
  EXPECT_GT(r.recheck.worst()[static_cast<std::size_t>(Limit::slider_acceleration)].use, 0.99);
}

// lab.json's masses, friction and limits on the sample circle, which is feasible as it is: it
// stays feasible (re-checked at every row), gets no slower, keeps every row's pose, and runs
// from rest to rest as the circle does.
TEST(Retime, AFeasibleTrajectoryStaysFeasibleAndGetsNoSlower) {
  const Robot robot = testing::limited_robot();
  const LimitEvaluator evaluator(robot);
  std::vector<double> t;
  std::vector<Pose> q;
  circle(401, t, q);
  ASSERT_TRUE(check(evaluator, t, q).feasible());
  const Retimed r = retime(evaluator, t, q);
  ASSERT_TRUE(r.retimed());
  EXPECT_LE(r.duration, r.original_duration);
  EXPECT_TRUE(r.recheck.feasible());
  EXPECT_EQ(r.recheck.samples(), r.t.size());
  EXPECT_NEAR(r.t.back(), r.duration, 1e-12);
  EXPECT_TRUE(r.starts_at_rest && r.ends_at_rest);
  expect_every_row_kept(q, r);
  for (std::size_t k = 1; k < r.t.size(); ++k) ASSERT_LE(r.t[k] - r.t[k - 1], kCheckStep * (1 + 1e-9));
}

// The same circle, too fast for a tight speed limit: the retimed motion is slower, and holds.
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

// The reproduction: a path of two rows (a straight rise of 100 mm in 1 s, lab.json) was
// retimed to 0.008 s and lost its start. Now it keeps both poses and moves as fast as the
// limits allow, no faster than the input at its ends (the two rows move at 100 mm/s there):
// accelerating from 100 mm/s to 500 mm/s and back within 10,000 mm/s^2 takes
// 2 (400 / 10000) + (100 - 2 x 12) / 500 = 0.232 s (12 mm for each ramp).
TEST(Retime, APathOfTwoRowsKeepsItsStart) {
  const Robot robot = testing::limited_robot();
  const LimitEvaluator evaluator(robot);
  const std::vector<double> t{0.0, 1.0};
  const std::vector<Pose> q{Pose(0, 0, 400, 0, 0, 0), Pose(0, 0, 500, 0, 0, 0)};
  const Retimed r = retime(evaluator, t, q);
  ASSERT_TRUE(r.retimed());
  EXPECT_FALSE(r.starts_at_rest);
  expect_every_row_kept(q, r);
  const double ramp = (500.0 * 500.0 - 100.0 * 100.0) / (2 * 10000.0);
  const double expected = 2 * (400.0 / 10000.0) + (100.0 - 2 * ramp) / 500.0;
  EXPECT_NEAR(r.duration, expected, 0.003 * expected);
  EXPECT_TRUE(r.recheck.feasible());
}

// The reproduction: lab.json with max_force 30 on the sample circle is feasible (peak 29.79 N),
// yet the retiming said no speed passes (its tangent bound of viscous friction added a
// constant at rest, Coulomb friction counted in full at rest where the law gives 0). Friction
// is now counted at each point's own speed: the circle is retimed, no slower than it is.
TEST(Retime, FrictionIsCountedAtTheSpeedItActsAt) {
  RobotParameters p = testing::limited_robot().parameters();
  p.limits.max_force = 30.0;
  const Robot robot(p);
  const LimitEvaluator evaluator(robot);
  std::vector<double> t;
  std::vector<Pose> q;
  circle(401, t, q);
  const FeasibilityRecord input = check(evaluator, t, q);
  ASSERT_TRUE(input.feasible());
  ASSERT_GT(input.worst()[static_cast<std::size_t>(Limit::force)].use, 0.99);
  const Retimed r = retime(evaluator, t, q);
  ASSERT_TRUE(r.retimed()) << static_cast<int>(r.fault) << " at s = " << r.fault_s;
  EXPECT_LE(r.duration, r.original_duration);
  EXPECT_TRUE(r.recheck.feasible());
  EXPECT_TRUE(r.binding[static_cast<std::size_t>(Limit::force)]);
}

// The reproduction: a looser max_force (50) gave a longer motion than a tighter one (40).
TEST(Retime, ALooserLimitNeverGivesALongerMotion) {
  std::vector<double> t;
  std::vector<Pose> q;
  // The tilt of assets/trajectories/tilt.csv: about x four times, 0.2 rad at the most, in 6 s.
  for (int k = 0; k <= 600; ++k) {
    const double s = 0.01 * k, u = s / 6.0;
    t.push_back(s);
    q.emplace_back(0, 0, 400, 0.2 * std::sin(8 * std::numbers::pi * u) * std::sin(std::numbers::pi * u), 0, 0);
  }
  double previous = std::numeric_limits<double>::infinity();
  for (double force : {30.0, 35.0, 40.0, 50.0, 60.0}) {
    RobotParameters p = testing::limited_robot().parameters();
    p.limits.max_force = force;
    const Robot robot(p);
    const LimitEvaluator evaluator(robot);
    const Retimed r = retime(evaluator, t, q);
    ASSERT_TRUE(r.retimed()) << force << ": fault " << static_cast<int>(r.fault) << " at s = " << r.fault_s << ", "
                             << limit_name(r.fault_limit) << " " << r.fault_use.use;
    EXPECT_LE(r.duration, previous) << "max_force " << force;
    previous = r.duration;
  }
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
  // Refused at a grid point at or past the first pose outside (by a dense sampling of the
  // line), within one grid interval of it (kMinRetimeIntervals equal lengths of the path:
  // 5 ms of s here), and the pose there breaks a limit.
  const LimitEvaluator e(robot);
  double first = -1;
  for (int k = 0; k <= 500000 && first < 0; ++k)
    if (broken_anywhere(e.pose_uses(Pose(0.001 * k, 0, 400, 0, 0, 0)), e.checked())) first = 0.00001 * k;
  EXPECT_GE(r.fault_s, first - 1e-5);
  EXPECT_LE(r.fault_s, first + 5.0 / kMinRetimeIntervals + 1e-9);
  EXPECT_TRUE(broken_anywhere(e.pose_uses(Pose(100.0 * r.fault_s, 0, 400, 0, 0, 0)), e.checked()));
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
