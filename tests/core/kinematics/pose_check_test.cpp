// The one pose check (docs/model.md "Workspace for a fixed orientation", conditions 1-4): each condition met and
// failed, bounds inclusive or strict as docs/model.md "Workspace for a fixed orientation" says, and NaN never inside.
#include "hexaglide/workspace/pose_check.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "hexaglide/kinematics/jacobian.hpp"

namespace hexaglide {
namespace {

TEST(PoseCheck, ReferencePoseIsInside) {
  const PoseCheck c = check_pose(Robot(), reference_pose());
  EXPECT_TRUE(c.inside());
  EXPECT_EQ(c.point, -1);
  EXPECT_NEAR(c.ik.z[0], 1157.6460, 1e-4);
}

TEST(PoseCheck, NonFinitePoseIsItsOwnFault) {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    for (int k = 0; k < 6; ++k) {
      Pose q = reference_pose();
      q[k] = bad;
      const PoseCheck c = check_pose(Robot(), q);
      EXPECT_EQ(c.fault, PoseFault::non_finite) << k;
      EXPECT_FALSE(c.ik.reachable());
      EXPECT_FALSE(c.ik.intersects());
    }
  }
}

TEST(PoseCheck, LegFaultsComeFirst) {
  // Far up: every slider above its rail (and the platform above the base's top, checked later).
  const PoseCheck c = check_pose(Robot(), Pose(0, 0, 1500, 0, 0, 0));
  EXPECT_EQ(c.fault, PoseFault::leg);
  EXPECT_EQ(c.leg, 0);
  EXPECT_EQ(c.ik.faults[3], LegFault::above_rail);
}

TEST(PoseCheck, TheFloorIsStrict) {
  // Level platform: its lowest points are at z. Sliders are at z + 757.646 mm, on the rails
  // from 300 mm, for every z >= -457.6 mm, so only the floor bounds z from below here.
  const Robot robot;
  const PoseCheck at_floor = check_pose(robot, Pose(0, 0, 0, 0, 0, 0));
  EXPECT_EQ(at_floor.fault, PoseFault::below_floor);
  EXPECT_DOUBLE_EQ(at_floor.p_W.z(), 0.0);
  EXPECT_TRUE(check_pose(robot, Pose(0, 0, 1e-9, 0, 0, 0)).inside());
  const PoseCheck tilted = check_pose(robot, Pose(0, 0, 60, 0.3, 0, 0));
  ASSERT_EQ(tilted.fault, PoseFault::below_floor);
  // The lowest point is the one named: no platform point lies lower.
  const Matrix3 R = platform_rotation(Pose(0, 0, 60, 0.3, 0, 0));
  for (const Vector3& p : platform_points_P(robot)) EXPECT_GE((Vector3(0, 0, 60) + R * p).z(), tilted.p_W.z() - 1e-12);
}

TEST(PoseCheck, OutsideTheBaseHexagon) {
  // The base's apothem is 959 cos 30 = 830.52 mm. With the platform level and yawed so that a
  // corner points along x, the corner is at x + 275.48 mm; but the bars limit x long before
  // that, so shrink the problem: a robot with long bars and long rails.
  RobotParameters p;
  p.bar_length = 3000;
  p.rail_length = 5000;
  const Robot robot(p);
  const double apothem = 959 * std::cos(std::numbers::pi / 6);
  const double corner = robot.corners_P()[0].x();
  const Pose on_side(apothem - corner, 0, 400, 0, 0, 0);  // corner exactly on the side: inside
  const PoseCheck on = check_pose(robot, on_side);
  ASSERT_NE(on.fault, PoseFault::leg) << unsigned(on.ik.faults[0]);
  EXPECT_TRUE(on.inside()) << describe(on.fault);
  const PoseCheck past = check_pose(robot, Pose(apothem - corner + 0.01, 0, 400, 0, 0, 0));
  EXPECT_EQ(past.fault, PoseFault::outside_base);
  EXPECT_EQ(platform_point(past.point).kind, PlatformPointKind::corner);
  EXPECT_EQ(platform_point(past.point).index, 0);
}

// Over seeded random poses around the workspace, each verdict against the conditions computed
// here independently: inside means all fifteen points in the prism and above the floor and
// every slider on its rail; a named point really breaks the named bound.
TEST(PoseCheck, VerdictsAgreeWithTheConditionsComputedIndependently) {
  const Robot robot;
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> xy(-900, 900), z(-200, 1900), angle(-1.2, 1.2);
  const double apothem = 959 * std::cos(std::numbers::pi / 6);
  const auto in_hexagon = [&](const Vector3& p) {
    for (int k = 0; k < 6; ++k)
      if (p.x() * std::cos(k * std::numbers::pi / 3) + p.y() * std::sin(k * std::numbers::pi / 3) > apothem)
        return false;
    return true;
  };
  int counts[8] = {};
  for (int n = 0; n < 200000; ++n) {
    const Pose q(xy(rng), xy(rng), z(rng), angle(rng), angle(rng), angle(rng));
    const PoseCheck c = check_pose(robot, q);
    ++counts[static_cast<int>(c.fault)];
    const Matrix3 R = platform_rotation(q);
    bool points_ok = true;
    for (const Vector3& p_P : platform_points_P(robot)) {
      const Vector3 p = q.position() + R * p_P;
      points_ok &= in_hexagon(p) && p.z() <= robot.rail_top() && p.z() > 0;
    }
    const bool legs_ok = c.ik.reachable();
    ASSERT_EQ(c.inside(), points_ok && legs_ok) << q.transpose();
    if (c.fault == PoseFault::outside_base) {
      ASSERT_FALSE(in_hexagon(c.p_W));
    }
    if (c.fault == PoseFault::above_base) {
      ASSERT_GT(c.p_W.z(), robot.rail_top());
    }
    if (c.fault == PoseFault::below_floor) {
      ASSERT_LE(c.p_W.z(), 0.0);
    }
  }
  // Each outcome that the box can produce was met.
  EXPECT_GT(counts[static_cast<int>(PoseFault::none)], 1000);
  EXPECT_GT(counts[static_cast<int>(PoseFault::leg)], 1000);
  EXPECT_GT(counts[static_cast<int>(PoseFault::below_floor)], 100);
}

TEST(PoseCheck, MinimumBarAngle) {
  const Robot robot;
  // At the reference pose each bar rises 757.646 mm over 1000: asin(0.757646) = 0.8599 rad.
  PoseCheckOptions o;
  o.min_bar_angle = 0.85;
  EXPECT_TRUE(check_pose(robot, reference_pose(), o).inside());
  o.min_bar_angle = 0.87;
  const PoseCheck c = check_pose(robot, reference_pose(), o);
  EXPECT_EQ(c.fault, PoseFault::bar_too_flat);
  EXPECT_EQ(c.leg, 0);
}

TEST(PoseCheck, RejectSingularIsOptional) {
  const Robot robot;
  PoseCheckOptions o;
  o.reject_singular = true;
  EXPECT_TRUE(check_pose(robot, reference_pose(), o).inside());
  EXPECT_GT(phi_q_reciprocal_condition(robot, inverse_kinematics(robot, reference_pose())),
            kDirectSingularityReciprocalCondition);
}

TEST(PoseCheck, FifteenPointsInAFixedOrder) {
  const Robot robot;
  const auto points = platform_points_P(robot);
  for (int k = 0; k < kPlatformPoints; ++k) {
    const PlatformPoint p = platform_point(k);
    const Vector3& expected = p.kind == PlatformPointKind::corner           ? robot.corners_P()[p.index]
                              : p.kind == PlatformPointKind::short_bar_root ? robot.short_bar_roots_P()[p.index]
                                                                            : robot.joints_P()[p.index];
    EXPECT_EQ(points[k], expected) << k;
  }
}

}  // namespace
}  // namespace hexaglide
