// The whole mechanism's dynamics (docs/model.md "Dynamics with slider and bar masses, and rail
// friction") against what must hold: the model's check values, statics solved independently, a
// slider's mass adding exactly its m (z_ddot + g), the mass matrix as the Hessian of a kinetic
// energy computed body by body, work and energy in forward dynamics with and without friction,
// RK4's order, and the inverse dynamics' forces reproducing their motion; the identities that
// need no vertical rails also on the machine as built (tests/as_built_robot.hpp: each leg's
// geometry, masses and friction its own, the platform's centre of mass off C, a full inertia).
#include "hexaglide/dynamics/mechanism_dynamics.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "as_built_robot.hpp"
#include "function_forces.hpp"
#include "hexaglide/dynamics/drive.hpp"
#include "hexaglide/dynamics/forward_dynamics.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/dynamics/platform_dynamics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "smooth_motion.hpp"
#include "thesis_values.hpp"

namespace hexaglide {
namespace {

/// assets/robots/lab.json's masses and friction, and a payload off the centre.
RobotParameters lab_parameters(bool friction = true) {
  RobotParameters p;
  p.legs.slider_mass = 1.2;
  p.legs.bar_mass = 0.35;
  if (friction) {
    p.legs.viscous_friction = 20.0;
    p.legs.coulomb_friction = 2.0;
  }
  p.payload.mass = 0.4;
  p.payload.position_P = Vector3(30.0, -20.0, 25.0);
  return p;
}

/// lab_parameters' robot and the machine as built with the same masses and friction varied per
/// leg, by name.
std::vector<std::pair<const char*, Robot>> lab_and_as_built(bool friction = true) {
  return {{"lab", Robot(lab_parameters(friction))}, {"as built", Robot(test::as_built_parameters(21, {}, friction))}};
}

MechanismInstant instant(const Robot& robot, const Pose& q, const Vector6& twist) {
  return *mechanism_instant(robot, q.position(), platform_rotation(q), twist);
}

using testing::FunctionForces;

const Pose kTilted(40.0, -30.0, 450.0, 0.12, -0.08, 0.2);

// docs/model.md's check values: at rest at the reference pose, 1 kg sliders or 1 kg bars add a
// sixth of their weight each way: every tau_i = -(3 + 6 x 1) g / 6.
TEST(MechanismDynamics, CheckValuesAtRest) {
  for (const bool bars : {false, true}) {
    RobotParameters p;
    (bars ? p.legs.bar_mass : p.legs.slider_mass) = 1.0;
    const Robot robot(p);
    const std::optional<ActuatorLoads> loads =
        actuator_loads(robot, reference_pose(), Vector6::Zero(), Vector6::Zero());
    ASSERT_TRUE(loads);
    for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(loads->forces[i], -14.715, 1e-9) << (bars ? "bars" : "sliders");
  }
}

// At rest anywhere the actuators carry the whole weight (the rails are vertical and
// frictionless sideways), each share what statics gives: each bar a two-ended rod whose weight
// its joints share, solved here on its own (bar i pushes the platform with t_i u_i - W_b / 2).
TEST(MechanismDynamics, AtRestTheActuatorsCarryTheWholeWeightAsStaticsShares) {
  const Robot robot(lab_parameters());
  const RobotParameters& p = robot.parameters();
  const double g = p.gravity;
  const Vector3 g_W(0.0, 0.0, -g);
  for (const Pose& q : {reference_pose(), kTilted, thesis::fig_5_2_pose()}) {
    const std::optional<ActuatorLoads> loads = actuator_loads(robot, q, Vector6::Zero(), Vector6::Zero());
    ASSERT_TRUE(loads);
    const double weight = (p.platform.mass + p.payload.mass + kLegs * (p.legs.slider_mass + p.legs.bar_mass)) * g;
    EXPECT_NEAR(-loads->forces.sum(), weight, 1e-9 * weight);

    const IkResult ik = inverse_kinematics(robot, q);
    const Matrix3 R = platform_rotation(q);
    const Vector3 r_p = R * p.payload.position_P;
    const Vector3 W_b = p.legs.bar_mass * g_W, W_p = p.platform.mass * g_W, W_pl = p.payload.mass * g_W;
    Matrix6 a;
    Vector6 rhs;
    rhs << kLegs * W_b / 2.0 + W_p + W_pl, r_p.cross(W_pl);
    std::array<Vector3, kLegs> u;
    for (int i = 0; i < kLegs; ++i) {
      const Vector3 S(robot.rail_feet_W()[i].x(), robot.rail_feet_W()[i].y(), ik.z[i]);
      u[i] = (ik.p_WB[i] - S) / robot.bar_length(0);
      const Vector3 r = ik.p_WB[i] - ik.p_WC;
      a.col(i) << u[i], r.cross(u[i]);
      rhs.tail<3>() += r.cross(W_b / 2.0);
    }
    const Vector6 t = a.partialPivLu().solve(rhs);
    for (int i = 0; i < kLegs; ++i) {
      // The slider: the bar's t u + W_b / 2, its weight and the actuator's (0, 0, -tau).
      const double tau = t[i] * u[i].z() + W_b.z() / 2.0 + p.legs.slider_mass * g_W.z();
      EXPECT_NEAR(loads->forces[i], tau, 1e-9 * weight) << "leg " << i + 1;
    }
  }
}

// A slider's mass m_s,i alone adds m_s,i (z_ddot_i + g a_i,z) to its own actuator's upward
// force and nothing to the others', with z_ddot_i here from the readings of IK differentiated
// twice numerically: the thesis' robot with 1.7 kg sliders, and a machine as built whose rails
// are tilted 0.05 to 0.1 rad, each slider's mass its own.
TEST(MechanismDynamics, ASliderMassAddsExactlyItsWeightAndInertia) {
  RobotParameters tilted = test::strongly_tilted_parameters(13, 0.1, false);
  tilted.payload.mass = 0.0;
  tilted.platform.centre_of_mass.reset();
  for (LegOverrides& leg : tilted.leg_overrides) leg.slider_mass = leg.bar_mass = 0.0;
  const Vector6 uniform = Vector6::Constant(1.7), own = (Vector6() << 0.7, 1.9, 1.1, 2.6, 0.4, 1.5).finished();
  for (const auto& [light_parameters, masses] : {std::pair{RobotParameters{}, uniform}, std::pair{tilted, own}}) {
    RobotParameters p = light_parameters;
    for (int i = 0; i < kLegs; ++i) p.leg_overrides[static_cast<std::size_t>(i)].slider_mass = masses[i];
    const Robot light(light_parameters), heavy(p);
    const testing::SmoothMotion motion;
    for (const double t : {0.1, 0.37, 0.8}) {
      const Pose q = motion.pose(t);
      const std::optional<ActuatorLoads> a = actuator_loads(light, q, motion.twist(t), motion.acceleration(t));
      const std::optional<ActuatorLoads> b = actuator_loads(heavy, q, motion.twist(t), motion.acceleration(t));
      ASSERT_TRUE(a && b);
      constexpr double h = 1e-4;
      const auto z = [&](double s) { return Vector6(inverse_kinematics(light, motion.pose(s)).z); };
      const Vector6 z_ddot = (z(t + h) - 2.0 * z(t) + z(t - h)) / (h * h);
      for (int i = 0; i < kLegs; ++i) {
        const double a_z = heavy.leg(i).rail_direction_W.z();
        if (masses != uniform) {
          EXPECT_LT(a_z, std::cos(0.05) + 1e-12) << "the rail is tilted";
        }
        const double added_up = -(b->forces[i] - a->forces[i]);
        EXPECT_NEAR(added_up, masses[i] * (z_ddot[i] / 1000.0 + 9.81 * a_z), 1e-4) << "t " << t << " leg " << i + 1;
        EXPECT_NEAR(-b->slider_acceleration[i], z_ddot[i], 1e-3 * (1.0 + std::abs(z_ddot[i])));
      }
    }
  }
}

// With every new mass and friction 0, the forces are the thesis' model's to the last bit, and
// masses that shrink to 0 reach them continuously (the mass-matrix path has no jump).
TEST(MechanismDynamics, ZeroMassesGiveThePlatformModelsForcesExactly) {
  const Robot thesis_robot;
  const testing::SmoothMotion motion;
  RobotParameters tiny = lab_parameters(false);
  tiny.legs.slider_mass = tiny.legs.bar_mass = tiny.payload.mass = 1e-9;
  const Robot almost(tiny);
  for (const double t : {0.0, 0.25, 0.6}) {
    const Pose q = motion.pose(t);
    const Matrix3 R = platform_rotation(q);
    const Vector6 sigma = wrench_for_acceleration(thesis_robot, R, motion.twist(t).tail<3>(), motion.acceleration(t));
    const Vector6 platform_only = *actuator_forces_for_wrench(thesis_robot, inverse_kinematics(thesis_robot, q), sigma);
    const std::optional<ActuatorLoads> loads = actuator_loads(thesis_robot, q, motion.twist(t), motion.acceleration(t));
    ASSERT_TRUE(loads);
    for (int i = 0; i < kLegs; ++i) EXPECT_EQ(loads->forces[i], platform_only[i]);
    const std::optional<ActuatorLoads> near = actuator_loads(almost, q, motion.twist(t), motion.acceleration(t));
    EXPECT_LT((near->forces - platform_only).norm(), 1e-6);
    EXPECT_GT((near->forces - platform_only).norm(), 0.0) << "the mass-matrix path ran";
  }
}

// A carried wrench is what the actuators supply on top: at rest, the weight of a mass carried at
// a point is exactly what a payload of that mass there asks.
TEST(MechanismDynamics, ACarriedWrenchAtRestIsAPayloadsWeight) {
  for (RobotParameters p : {lab_parameters(), test::as_built_parameters(23)}) {
    p.payload.mass = 0.0;
    const Robot bare(p);
    p.payload.mass = 0.8;
    const Robot loaded(p);
    for (const Pose& q : {reference_pose(), kTilted}) {
      const Vector3 r = platform_rotation(q) * p.payload.position_P;
      const Vector3 weight(0.0, 0.0, 0.8 * 9.81);  // what holds the mass up (N)
      Vector6 carried;
      carried << weight, r.cross(weight);
      const Vector6 with = actuator_loads(bare, q, Vector6::Zero(), Vector6::Zero(), carried)->forces;
      const Vector6 payload = actuator_loads(loaded, q, Vector6::Zero(), Vector6::Zero())->forces;
      EXPECT_LT((with - payload).norm(), 1e-9 * payload.norm());
    }
  }
}

// M is symmetric positive definite and is the Hessian of the kinetic energy in the twist, the
// energy computed body by body (platform, payload, each slider, each bar's centre and spin).
TEST(MechanismDynamics, MassMatrixIsTheHessianOfTheKineticEnergy) {
  const Vector6 twist = (Vector6() << 120.0, -80.0, 60.0, 0.4, -0.3, 0.5).finished();
  for (const auto& [name, robot] : lab_and_as_built()) {
    SCOPED_TRACE(name);
    for (const Pose& q : {reference_pose(), kTilted}) {
      const Matrix6 m = mass_matrix(robot, instant(robot, q, twist));
      EXPECT_LT((m - m.transpose()).norm(), 1e-12 * m.norm());
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6>(m).eigenvalues().minCoeff(), 0.0);
      // T is quadratic in the twist: the central second difference is exact up to rounding.
      const auto energy = [&](const Vector6& v) { return mechanism_kinetic_energy(robot, instant(robot, q, v)) * 1e6; };
      const Vector6 scale = (Vector6() << 1.0, 1.0, 1.0, 1e-3, 1e-3, 1e-3).finished();
      for (int k = 0; k < 6; ++k) {
        for (int l = 0; l < 6; ++l) {
          const Vector6 ek = Vector6::Unit(k) * scale[k], el = Vector6::Unit(l) * scale[l];
          const double hessian =
              (energy(twist + ek + el) - energy(twist + ek - el) - energy(twist - ek + el) + energy(twist - ek - el)) /
              (4.0 * scale[k] * scale[l]);
          EXPECT_NEAR(hessian, m(k, l), 1e-6 * std::abs(m(k, l)) + 1e-6 * std::sqrt(m(k, k) * m(l, l)))
              << "entry " << k << ", " << l;
        }
      }
    }
  }
}

// The inertial forces are M nu_dot plus terms of the twist alone; forward dynamics inverts them.
TEST(MechanismDynamics, MotionForcesAreLinearInTheAccelerationThroughM) {
  for (const auto& [name, robot] : lab_and_as_built()) {
    SCOPED_TRACE(name);
    const testing::SmoothMotion motion;
    const double t = 0.43;
    const MechanismInstant at = instant(robot, motion.pose(t), motion.twist(t));
    const Vector6 acc = motion.acceleration(t);
    const Vector6 difference =
        motion_forces(robot, at, acc).total() - motion_forces(robot, at, Vector6::Zero()).total();
    const Vector6 m_acc = mass_matrix(robot, at) * acc / 1000.0;
    EXPECT_LT((difference - m_acc).norm(), 1e-9 * m_acc.norm());
    const std::optional<ActuatorLoads> loads = actuator_loads(robot, motion.pose(t), motion.twist(t), acc);
    EXPECT_LT((mechanism_acceleration(robot, at, loads->forces) - acc).norm(), 1e-8 * acc.norm());
    // The breakdown adds up to the forces.
    const std::optional<ForceBreakdown> parts = actuator_force_breakdown(robot, motion.pose(t), motion.twist(t), acc);
    ASSERT_TRUE(parts);
    EXPECT_LT((parts->total() - loads->forces).norm(), 1e-9 * loads->forces.norm());
    EXPECT_GT(parts->bars.norm(), 0.0);
    EXPECT_GT(parts->friction.norm(), 0.0);
  }
}

std::vector<DynamicsSample> simulate(const Robot& robot, ActuatorForceProfile& forces, double duration, double dt,
                                     const PlatformState& start = PlatformState::at_rest(reference_pose())) {
  ForwardDynamicsOptions o;
  o.duration = duration;
  o.dt = dt;
  std::vector<DynamicsSample> samples;
  simulate_forward_dynamics(robot, forces, start, o, [&](const DynamicsSample& s) { samples.push_back(s); });
  return samples;
}

double energy(const Robot& robot, const DynamicsSample& s) {
  const MechanismInstant at = *mechanism_instant(robot, s.state.p_WC, s.state.R_WP(), s.state.twist());
  return mechanism_kinetic_energy(robot, at) + mechanism_potential_energy(robot, at);
}

// Without friction, constant actuator forces do the work -tau . (z_end - z_start) exactly: the
// kinetic plus potential energy of every body must change by that much.
TEST(MechanismDynamics, ActuatorWorkIsTheChangeOfEnergyWithoutFriction) {
  for (const auto& [name, robot] : lab_and_as_built(false)) {
    SCOPED_TRACE(name);
    const Vector6 hold = actuator_loads(robot, reference_pose(), Vector6::Zero(), Vector6::Zero())->forces;
    ConstantForces forces(hold + 3.0 * (Vector6() << 3.0, -2.0, 1.5, -1.0, 2.5, -3.5).finished());
    const std::vector<DynamicsSample> s = simulate(robot, forces, 0.3, 1e-4);
    ASSERT_EQ(s.size(), 3001u);
    const double work = -forces.forces(0.0).dot(s.back().z - s.front().z) * 1e-3;  // N mm to J
    const double change = energy(robot, s.back()) - energy(robot, s.front());
    EXPECT_GT(std::abs(change), 1e-2) << "J: the motion is not trivial";
    EXPECT_NEAR(work, change, 1e-8 * std::abs(change));
  }
}

// With viscous friction the energy falls short of the actuators' work by exactly the friction's
// dissipation, the integral of c_v z_dot^2 (Simpson's rule on the samples).
TEST(MechanismDynamics, ViscousFrictionDissipatesExactlyItsPower) {
  RobotParameters p = lab_parameters(false);
  p.legs.viscous_friction = 20.0;
  // As built: each rail its own viscous friction, 10 to 30 N s/m.
  RobotParameters as_built = test::as_built_parameters(22, {}, false);
  for (int i = 0; i < kLegs; ++i) as_built.leg_overrides[static_cast<std::size_t>(i)].viscous_friction = 10.0 + 4.0 * i;
  for (const auto& [name, robot] : {std::pair{"lab", Robot(p)}, std::pair{"as built", Robot(as_built)}}) {
    SCOPED_TRACE(name);
    const Vector6 hold = actuator_loads(robot, reference_pose(), Vector6::Zero(), Vector6::Zero())->forces;
    ConstantForces forces(hold + (Vector6() << 3.0, -2.0, 1.5, -1.0, 2.5, -3.5).finished());
    const std::vector<DynamicsSample> s = simulate(robot, forces, 0.3, 1e-4);
    ASSERT_EQ(s.size(), 3001u);
    std::vector<double> power;
    for (const DynamicsSample& x : s) {
      const MechanismInstant at = *mechanism_instant(robot, x.state.p_WC, x.state.R_WP(), x.state.twist());
      double w = 0.0;
      for (int i = 0; i < kLegs; ++i)
        w += robot.leg(i).dynamics.viscous_friction * at.slider_velocity[i] * at.slider_velocity[i] * 1e-6;
      power.push_back(w);  // N s/m (mm/s)^2 to W
    }
    double dissipated = power.front() + power.back();
    for (std::size_t k = 1; k + 1 < power.size(); ++k) dissipated += (k % 2 == 1 ? 4.0 : 2.0) * power[k];
    dissipated *= 1e-4 / 3.0;
    const double work = -forces.forces(0.0).dot(s.back().z - s.front().z) * 1e-3;
    const double change = energy(robot, s.back()) - energy(robot, s.front());
    EXPECT_GT(dissipated, 1e-3 * std::abs(change)) << "the friction matters";
    EXPECT_NEAR(work - change, dissipated, 1e-8 * std::abs(work));
  }
}

// Classical RK4 with the mass matrix: halving the step divides the error by about 16. (Viscous
// friction only: the Coulomb law's tanh turns within 1 mm/s, so steps of milliseconds are not
// yet in RK4's asymptotic range wherever a slider reverses.)
TEST(MechanismDynamics, HalvingTheStepDividesTheErrorBySixteen) {
  RobotParameters p = lab_parameters(false);
  p.legs.viscous_friction = 20.0;
  const Robot robot(p);
  const Vector6 hold = actuator_loads(robot, reference_pose(), Vector6::Zero(), Vector6::Zero())->forces;
  FunctionForces forces([&](double t) {
    Vector6 tau = hold;
    for (int i = 0; i < kLegs; ++i) tau[i] += 4.0 * std::sin(9.0 * t + 1.3 * i);
    return tau;
  });
  const auto end = [&](double dt) { return Vector6(simulate(robot, forces, 0.2, dt).back().pose); };
  const Vector6 reference = end(1.25e-4);
  const double coarse = (end(4e-3) - reference).norm(), fine = (end(2e-3) - reference).norm();
  EXPECT_GT(coarse / fine, 12.0);
  EXPECT_LT(coarse / fine, 20.0);
}

// Inverse dynamics' forces for a motion (lab masses, friction and payload) drive forward
// dynamics along it: 2 s at 1 ms within 0.5 mm and 1 mrad.
TEST(MechanismDynamics, InverseDynamicsForcesReproduceTheirMotion) {
  for (const auto& [name, robot] : lab_and_as_built()) {
    SCOPED_TRACE(name);
    const testing::SmoothMotion motion;
    FunctionForces forces([&](double t) {
      return actuator_loads(robot, motion.pose(t), motion.twist(t), motion.acceleration(t))->forces;
    });
    const std::vector<DynamicsSample> s = simulate(robot, forces, 2.0, 1e-3, PlatformState::at_rest(motion.pose(0)));
    ASSERT_EQ(s.size(), 2001u);
    double position = 0, angle = 0;
    for (const DynamicsSample& x : s) {
      position = std::max(position, (x.pose.head<3>() - motion.pose(x.t).head<3>()).norm());
      angle =
          std::max(angle, Eigen::AngleAxisd(x.state.R_WP() * platform_rotation(motion.pose(x.t)).transpose()).angle());
    }
    EXPECT_LT(position, 0.5) << "mm";
    EXPECT_LT(angle, 1e-3) << "rad";
  }
}

// One actuator's motor by hand: a 10 mm lead at 90% through a 2:1 gear, a 1.3e-5 kg m^2 rotor.
TEST(MotorLoad, MatchesAHandComputation) {
  DriveParameters d;
  d.screw_lead = 10.0;
  d.efficiency = 0.9;
  d.rotor_inertia = 1.3e-5;
  d.gear_ratio = 2.0;
  // Driving: -30 N (holding up) while the slider rises at 200 mm/s (lambda_dot = -200) and
  // accelerates upward at 3000 mm/s^2. Motor: 2 x 2 pi / 0.01 = 1256.64 rad per m.
  const double k = 2.0 * 2.0 * std::numbers::pi / 0.01;
  MotorLoad m = motor_load(d, -30.0, -200.0, -3000.0);
  EXPECT_NEAR(m.speed, -200.0 / 10.0 * 2.0 * 60.0, 1e-12);  // -2400 rpm
  EXPECT_NEAR(m.torque, 1.3e-5 * k * -3.0 + -30.0 / k / 0.9, 1e-12);
  EXPECT_NEAR(m.torque, -0.0490083 - 0.0265258, 1e-6);
  // Back-driven: the same force while the slider sinks: the drive returns eta of the power.
  m = motor_load(d, -30.0, 200.0, 0.0);
  EXPECT_NEAR(m.torque, -30.0 / k * 0.9, 1e-12);
  EXPECT_NEAR(m.speed, 2400.0, 1e-12);
}

}  // namespace
}  // namespace hexaglide
