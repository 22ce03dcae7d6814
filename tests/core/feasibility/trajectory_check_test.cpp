// The feasibility check (docs/model.md "Feasibility of a trajectory"): each limit's use from
// the function the other commands use, the streamed spline against the whole one, and known
// violations found where an independent computation finds them.
#include "hexaglide/feasibility/trajectory_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "feasibility/limited_robot.hpp"
#include "hexaglide/ball/platform_motion.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/clearances.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "random_poses.hpp"
#include "singular_poses.hpp"

namespace hexaglide {
namespace {

std::size_t at(Limit l) { return static_cast<std::size_t>(l); }

/// Every sample of the check of rows (t, q): its time and uses.
struct Checked {
  std::vector<TrajectorySampler::Sample> samples;
  std::vector<LimitUses> uses;
  FeasibilityRecord record;
};

Checked check_all(const LimitEvaluator& evaluator, const std::vector<double>& t, const std::vector<Pose>& q) {
  TrajectoryChecker checker(evaluator);
  Checked out;
  TrajectorySampler::Sample s;
  LimitUses u;
  for (std::size_t k = 0; k < t.size(); ++k) {
    checker.push(t[k], q[k]);
    while (checker.next(s, u)) {
      out.samples.push_back(s);
      out.uses.push_back(u);
    }
  }
  checker.finish();
  while (checker.next(s, u)) {
    out.samples.push_back(s);
    out.uses.push_back(u);
  }
  out.record = checker.record();
  return out;
}

TEST(PhiQConditionNumber, AgreesWithTheSvdOfAnalyseJacobian) {
  const Robot robot;
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    // Every fifth pose is level and centred (coinciding singular values), the others random.
    const Pose q = k % 5 == 0 ? Pose(0, 0, 300 + k % 400, 0, 0, 0.0) : random_reachable_pose(robot, rng, 0.6);
    const IkResult ik = inverse_kinematics(robot, q);
    const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, ik);
    ASSERT_TRUE(a.has_value());
    const double fast = phi_q_condition_number(robot, ik);
    worst = std::max(worst, std::abs(fast - a->phi_q_condition_number) / a->phi_q_condition_number);
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(PhiQConditionNumber, IsHugeAtADirectSingularityAsTheSvdSays) {
  const Robot robot;
  const IkResult ik = inverse_kinematics(robot, testing::direct_singular_pose(robot));
  const double fast = phi_q_condition_number(robot, ik), svd = analyse_jacobian(robot, ik)->phi_q_condition_number;
  EXPECT_GT(fast, 1e12);
  EXPECT_EQ(fast, svd);  // past 1e4 it is the SVD's figure
}

// The uses at random instants against the functions the other commands report them with.
TEST(LimitEvaluator, EveryUseComesFromTheOneFunctionForIt) {
  const Robot robot = testing::limited_robot();
  const LimitEvaluator evaluator(robot);
  const LimitParameters& l = robot.parameters().limits;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> rate(-300.0, 300.0), turn(-1.0, 1.0);
  for (int k = 0; k < 300; ++k) {
    const Pose q = random_reachable_pose(robot, rng, 0.5);
    Vector6 twist, acceleration;
    twist << rate(rng), rate(rng), rate(rng), turn(rng), turn(rng), turn(rng);
    acceleration << 10 * rate(rng), 10 * rate(rng), 10 * rate(rng), turn(rng), turn(rng), turn(rng);
    const LimitUses u = evaluator.uses(q, twist, acceleration);
    const IkResult ik = inverse_kinematics(robot, q);
    const std::optional<ActuatorLoads> loads = actuator_loads(robot, q, twist, acceleration);
    ASSERT_TRUE(loads.has_value());
    EXPECT_NEAR(u[at(Limit::force)].use, loads->forces.cwiseAbs().maxCoeff() / *l.max_force, 1e-12);
    EXPECT_NEAR(u[at(Limit::slider_speed)].use, loads->slider_velocity.cwiseAbs().maxCoeff() / *l.max_slider_speed,
                1e-12);
    EXPECT_NEAR(u[at(Limit::slider_acceleration)].use,
                loads->slider_acceleration.cwiseAbs().maxCoeff() / *l.max_slider_acceleration, 1e-12);
    EXPECT_NEAR(u[at(Limit::condition)].value, analyse_jacobian(robot, ik)->phi_q_condition_number,
                1e-9 * u[at(Limit::condition)].value);
    const JointAngles angles = joint_angles(robot, ik, platform_rotation(q));
    EXPECT_NEAR(u[at(Limit::slider_joint_angle)].value, angles.slider.maxCoeff(), 1e-12);
    EXPECT_NEAR(u[at(Limit::platform_joint_angle)].value, angles.platform.maxCoeff(), 1e-12);
    const Clearances c = clearances(robot, ik);
    EXPECT_NEAR(u[at(Limit::bar_bar_distance)].value, c.bar_bar.distance, 1e-9);
    EXPECT_NEAR(u[at(Limit::bar_bar_distance)].use, l.bar_diameter / c.bar_bar.distance, 1e-12);
    EXPECT_NEAR(u[at(Limit::bar_rail_distance)].value, c.bar_rail.distance, 1e-9);
    const double mid = 0.5 * (robot.rail_bottom() + robot.rail_top());
    EXPECT_NEAR(u[at(Limit::rail)].use, (ik.z.array() - mid).abs().maxCoeff() / (0.5 * robot.parameters().rail_length),
                1e-12);
  }
}

// The four workspace conditions: a use past 1 exactly where check_pose finds that fault.
TEST(LimitEvaluator, TheWorkspaceUsesBreakWhereCheckPoseRefuses) {
  // The thesis' robot at random poses, and long bars whose rails are fitted to each pose's
  // sliders, so that the platform also leaves the base's sides while every leg is on its rail.
  std::vector<Robot> robots{Robot()};
  std::vector<Pose> fitted{Pose()};
  std::mt19937_64 fit(9);
  std::uniform_real_distribution<double> far(450.0, 800.0), side(-300.0, 300.0), low(50.0, 500.0), tilt(-0.3, 0.3);
  while (robots.size() < 400) {
    RobotParameters p;
    p.bar_length = 1600.0;
    const Pose q(far(fit), side(fit), low(fit), tilt(fit), tilt(fit), tilt(fit));
    const IkResult ik = inverse_kinematics(Robot(p), q);
    if (!ik.intersects()) continue;
    p.rail_bottom = ik.z.minCoeff() - 1.0;
    p.rail_length = ik.z.maxCoeff() - ik.z.minCoeff() + 2.0;
    if (p.rail_bottom <= 0.0) continue;
    robots.emplace_back(p);
    fitted.push_back(q);
  }
  int faults[8] = {};
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const Robot& robot = robots[r];
    const LimitEvaluator evaluator(robot);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> xy(-700.0, 700.0), z(-200.0, 2200.0), angle(-0.8, 0.8), near(-2.0, 2.0);
    for (int k = 0; k < (r == 0 ? 20000 : 20); ++k) {
      const Pose q = r == 0 ? Pose(xy(rng), xy(rng), z(rng), angle(rng), angle(rng), angle(rng))
                            : Pose(fitted[r] + Vector6(near(rng), near(rng), near(rng), 0, 0, 0));
      const PoseCheck c = check_pose(robot, q);
      const LimitUses u = evaluator.pose_uses(q);
      ++faults[static_cast<int>(c.fault)];
      const bool reach = exceeds(Limit::reach, u[at(Limit::reach)].use);
      const bool rail = exceeds(Limit::rail, u[at(Limit::rail)].use);
      const bool prism = exceeds(Limit::prism, u[at(Limit::prism)].use);
      const bool floor = exceeds(Limit::floor, u[at(Limit::floor)].use);
      bool no_intersection = false;
      for (LegFault f : c.ik.faults) no_intersection = no_intersection || f == LegFault::no_intersection;
      EXPECT_EQ(reach, no_intersection) << q.transpose();
      if (no_intersection) continue;
      EXPECT_EQ(rail, c.fault == PoseFault::leg) << q.transpose();
      if (rail) continue;
      EXPECT_EQ(prism, c.fault == PoseFault::outside_base || c.fault == PoseFault::above_base) << q.transpose();
      if (prism) continue;
      EXPECT_EQ(floor, c.fault == PoseFault::below_floor) << q.transpose();
    }
  }
  // The sampling met every fault.
  for (PoseFault f : {PoseFault::none, PoseFault::leg, PoseFault::outside_base, PoseFault::below_floor})
    EXPECT_GT(faults[static_cast<int>(f)], 10) << describe(f) << ": " << faults[static_cast<int>(f)];
}

/// A smooth motion of `rows` rows over `duration` s.
void smooth_motion(int rows, double duration, std::vector<double>& t, std::vector<Pose>& q) {
  for (int k = 0; k < rows; ++k) {
    const double s = duration * k / (rows - 1), w = 2 * std::numbers::pi * s / duration;
    t.push_back(s);
    q.emplace_back(80 * std::sin(w), 60 * std::sin(2 * w), 420 + 40 * std::cos(3 * w), 0.1 * std::sin(w),
                   -0.08 * std::cos(2 * w), 0.05 * std::sin(3 * w));
  }
}

/// The samples of rows (t, q) as the sampler gives them, pushed one at a time and drained as
/// they come, or all pushed first.
std::vector<TrajectorySampler::Sample> sampled(const std::vector<double>& t, const std::vector<Pose>& q,
                                               bool drain_as_they_come = true) {
  TrajectorySampler sampler;
  TrajectorySampler::Sample s;
  std::vector<TrajectorySampler::Sample> samples;
  for (std::size_t k = 0; k < t.size(); ++k) {
    sampler.push(t[k], q[k]);
    if (drain_as_they_come)
      while (sampler.next(s)) samples.push_back(s);
  }
  sampler.finish();
  while (sampler.next(s)) samples.push_back(s);
  return samples;
}

// Every row at its own time with its own pose, at most 1 ms between samples, the same samples
// whether taken as they come or all at the end; on a parabola in every coordinate (uneven
// rows) each sample's pose, velocity and acceleration are the parabola's, to rounding, but in
// the end intervals, where a row's speed reads no faster than the rows next to it (here the
// parabola speeds up into its last row): there it reads between those.
TEST(TrajectorySampler, GivesEveryRowAndIsExactOnAParabola) {
  std::vector<double> t{0.0};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> gap(0.2e-3, 7e-3);
  while (t.size() < 3000) t.push_back(t.back() + gap(rng));
  const Vector6 a = (Vector6() << 1.0, -2.0, 400.0, 0.01, -0.02, 0.03).finished();
  const Vector6 b = (Vector6() << 30.0, 10.0, -5.0, 0.05, 0.02, -0.01).finished();
  const Vector6 c = (Vector6() << 20.0, -15.0, 12.0, -0.04, 0.03, 0.02).finished();
  std::vector<Pose> q;
  for (double x : t) q.emplace_back(a + b * x + c * x * x);
  const std::vector<TrajectorySampler::Sample> samples = sampled(t, q), later = sampled(t, q, false);
  ASSERT_EQ(samples.size(), later.size());
  std::size_t rows = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const TrajectorySampler::Sample& x = samples[k];
    ASSERT_EQ(x.t, later[k].t);
    ASSERT_EQ(x.q, later[k].q);
    ASSERT_EQ(x.q_ddot, later[k].q_ddot);
    if (k > 0) {
      ASSERT_GT(x.t, samples[k - 1].t);
      ASSERT_LE(x.t - samples[k - 1].t, kCheckStep * (1 + 1e-9));
    }
    if (x.at_row) {
      ASSERT_EQ(x.t, t[x.row]);
      ASSERT_EQ(x.q, q[x.row]);
      ++rows;
    }
    const Vector6 pose = a + b * x.t + c * x.t * x.t, rate = b + 2.0 * c * x.t, rate2 = 2.0 * c;
    ASSERT_LT((x.q - pose).cwiseAbs().maxCoeff(), 1e-9) << x.t;
    ASSERT_LT((x.q_ddot - rate2).cwiseAbs().maxCoeff(), 1e-3) << x.t;
    if (x.row == 0 || x.row + 2 >= t.size()) continue;  // the end intervals
    ASSERT_LT((x.q_dot - rate).cwiseAbs().maxCoeff(), 1e-6) << x.t;
  }
  EXPECT_EQ(rows, t.size());
}

