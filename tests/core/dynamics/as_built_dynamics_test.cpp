// The dynamics of the machine as built (docs/model.md "The machine as built", "Dynamics per
// leg"): each leg's rail, bar, joint and encoder perturbed at the model's scales (and rails
// tilted far more, where the tilt must show), each leg's masses and friction its own, the
// platform's centre of mass off C and its inertia a full tensor. Against oracles written in
// tests/mechanism_oracle.hpp from positions alone: the power balance along a motion (the
// actuators' power less the friction's is the rate of the energy, both by finite differences),
// statics by virtual work, a slider's mass adding its own m (z_ddot + g a_z) to its own actuator
// only (mechanism_dynamics_test.cpp), a free platform keeping its centre of mass and its angular
// momentum about it; and the
// inverse dynamics' forces giving back their accelerations through forward dynamics' rate, and
// the symmetric robot spelled out leg by leg giving the default's numbers to the last bit.
// Breaking the model to check these tests (each breakage tried, the tests that failed): the
// slider moving along e_z instead of its rail (the power balance, virtual work, the slider's own
// mass, the round trip), the slider's velocity along e_z in the mass matrix alone (the round
// trip), the platform's weight at C instead of at its centre of mass (the power balance,
// virtual work), leg 1's masses for every leg (the power balance, virtual work, the slider's
// own mass), m a_C for m a_G with the mass matrix' coupling left out (the power balance, the
// free platform), a slider's weight without its rail's a_z (the power balance, virtual work,
// the slider's own mass).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "as_built_robot.hpp"
#include "hexaglide/dynamics/forward_dynamics.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/dynamics/mechanism_dynamics.hpp"
#include "hexaglide/dynamics/platform_dynamics.hpp"
#include "mechanism_oracle.hpp"
#include "smooth_motion.hpp"

