// The dynamics of the machine as built on generated robots and instants (docs/model.md "The
// machine as built", "Dynamics with slider and bar masses, and rail friction"): each robot's
// legs perturbed at the model's scales with rails tilted up to 0.15 rad, its masses and friction
// varied per leg, the platform's centre of mass off C and a full inertia tensor
// (tests/as_built_robot.hpp); a pose within 60 mm and 0.12 rad of the reference, any twist and
// acceleration of a brisk motion. Against the oracles of tests/mechanism_oracle.hpp, written
// from positions alone: the power balance (the inverse dynamics' forces do the work the
// energy and the friction take), the kinetic energy 1/2 nu^T M nu of the mass matrix, statics by
// virtual work; and forward dynamics giving back the acceleration inverse dynamics was given.
// Breaking the model to check these tests (each tried, the properties that failed): the slider
// along e_z instead of its rail (all four), the slider's velocity along e_z in the mass matrix
// alone (the energy, the round trip), the platform's weight at C (the power balance, virtual
// work), leg 1's masses for every leg (the power, the energy, virtual work), m a_C for m a_G
// (the power, the energy), a slider's weight without its rail's a_z (the power, virtual work).
#include <rapidcheck.h>

#include <cmath>
#include <functional>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "as_built_robot.hpp"
#include "generated_values.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/dynamics/mechanism_dynamics.hpp"
#include "mechanism_oracle.hpp"
#include "property_cases.hpp"

namespace hexaglide {
namespace {

using property::within;

/// A generated robot and instant: the pose, twist (mm/s, rad/s) and acceleration (mm/s^2,
/// rad/s^2), and the motion through them with constant acceleration: C(t) = p + v t + a t^2/2,
/// R(t) = exp([w t + alpha t^2 / 2]x) R_0 (whose angular velocity and acceleration at t = 0
/// are w and alpha).
struct Instant {
  RobotParameters parameters;
  Pose q;
  Vector6 twist, acceleration;

  Pose at(double t) const {
    const Vector3 p = q.position() + twist.head<3>() * t + 0.5 * acceleration.head<3>() * t * t;
    const Vector3 theta = twist.tail<3>() * t + 0.5 * acceleration.tail<3>() * t * t;
    const double angle = theta.norm();
    const Matrix3 turn =
        angle > 0.0 ? Matrix3(Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix()) : Matrix3::Identity();
    return Pose(pose_from(p, turn * platform_rotation(q)));
  }
};

Instant generated_instant() {
  Instant c;
  test::AsBuiltScales scales;
  scales.rail_tilt = within(0.0, 0.15 / std::sqrt(2.0));
  c.parameters = test::as_built_parameters(static_cast<std::uint32_t>(*rc::gen::inRange(0, 1 << 30)), scales);
  c.q = Pose(within(-60, 60), within(-60, 60), within(380, 460), within(-0.12, 0.12), within(-0.12, 0.12),
             within(-0.12, 0.12));
  for (int k = 0; k < 3; ++k) {
    c.twist[k] = within(-200, 200);
    c.twist[k + 3] = within(-0.6, 0.6);
    c.acceleration[k] = within(-2000, 2000);
    c.acceleration[k + 3] = within(-5, 5);
  }
  return c;
}

constexpr int kCases = 60 / property::kCaseDivisor;

TEST(DynamicsProperty, InverseDynamicsForcesBalanceThePowerOfTheEnergyAndTheFriction) {
  property::check_cases(kCases, [] {
    const Instant c = generated_instant();
    const Robot robot(c.parameters);
    const std::optional<ActuatorLoads> loads = actuator_loads(robot, c.q, c.twist, c.acceleration);
    RC_ASSERT(loads.has_value());
    double scale = 0.0;
    const double imbalance = test::power_imbalance(
        robot, [&](double t) { return c.at(t); }, 0.0, loads->forces, scale);
    RC_ASSERT(std::abs(imbalance) <= 1e-6 * scale + 1e-9);
  });
}

TEST(DynamicsProperty, TheMassMatrixGivesTheKineticEnergy) {
  property::check_cases(kCases, [] {
    const Instant c = generated_instant();
    const Robot robot(c.parameters);
    const std::optional<MechanismInstant> at =
        mechanism_instant(robot, c.q.position(), platform_rotation(c.q), c.twist);
    RC_ASSERT(at.has_value());
    const double energy = 0.5 * c.twist.dot(mass_matrix(robot, *at) * c.twist) * 1e-6;
    const double oracle = test::kinetic_energy_at(
        robot, [&](double t) { return c.at(t); }, 0.0);
    RC_ASSERT(std::abs(energy - oracle) <= 1e-8 * oracle);
    RC_ASSERT(std::abs(mechanism_kinetic_energy(robot, *at) - oracle) <= 1e-8 * oracle);
  });
}

TEST(DynamicsProperty, StaticForcesAreThoseOfVirtualWork) {
  property::check_cases(kCases, [] {
    const Instant c = generated_instant();
    const Robot robot(c.parameters);
    const std::optional<ActuatorLoads> loads = actuator_loads(robot, c.q, Vector6::Zero(), Vector6::Zero());
    RC_ASSERT(loads.has_value());
    const Vector6 oracle = test::static_forces_by_virtual_work(robot, c.q);
    RC_ASSERT((loads->forces - oracle).norm() <= 1e-7 * oracle.norm());
  });
}

TEST(DynamicsProperty, ForwardDynamicsGivesBackTheAccelerationOfInverseDynamics) {
  property::check_cases(kCases, [] {
    const Instant c = generated_instant();
    const Robot robot(c.parameters);
    const std::optional<ActuatorLoads> loads = actuator_loads(robot, c.q, c.twist, c.acceleration);
    const std::optional<MechanismInstant> at =
        mechanism_instant(robot, c.q.position(), platform_rotation(c.q), c.twist);
    RC_ASSERT(loads.has_value() && at.has_value());
    const Vector6 back = mechanism_acceleration(robot, *at, loads->forces);
    RC_ASSERT((back - c.acceleration).norm() <= 1e-8 * c.acceleration.norm());
  });
}

}  // namespace
}  // namespace hexaglide