// A sampled bang-bang motion (accelerate at A, then brake at A, the switch anywhere between
// two rows 10 ms apart) reads at most A: its velocity and acceleration at every sample are
// means of the motion's own (docs/model.md "Feasibility of a trajectory"), where a natural
// spline through the same rows rang to 114% of it; and a motion that starts at 150% of A reads
// 150% at its first row, not the natural spline's 0.
TEST(TrajectorySampler, ReadsASampledBangBangMotionAtItsOwnAcceleration) {
  const double A = 900.0;
  double worst = 0.0, worst_speed = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const double tau = 0.5 + 0.01 * trial / 40.0;  // the switch
    const auto z = [&](double x) {
      return x <= tau ? 0.5 * A * x * x : 0.5 * A * tau * tau + A * tau * (x - tau) - 0.5 * A * (x - tau) * (x - tau);
    };
    std::vector<double> t;
    std::vector<Pose> q;
    for (int k = 0; k <= 100; ++k) {
      t.push_back(0.01 * k);
      q.emplace_back(0, 0, 400 + z(0.01 * k), 0, 0, 0);
    }
    for (const TrajectorySampler::Sample& s : sampled(t, q)) {
      worst = std::max(worst, std::abs(s.q_ddot[2]));
      const double true_speed = s.t <= tau ? A * s.t : A * tau - A * (s.t - tau);
      worst_speed = std::max(worst_speed, std::abs(s.q_dot[2]) - std::abs(true_speed));
    }
  }
  EXPECT_LE(worst, A * (1 + 1e-9));
  EXPECT_GE(worst, A * (1 - 1e-9));
  // Between rows the velocity is the cubic's, off by at most h A / 12 where the acceleration jumps.
  EXPECT_LE(worst_speed, 0.01 * A / 12 * 1.01);

  // 150% of 1000 mm/s^2 for 0.2 s, then coasting.
  std::vector<double> t;
  std::vector<Pose> q;
  for (int k = 0; k <= 50; ++k) {
    const double x = 0.01 * k;
    t.push_back(x);
    q.emplace_back(0, 0, 400 + (x < 0.2 ? 750 * x * x : 30 + 300 * (x - 0.2)), 0, 0, 0);
  }
  const std::vector<TrajectorySampler::Sample> s = sampled(t, q);
  EXPECT_NEAR(s.front().q_ddot[2], 1500.0, 1e-6);
  EXPECT_NEAR(s.front().q_dot[2], 0.0, 1e-9);
  EXPECT_NEAR(s.back().q_ddot[2], 0.0, 1e-6);
  EXPECT_NEAR(s.back().q_dot[2], 300.0, 1e-9);
}