namespace hexaglide {
namespace {

using test::as_built_parameters;
using test::strongly_tilted_parameters;

/// The robots every identity runs on, by name: as built at the model's scales, and with its
/// rails tilted up to 0.1 rad.
struct NamedRobot {
  const char* name;
  RobotParameters parameters;
};

std::array<NamedRobot, 2> as_built_robots(bool friction = true) {
  return {NamedRobot{"as built", as_built_parameters(11, {}, friction)},
          NamedRobot{"tilted rails", strongly_tilted_parameters(12, 0.1, friction)}};
}

// Along a motion, the power of the actuator forces (-tau_i along each reading's rate) less the
// friction's (f_i z_dot_i) is the rate of the kinetic plus potential energy, every term here
// from positions: readings' rates and the energy's rate by central differences.
TEST(AsBuiltDynamics, ActuatorPowerLessFrictionIsTheRateOfTheEnergy) {
  const testing::SmoothMotion motion;
  const auto q = [&](double s) { return motion.pose(s); };
  for (const NamedRobot& named : as_built_robots()) {
    const Robot robot(named.parameters);
    for (const double t : {0.15, 0.42, 0.77, 1.3}) {
      const std::optional<ActuatorLoads> loads = actuator_loads(robot, q(t), motion.twist(t), motion.acceleration(t));
      ASSERT_TRUE(loads) << named.name;
      double scale = 0.0;
      const double imbalance = test::power_imbalance(robot, q, t, loads->forces, scale);
      EXPECT_GT(scale, 1.0) << named.name << ": W, the motion is not trivial";
      EXPECT_LT(std::abs(imbalance), 1e-6 * scale) << named.name << " at t " << t << ": " << imbalance << " W";
    }
  }
}

// Held still, the actuators balance gravity as virtual work says, whatever the rails' tilt: the
// oracle's partial velocities are inverse kinematics' by central differences.
TEST(AsBuiltDynamics, StaticForcesAreThoseOfVirtualWork) {
  for (const NamedRobot& named : as_built_robots()) {
    const Robot robot(named.parameters);
    for (const Pose& q :
         {reference_pose(), Pose(40.0, -30.0, 450.0, 0.12, -0.08, 0.2), Pose(-60.0, 20.0, 380.0, -0.1, 0.15, -0.3)}) {
      const std::optional<ActuatorLoads> loads = actuator_loads(robot, q, Vector6::Zero(), Vector6::Zero());
      ASSERT_TRUE(loads) << named.name;
      const Vector6 oracle = test::static_forces_by_virtual_work(robot, q);
      EXPECT_LT((loads->forces - oracle).norm(), 1e-7 * oracle.norm()) << named.name << " at " << q.transpose();
    }
  }
}

// On tilted rails the rails carry part of the weight: the actuators' sum is not the weight, by
// about the tilt's share; vertical rails carry none (the two tests above see the difference).
TEST(AsBuiltDynamics, TiltedRailsCarryAShareOfTheWeight) {
  RobotParameters vertical = strongly_tilted_parameters(12, 0.1);
  for (LegOverrides& leg : vertical.leg_overrides) leg.rail_direction.reset();
  const Robot tilted(strongly_tilted_parameters(12, 0.1)), upright(vertical);
  const RobotParameters& p = upright.parameters();
  double weight = p.platform.mass + p.payload.mass;
  for (const Leg& leg : upright.legs()) weight += leg.dynamics.slider_mass + leg.dynamics.bar_mass;
  weight *= p.gravity;
  const Vector6 up = actuator_loads(upright, reference_pose(), Vector6::Zero(), Vector6::Zero())->forces;
  const Vector6 slanted = actuator_loads(tilted, reference_pose(), Vector6::Zero(), Vector6::Zero())->forces;
  EXPECT_NEAR(-up.sum(), weight, 1e-9 * weight);
  EXPECT_GT(std::abs(-slanted.sum() - weight), 1e-3 * weight);
}

// The accelerations inverse dynamics was given come back from forward dynamics' state rate under
// its forces: through the mass matrix (legs' masses, the centre of mass off C alone) and
// through the platform's closed form with a full inertia tensor.
TEST(AsBuiltDynamics, InverseThenForwardDynamicsGiveTheAccelerationBack) {
  RobotParameters offset_only = as_built_parameters(14);
  offset_only.payload.mass = 0.0;
  for (LegOverrides& leg : offset_only.leg_overrides) leg.slider_mass = leg.bar_mass = 0.0;
  RobotParameters tensor_only = offset_only;
  tensor_only.platform.centre_of_mass.reset();
  const std::array<NamedRobot, 4> robots = {as_built_robots()[0], as_built_robots()[1],
                                            NamedRobot{"centre of mass off C", offset_only},
                                            NamedRobot{"full inertia tensor", tensor_only}};
  const testing::SmoothMotion motion;
  for (const NamedRobot& named : robots) {
    const Robot robot(named.parameters);
    EXPECT_EQ(uses_mechanism_dynamics(robot), named.parameters.platform.centre_of_mass.has_value()) << named.name;
    for (const double t : {0.2, 0.55, 1.1}) {
      const Vector6 acc = motion.acceleration(t);
      const std::optional<ActuatorLoads> loads = actuator_loads(robot, motion.pose(t), motion.twist(t), acc);
      ASSERT_TRUE(loads) << named.name;
      PlatformState s = PlatformState::at_rest(motion.pose(t));
      s.v_WC = motion.twist(t).head<3>();
      s.w_W = motion.twist(t).tail<3>();
      ConstantForces forces(loads->forces);
      StateRate rate;
      ASSERT_EQ(platform_state_rate(robot, forces, t, s, rate), StepStatus::ok);
      Vector6 back;
      back << rate.segment<3>(3), rate.segment<3>(10);
      EXPECT_LT((back - acc).norm(), 1e-8 * acc.norm()) << named.name << " at t " << t;
    }
  }
}

// Without gravity or forces a platform whose centre of mass is off C is a free body: its centre
// of mass stays put while C circles it, its energy and its angular momentum about the centre of
// mass stay, and neither depends on the (massless) legs.
TEST(AsBuiltDynamics, AFreePlatformKeepsItsCentreOfMassEnergyAndAngularMomentum) {
  RobotParameters p = as_built_parameters(15, {}, false);
  p.gravity = 0.0;
  p.payload.mass = 0.0;
  for (LegOverrides& leg : p.leg_overrides) leg.slider_mass = leg.bar_mass = 0.0;
  p.platform.centre_of_mass = Vector3(25.0, -15.0, 10.0);
  const Robot robot(p);
  const Vector3 c = *p.platform.centre_of_mass;
  const double m = p.platform.mass;
  const Matrix3 I_G = test::inertia_about_C(robot) - m * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
  PlatformState s = PlatformState::at_rest(Pose(0, 0, 450, 0.05, -0.03, 0.0));
  s.w_W = s.R_WP() * Vector3(0.35, -0.25, 0.6);
  s.v_WC = -s.w_W.cross(s.R_WP() * c);  // the centre of mass at rest
  const auto centre = [&](const PlatformState& x) { return Vector3(x.p_WC + x.R_WP() * c); };
  const auto momentum = [&](const PlatformState& x) { return Vector3(x.R_WP() * I_G * x.w_P()); };
  const auto energy = [&](const PlatformState& x) { return 0.5 * x.w_P().dot(I_G * x.w_P()) * 1e-6; };
  const Vector3 G0 = centre(s), L0 = momentum(s);
  const double E0 = energy(s);
  EXPECT_NEAR(kinetic_energy(robot, s), E0, 1e-12 * E0) << "the code's energy about C";
  ConstantForces zero(Vector6::Zero());
  for (int k = 0; k < 400; ++k) ASSERT_EQ(rk4_step(robot, zero, k * 5e-4, 5e-4, s), StepStatus::ok);
  EXPECT_LT((centre(s) - G0).norm(), 1e-7) << "mm";
  EXPECT_LT((momentum(s) - L0).norm(), 1e-9 * L0.norm());
  EXPECT_NEAR(energy(s), E0, 1e-9 * E0);
  EXPECT_NEAR(kinetic_energy(robot, s), E0, 1e-9 * E0);
  EXPECT_GT((s.p_WC - PlatformState::at_rest(Pose(0, 0, 450, 0.05, -0.03, 0.0)).p_WC).norm(), 1.0)
      << "C moved: the test is not trivial";
}

/// The symmetric robot with lab.json's masses, its legs spelled out one by one with the
/// values they have anyway, and the platform's centre of mass given as C.
RobotParameters spelled_out(const RobotParameters& group) {
  const Robot nominal(group);
  RobotParameters p = group;
  for (int i = 0; i < kLegs; ++i) {
    const Leg& leg = nominal.leg(i);
    p.leg_overrides[static_cast<std::size_t>(i)] = LegOverrides{
        .rail_point = leg.rail_point_W,
        .rail_direction = Vector3(0.0, 0.0, 1.0),
        .bar_length = leg.bar_length,
        .platform_joint = leg.joint_P,
        .encoder_offset = 0.0,
        .slider_mass = group.legs.slider_mass,
        .bar_mass = group.legs.bar_mass,
        .viscous_friction = group.legs.viscous_friction,
        .coulomb_friction = group.legs.coulomb_friction,
    };
  }
  p.platform.centre_of_mass = Vector3::Zero();
  return p;
}

// Spelled out or not, the symmetric robot's numbers are the same to the last bit: the forces
// of inverse dynamics, forward dynamics' rate and the mass matrix, with and without masses;
// the thesis' plate given as a tensor in kg m^2 is the default to rounding.
TEST(AsBuiltDynamics, TheSymmetricRobotSpelledOutIsTheDefault) {
  RobotParameters lab;
  lab.legs = LegParameters{.slider_mass = 1.2, .bar_mass = 0.35, .viscous_friction = 20.0, .coulomb_friction = 2.0};
  lab.payload = PayloadParameters{.mass = 0.4, .position_P = Vector3(30.0, -20.0, 25.0)};
  const testing::SmoothMotion motion;
  for (const RobotParameters& group : {RobotParameters{}, lab}) {
    const Robot a(group), b(spelled_out(group));
    EXPECT_TRUE(b.has_symmetric_legs());
    EXPECT_EQ(uses_mechanism_dynamics(a), uses_mechanism_dynamics(b));
    for (const double t : {0.0, 0.3, 0.9}) {
      const Pose q = motion.pose(t);
      const ActuatorLoads la = *actuator_loads(a, q, motion.twist(t), motion.acceleration(t));
      const ActuatorLoads lb = *actuator_loads(b, q, motion.twist(t), motion.acceleration(t));
      EXPECT_EQ(la.forces, lb.forces);
      EXPECT_EQ(la.slider_acceleration, lb.slider_acceleration);
      PlatformState s = PlatformState::at_rest(q);
      s.v_WC = motion.twist(t).head<3>();
      s.w_W = motion.twist(t).tail<3>();
      ConstantForces forces(la.forces);
      StateRate ra, rb;
      ASSERT_EQ(platform_state_rate(a, forces, t, s, ra), StepStatus::ok);
      ASSERT_EQ(platform_state_rate(b, forces, t, s, rb), StepStatus::ok);
      EXPECT_EQ(ra, rb);
      const MechanismInstant ia = *mechanism_instant(a, q.position(), platform_rotation(q), motion.twist(t));
      const MechanismInstant ib = *mechanism_instant(b, q.position(), platform_rotation(q), motion.twist(t));
      EXPECT_EQ(mass_matrix(a, ia), mass_matrix(b, ib));
    }
  }
  RobotParameters plate;
  const double in_plane = 3.0 * 3.0 * 170755.2 * (4.0 / 9.0) / 24.0 * 1e-6;  // m b^2 / 24, b^2 = 3 h_1^2, kg m^2
  plate.platform.inertia = Vector3(in_plane, in_plane, 2.0 * in_plane).asDiagonal();
  const Robot a, b(plate);
  const Pose q(20, -10, 420, 0.1, -0.05, 0.2);
  const Vector6 twist = (Vector6() << 50, -30, 20, 0.4, -0.3, 0.5).finished();
  const Vector6 acc = (Vector6() << 500, 300, -200, 2.0, -1.5, 3.0).finished();
  const Vector6 fa = actuator_loads(a, q, twist, acc)->forces, fb = actuator_loads(b, q, twist, acc)->forces;
  EXPECT_LT((fa - fb).norm(), 1e-12 * fa.norm());
}

}  // namespace
}  // namespace hexaglide
