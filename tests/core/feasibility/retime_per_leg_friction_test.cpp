// The retiming with each rail's own friction (docs/model.md "The machine as built", "Retiming"):
// the friction given leg by leg retimes exactly as the same friction given for every rail at
// once, and a robot whose friction differs per leg is retimed within its limits. (Breaking it to
// check this test: the speed bounds' Coulomb band taking the rails' common value, or the
// frictionless robot of the retiming's coefficients keeping the legs' own friction: the
// durations differ.)
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "feasibility/limited_robot.hpp"
#include "hexaglide/feasibility/retime.hpp"

namespace hexaglide {
namespace {

/// A tilt about x and back in 3 s, level at both ends, 301 rows: the sliders reverse, where
/// the Coulomb band applies.
void tilt(std::vector<double>& t, std::vector<Pose>& q) {
  for (int k = 0; k <= 300; ++k) {
    const double s = 0.01 * k, u = s / 3.0;
    t.push_back(s);
    q.emplace_back(0, 20 * std::sin(2 * std::numbers::pi * u), 400,
                   0.15 * std::sin(2 * std::numbers::pi * u) * std::sin(std::numbers::pi * u), 0, 0);
  }
}

TEST(RetimePerLegFriction, FrictionGivenLegByLegRetimesAsTheSameGivenForEveryRail) {
  RobotParameters group = testing::limited_robot().parameters();
  group.limits.max_force = 40.0;
  RobotParameters legs = group;
  legs.legs.viscous_friction = legs.legs.coulomb_friction = 0.0;
  for (LegOverrides& leg : legs.leg_overrides) {
    leg.viscous_friction = group.legs.viscous_friction;
    leg.coulomb_friction = group.legs.coulomb_friction;
  }
  std::vector<double> t;
  std::vector<Pose> q;
  tilt(t, q);
  const Robot a(group), b(legs);
  const LimitEvaluator ea(a), eb(b);
  const Retimed ra = retime(ea, t, q), rb = retime(eb, t, q);
  ASSERT_TRUE(ra.retimed() && rb.retimed());
  EXPECT_TRUE(ra.binding[static_cast<std::size_t>(Limit::force)]) << "the force limit, where friction counts, binds";
  EXPECT_EQ(ra.duration, rb.duration);
  EXPECT_EQ(ra.s_dot, rb.s_dot);
}

TEST(RetimePerLegFriction, FrictionDifferentPerLegIsRetimedWithinTheLimits) {
  RobotParameters p = testing::limited_robot().parameters();
  p.limits.max_force = 40.0;
  for (int i = 0; i < kLegs; ++i) {
    p.leg_overrides[static_cast<std::size_t>(i)].coulomb_friction = 1.0 * i;
    p.leg_overrides[static_cast<std::size_t>(i)].viscous_friction = 5.0 + 8.0 * i;
  }
  std::vector<double> t;
  std::vector<Pose> q;
  tilt(t, q);
  const Robot robot(p);
  const LimitEvaluator evaluator(robot);
  const Retimed r = retime(evaluator, t, q);
  ASSERT_TRUE(r.retimed()) << static_cast<int>(r.fault) << " at s = " << r.fault_s;
  EXPECT_TRUE(r.recheck.feasible());
  EXPECT_TRUE(r.binding[static_cast<std::size_t>(Limit::force)]);
}

}  // namespace
}  // namespace hexaglide