// Two rows: the straight line between them, its velocity at every sample, no acceleration.
TEST(TrajectorySampler, TwoRowsAreAStraightLine) {
  const std::vector<double> t{1.0, 1.0123};
  const std::vector<Pose> q{Pose(0, 0, 400, 0, 0, 0), Pose(10, 0, 420, 0, 0.01, 0)};
  const std::vector<TrajectorySampler::Sample> s = sampled(t, q);
  ASSERT_EQ(s.size(), 14u);
  for (const TrajectorySampler::Sample& x : s) {
    const Vector6 rate = (q[1] - q[0]) / (t[1] - t[0]);
    EXPECT_LT((x.q_dot - rate).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(x.q_ddot, Vector6::Zero());
    EXPECT_LT((x.q - (q[0] + rate * (x.t - t[0]))).cwiseAbs().maxCoeff(), 1e-9);
  }
}

// A vertical oscillation z = 420 + A sin(w t): every slider moves with z, so its speed is
// A w |cos(w t)|; the first violation is the first sample where that passes the limit.
TEST(TrajectoryChecker, FindsASliderSpeedViolationAtTheSampleItHappens) {
  RobotParameters p;
  p.limits.max_slider_speed = 300.0;
  const Robot robot(p);
  const LimitEvaluator evaluator(robot);
  const double amplitude = 60.0, w = 2 * std::numbers::pi * 0.6;  // peak speed 226 mm/s at first
  std::vector<double> t;
  std::vector<Pose> q;
  // The amplitude grows with time, so that the speed passes 300 mm/s partway.
  const auto z = [&](double s) { return 420.0 + amplitude * (1 + s) * std::sin(w * s); };
  const auto z_dot = [&](double s) { return amplitude * std::sin(w * s) + amplitude * (1 + s) * w * std::cos(w * s); };
  for (int k = 0; k <= 3000; ++k) {
    t.push_back(k * 1e-3);
    q.emplace_back(0, 0, z(k * 1e-3), 0, 0, 0);
  }
  const Checked c = check_all(evaluator, t, q);
  ASSERT_FALSE(c.record.feasible());
  const Violation& v = *c.record.first_violation();
  EXPECT_EQ(v.limit, Limit::slider_speed);
  std::size_t first = 0;
  while (std::abs(z_dot(t[first])) <= 300.0) ++first;
  EXPECT_DOUBLE_EQ(v.t, t[first]);
  EXPECT_EQ(v.use.legs.count, 6);
  EXPECT_NEAR(v.use.value, std::abs(z_dot(t[first])), 1e-3);
  // Each sample's speed is the analytic one (the rows' parabolas: second order, h^2 z''' / 6 =
  // 1e-3 mm/s here), but the last, which reads no faster than the rows before it.
  for (std::size_t k = 0; k + 1 < c.samples.size(); ++k)
    ASSERT_NEAR(c.uses[k][at(Limit::slider_speed)].value, std::abs(z_dot(c.samples[k].t)), 2e-3);
  const double last_mean = std::abs(z(t.back()) - z(t[t.size() - 2])) / (t.back() - t[t.size() - 2]);
  EXPECT_LE(c.uses.back()[at(Limit::slider_speed)].value, std::max(last_mean, std::abs(z_dot(t[t.size() - 2]))) + 2e-3);
}

// A yaw that turns bars 2 and 3 into each other (x offset: that pair, not its symmetric ones).
TEST(TrajectoryChecker, FindsTwoBarsCrossingAtTheRightTimeAndLegs) {
  RobotParameters p;
  p.limits.bar_diameter = 30.0;
  const Robot robot(p);
  const LimitEvaluator evaluator(robot);
  std::vector<double> t;
  std::vector<Pose> q;
  for (int k = 0; k <= 20; ++k) {
    t.push_back(0.05 * k);
    q.emplace_back(15.0, 0, 400, 0, 0, 1.0 + 0.5 * 0.05 * k);  // linear: the spline is exact
  }
  const Checked c = check_all(evaluator, t, q);
  ASSERT_FALSE(c.record.feasible());
  const Violation& v = *c.record.first_violation();
  EXPECT_EQ(v.limit, Limit::bar_bar_distance);
  // The independent search: every pair of bars at every millisecond.
  double first_t = std::numeric_limits<double>::quiet_NaN();
  int first_i = 0, first_j = 0;
  for (int k = 0; k <= 1000 && std::isnan(first_t); ++k) {
    const double s = k * 1e-3;
    const IkResult ik = inverse_kinematics(robot, Pose(15.0, 0, 400, 0, 0, 1.0 + 0.5 * s));
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kLegs; ++i)
      for (int j = i + 1; j < kLegs; ++j) {
        const double d = segment_distance(slider_point_W(robot, ik, i), ik.p_WB[static_cast<std::size_t>(i)],
                                          slider_point_W(robot, ik, j), ik.p_WB[static_cast<std::size_t>(j)]);
        if (d < best) {
          best = d;
          first_i = i + 1;
          first_j = j + 1;
        }
      }
    if (best < 30.0) first_t = s;
  }
  EXPECT_NEAR(v.t, first_t, 1e-12);
  ASSERT_EQ(v.use.legs.count, 2);
  EXPECT_EQ(v.use.legs.leg[0], first_i);
  EXPECT_EQ(v.use.legs.leg[1], first_j);
  EXPECT_GT(v.use.value, 0.0);
  EXPECT_LT(v.use.value, 30.0);
}

// A tilt that takes the platform joints' largest angle up through the limit and back down:
// the sample at the limit is not a violation (bounds are inclusive), the next one is, from
// either side.
TEST(TrajectoryChecker, CatchesAJointAngleAtItsLimitFromBothSides) {
  const Robot free_robot;
  std::vector<double> t;
  std::vector<Pose> q;
  for (int k = 0; k <= 400; ++k) {
    t.push_back(k * 1e-3);
    const double s = k * 1e-3;
    q.emplace_back(0, 0, 450, 0.5 * s * (0.4 - s) / 0.04, 0, 0);  // rx rises to 0.5 at 0.2 s, back to 0
  }
  // The platform joints' angle at sample 150 is the limit.
  const IkResult ik150 = inverse_kinematics(free_robot, q[150]);
  const double limit = joint_angles(free_robot, ik150, platform_rotation(q[150])).platform.maxCoeff();
  RobotParameters p;
  p.limits.platform_max_angle = limit;
  const Robot robot(p);
  const LimitEvaluator evaluator(robot);
  const Checked c = check_all(evaluator, t, q);
  ASSERT_FALSE(c.record.feasible());
  EXPECT_EQ(c.record.first_violation()->limit, Limit::platform_joint_angle);
  EXPECT_DOUBLE_EQ(c.record.first_violation()->t, t[151]);
  EXPECT_EQ(c.uses[150][at(Limit::platform_joint_angle)].use, 1.0);
  EXPECT_FALSE(exceeds(Limit::platform_joint_angle, c.uses[150][at(Limit::platform_joint_angle)].use));
  // Each sample broken exactly where its own angle, computed apart, passes the limit: up
  // through it near 0.15 s and down through it near 0.25 s (rows 1 ms apart: samples = rows).
  ASSERT_EQ(c.samples.size(), t.size());
  std::size_t broken = 0, last = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const IkResult ik = inverse_kinematics(free_robot, q[k]);
    const bool past = joint_angles(free_robot, ik, platform_rotation(q[k])).platform.maxCoeff() > limit;
    ASSERT_EQ(exceeds(Limit::platform_joint_angle, c.uses[k][at(Limit::platform_joint_angle)].use), past) << k;
    if (past) last = k;
    broken += past ? 1 : 0;
  }
  EXPECT_EQ(c.record.violating_samples(), broken);
  EXPECT_GE(last, 248u);
  EXPECT_LE(last, 250u);
  // Reversed in time, the angle comes down through the limit first: the first violation is
  // the reversed last one.
  std::vector<Pose> reversed(q.rbegin(), q.rend());
  const Checked r = check_all(evaluator, t, reversed);
  EXPECT_DOUBLE_EQ(r.record.first_violation()->t, t[t.size() - 1 - last]);
}

TEST(FeasibilityRecord, KeepsEachLimitsWorstUseAndWhere) {
  const Robot robot = testing::limited_robot();
  const LimitEvaluator evaluator(robot);
  std::vector<double> t;
  std::vector<Pose> q;
  smooth_motion(201, 10.0, t, q);
  const Checked c = check_all(evaluator, t, q);
  EXPECT_TRUE(c.record.feasible()) << limit_name(c.record.first_violation()->limit);
  EXPECT_EQ(c.record.samples(), 10001u);
  for (int k = 0; k < kLimitCount; ++k) {
    if (!evaluator.checked()[static_cast<std::size_t>(k)]) continue;
    double worst = -1.0, when = 0.0;
    for (std::size_t j = 0; j < c.uses.size(); ++j)
      if (c.uses[j][static_cast<std::size_t>(k)].use > worst) {
        worst = c.uses[j][static_cast<std::size_t>(k)].use;
        when = c.samples[j].t;
      }
    EXPECT_EQ(c.record.worst()[static_cast<std::size_t>(k)].use, worst) << limit_name(limit_at(k));
    EXPECT_EQ(c.record.worst()[static_cast<std::size_t>(k)].t, when) << limit_name(limit_at(k));
  }
}

}  // namespace
}  // namespace hexaglide
