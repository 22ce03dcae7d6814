// Forward dynamics against known answers: free fall, the holding forces, conservation of
// angular momentum and energy, RK4's fourth order, the work-energy theorem, the inverse
// dynamics' forces reproducing their motion, and clean stops.
#include "hexaglide/dynamics/forward_dynamics.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "function_forces.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/model/units.hpp"
#include "smooth_motion.hpp"

namespace hexaglide {
namespace {

using testing::FunctionForces;

double hold(const Robot& robot) { return -robot.parameters().platform.mass * robot.parameters().gravity / 6.0; }

/// The holding forces plus sinusoids of different phases: the platform moves in all six
/// coordinates and stays in the workspace for half a second.
Vector6 wobbling_forces(const Robot& robot, double t) {
  Vector6 tau;
  for (int i = 0; i < kLegs; ++i) tau[i] = hold(robot) + 1.5 * std::sin(7.0 * t + 1.1 * i) + 0.4 * i * t;
  return tau;
}

std::vector<DynamicsSample> simulate(const Robot& robot, ActuatorForceProfile& profile, const PlatformState& start,
                                     double duration, double dt, ForwardDynamicsSummary* summary = nullptr) {
  ForwardDynamicsOptions o;
  o.duration = duration;
  o.dt = dt;
  std::vector<DynamicsSample> samples;
  const ForwardDynamicsSummary s =
      simulate_forward_dynamics(robot, profile, start, o, [&](const DynamicsSample& x) { samples.push_back(x); });
  if (summary != nullptr) *summary = s;
  return samples;
}

// Ticks are timed as their decimal when the rate is whole (every sampled run's rows: fd, path,
// ball), k dt otherwise; exactly the double that k ms reads as.
TEST(TickTime, IsTheDecimalOfTheTickWhenTheRateIsWhole) {
  for (std::int64_t k : {0, 1, 9, 286, 1001, 3600000}) {
    EXPECT_EQ(tick_time(k, 0.001), std::stod(std::to_string(k) + "e-3")) << k;
    EXPECT_EQ(tick_time(k, 0.0005), static_cast<double>(k) / 2000.0) << k;
  }
  EXPECT_NE(9 * 0.001, 0.009) << "why: the product is not the decimal";
  EXPECT_EQ(tick_time(7, 0.3), 7 * 0.3) << "1 / 0.3 is not whole";
}

TEST(ForwardDynamics, ZeroForcesAreAFreeFallUntilThePlatformReachesTheFloor) {
  const Robot robot;
  ConstantForces zero(Vector6::Zero());
  ForwardDynamicsSummary summary;
  const auto samples = simulate(robot, zero, PlatformState::at_rest(reference_pose()), 1.0, 1e-3, &summary);
  // z(t) = 400 - 9810 t^2 / 2 mm reaches the floor (where the level plate's points are at
  // z <= 0) at t = sqrt(400 / 4905) = 0.28557 s: the step ending at 0.286 s is the first out.
  EXPECT_EQ(summary.stop, DynamicsStop::left_workspace);
  EXPECT_EQ(summary.exit_check.fault, PoseFault::below_floor);
  EXPECT_DOUBLE_EQ(summary.exit_time, 0.286);
  EXPECT_DOUBLE_EQ(summary.final_time, 0.285);
  EXPECT_EQ(summary.steps, 285);
  ASSERT_EQ(samples.size(), 286u);
  for (const DynamicsSample& s : samples) {
    EXPECT_NEAR(s.pose[2], 400.0 - 0.5 * 9810.0 * s.t * s.t, 1e-9) << "t = " << s.t;
    EXPECT_NEAR(s.state.v_WC.z(), -9810.0 * s.t, 1e-9);
    EXPECT_LE((s.pose - Pose(0, 0, s.pose[2], 0, 0, 0)).norm(), 1e-12);
  }
  EXPECT_NEAR(summary.peak_speed, 9810.0 * 0.285, 1e-9);
  EXPECT_DOUBLE_EQ(summary.peak_speed_time, 0.285);
}

TEST(ForwardDynamics, MinusMgOverSixHoldsTheReferencePoseStillForTenSeconds) {
  const Robot robot;
  ConstantForces holding(Vector6::Constant(hold(robot)));
  ForwardDynamicsOptions o;
  o.duration = 10.0;
  o.dt = 1e-3;
  double drift = 0.0, turn = 0.0;
  const ForwardDynamicsSummary s = simulate_forward_dynamics(
      robot, holding, PlatformState::at_rest(reference_pose()), o, [&](const DynamicsSample& x) {
        drift = std::max(drift, (x.pose.head<3>() - reference_pose().head<3>()).norm());
        turn = std::max(turn, x.pose.tail<3>().norm());
      });
  EXPECT_EQ(s.stop, DynamicsStop::completed);
  EXPECT_EQ(s.steps, 10000);
  EXPECT_DOUBLE_EQ(s.final_time, 10.0);
  EXPECT_LT(drift, 1e-6) << "mm";
  EXPECT_LT(turn, 1e-9) << "rad";
}

TEST(ForwardDynamics, WithoutGravityOrForcesASpinningPlateKeepsItsAngularMomentumAndEnergy) {
  // The thesis' plate, and a full inertia tensor about C (platform.inertia, kg m^2).
  RobotParameters p, tensor;
  p.gravity = tensor.gravity = 0.0;
  tensor.platform.inertia =
      (Matrix3() << 0.031, 0.0015, -0.001, 0.0015, 0.028, 0.0008, -0.001, 0.0008, 0.052).finished();
  for (const Robot& robot : {Robot(p), Robot(tensor)}) {
    ConstantForces zero(Vector6::Zero());
    PlatformState s = PlatformState::at_rest(Pose(0, 0, 450, 0.05, -0.03, 0.0));
    s.w_W = s.R_WP() * Vector3(0.35, -0.25, 0.6);  // not about a principal axis: it precesses
    const Vector3 L0 = angular_momentum_W(robot, s);
    const double E0 = kinetic_energy(robot, s);
    const Vector3 w0_P = s.w_P();
    for (int k = 0; k < 1000; ++k) ASSERT_EQ(rk4_step(robot, zero, k * 5e-4, 5e-4, s), StepStatus::ok);
    EXPECT_LE((angular_momentum_W(robot, s) - L0).norm(), 1e-9 * L0.norm());
    EXPECT_LE(std::abs(kinetic_energy(robot, s) - E0), 1e-9 * E0);
    EXPECT_GT((s.w_P() - w0_P).norm(), 0.05) << "the body-frame rate turned: the test is not trivial";
    EXPECT_LE((s.p_WC - Vector3(0, 0, 450)).norm(), 1e-12) << "C stays put";
    EXPECT_NEAR(s.Q_WP.norm(), 1.0, 1e-15);
    // The momentum the tensor gives, computed here: R I R^T w (I in kg mm^2).
    const Matrix3 I = robot.parameters().platform.inertia ? Matrix3(*robot.parameters().platform.inertia * 1e6)
                                                          : Matrix3(platform_inertia_P(robot));
    EXPECT_LE((s.R_WP() * I * s.w_P() - L0).norm(), 1e-9 * L0.norm());
  }
}

TEST(ForwardDynamics, SpinAboutThePlateNormalIsARotationAtHalfTheQuaternionRate) {
  // About a principal axis w stays constant and R(t) = Rz(w t) R(0): checks the 1/2 in
  // Q_dot = 1/2 (0, w) Q (docs/model.md), which the thesis' eq. 8.27 drops.
  RobotParameters p;
  p.gravity = 0.0;
  const Robot robot(p);
  ConstantForces zero(Vector6::Zero());
  PlatformState s = PlatformState::at_rest(reference_pose());
  s.w_W = Vector3(0, 0, 0.4);
  for (int k = 0; k < 500; ++k) ASSERT_EQ(rk4_step(robot, zero, k * 1e-3, 1e-3, s), StepStatus::ok);
  EXPECT_LE((s.pose() - Pose(0, 0, 400, 0, 0, 0.4 * 0.5)).norm(), 1e-12);
}

TEST(ForwardDynamics, HalvingTheStepDividesTheErrorBySixteen) {
  const Robot robot;
  FunctionForces forces([&](double t) { return wobbling_forces(robot, t); });
  const PlatformState start = PlatformState::at_rest(reference_pose());
  const auto end = [&](double dt) { return simulate(robot, forces, start, 0.5, dt).back(); };
  const DynamicsSample reference = end(0.02 / 64);
  ASSERT_DOUBLE_EQ(reference.t, 0.5);
  const auto error = [&](double dt) {
    const DynamicsSample s = end(dt);
    // Position (mm) and orientation (rad times the joint radius: mm at the joints).
    const double angle = Eigen::AngleAxisd(s.state.Q_WP * reference.state.Q_WP.inverse()).angle();
    return (s.state.p_WC - reference.state.p_WC).norm() + angle * robot.joint_radius();
  };
  const double e1 = error(0.02), e2 = error(0.01), e3 = error(0.005);
  EXPECT_GT(e1, 1e-7) << "the motion is not trivial";
  EXPECT_NEAR(e1 / e2, 16.0, 3.0) << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 16.0, 3.0) << e2 << " " << e3;
}

TEST(ForwardDynamics, ActuatorWorkIsTheChangeOfKineticPlusPotentialEnergy) {
  const Robot robot;
  FunctionForces forces([&](double t) { return wobbling_forces(robot, t); });
  const PlatformState start = PlatformState::at_rest(reference_pose());
  const auto samples = simulate(robot, forces, start, 0.5, 1e-3);
  ASSERT_EQ(samples.size(), 501u);
  // Power tau . lambda_dot (N mm/s) with lambda_dot = Jinv twist, integrated by Simpson's rule.
  std::vector<double> power;
  for (const DynamicsSample& s : samples) {
    const Matrix6 jinv = *inverse_jacobian(robot, s.pose);
    power.push_back(wobbling_forces(robot, s.t).dot(jinv * s.state.twist()));
  }
  double work = power.front() + power.back();
  for (std::size_t k = 1; k + 1 < power.size(); ++k) work += (k % 2 == 1 ? 4.0 : 2.0) * power[k];
  work *= 1e-3 / 3.0 * 1e-3;  // Simpson with h = 1 ms; N mm to J
  const auto energy = [&](const PlatformState& s) { return kinetic_energy(robot, s) + potential_energy(robot, s); };
  const double change = energy(samples.back().state) - energy(start);
  EXPECT_GT(std::abs(change), 1e-3) << "J: the motion is not trivial";
  EXPECT_NEAR(work, change, 1e-6 * std::abs(change));
}

TEST(ForwardDynamics, InverseDynamicsForcesReproduceTheirMotion) {
  // Two independent formulations: inverse dynamics solves Jinv^T tau = sigma(Newton-Euler
  // inverse); forward dynamics integrates Newton-Euler under Jinv^T tau.
  const Robot robot;
  const testing::SmoothMotion motion;
  FunctionForces forces(
      [&](double t) { return actuator_loads(robot, motion.pose(t), motion.twist(t), motion.acceleration(t))->forces; });
  const auto samples = simulate(robot, forces, PlatformState::at_rest(motion.pose(0)), 1.0, 1e-3);
  ASSERT_EQ(samples.size(), 1001u);
  double position = 0, angle = 0;
  for (const DynamicsSample& s : samples) {
    position = std::max(position, (s.pose.head<3>() - motion.pose(s.t).head<3>()).norm());
    const Matrix3 R = platform_rotation(motion.pose(s.t));
    angle = std::max(angle, Eigen::AngleAxisd(s.state.R_WP() * R.transpose()).angle());
  }
  EXPECT_LT(position, 1e-6) << "mm";
  EXPECT_LT(angle, 1e-8) << "rad";
}

TEST(ForwardDynamics, APushOutOfTheWorkspaceStopsThereKeepingWhatCameBefore) {
  const Robot robot;
  ConstantForces push(Vector6::Constant(4.0 * hold(robot)));  // up, at 3 g net
  ForwardDynamicsSummary summary;
  const auto samples = simulate(robot, push, PlatformState::at_rest(reference_pose()), 5.0, 1e-3, &summary);
  EXPECT_EQ(summary.stop, DynamicsStop::left_workspace);
  EXPECT_TRUE(summary.left());
  EXPECT_EQ(summary.exit_check.fault, PoseFault::leg) << "the sliders run off the top of their rails";
  ASSERT_EQ(samples.size(), static_cast<std::size_t>(summary.steps) + 1);
  EXPECT_DOUBLE_EQ(summary.final_time, samples.back().t);
  EXPECT_NEAR(summary.exit_time, summary.final_time + 1e-3, 1e-12);
  EXPECT_TRUE(check_pose(robot, samples.back().pose).inside());
  EXPECT_EQ(summary.final_state.p_WC, samples.back().state.p_WC);
  // 3 g up from rest: z = 400 + 3 * 9810 t^2 / 2 while every slider is on its rail.
  EXPECT_NEAR(samples.back().pose[2], 400.0 + 1.5 * 9810.0 * summary.final_time * summary.final_time, 1e-8);
}

TEST(ForwardDynamics, ANonFiniteForceStopsTheRunAtItsStep) {
  const Robot robot;
  FunctionForces forces(
      [&](double t) { return t > 0.0102 ? Vector6::Constant(std::nan("")) : Vector6::Constant(hold(robot)); });
  ForwardDynamicsSummary summary;
  const auto samples = simulate(robot, forces, PlatformState::at_rest(reference_pose()), 1.0, 1e-3, &summary);
  EXPECT_EQ(summary.stop, DynamicsStop::non_finite_forces);
  EXPECT_FALSE(summary.left());
  EXPECT_DOUBLE_EQ(summary.exit_time, 0.011) << "the step from 0.010 s meets it at its stage t = 0.0105";
  EXPECT_EQ(samples.size(), 11u);
}

TEST(ForwardDynamics, AnInitialPoseOutsideGivesNoSample) {
  const Robot robot;
  ConstantForces zero(Vector6::Zero());
  ForwardDynamicsSummary summary;
  const auto samples = simulate(robot, zero, PlatformState::at_rest(Pose(0, 0, 1500, 0, 0, 0)), 1.0, 1e-3, &summary);
  EXPECT_TRUE(samples.empty());
  EXPECT_EQ(summary.stop, DynamicsStop::left_workspace);
  EXPECT_EQ(summary.steps, 0);
  EXPECT_EQ(summary.exit_time, 0.0);
}

TEST(ForwardDynamics, StepCountAndTheShortenedLastStep) {
  const auto count = [](double duration, double dt) {
    ForwardDynamicsOptions o;
    o.duration = duration;
    o.dt = dt;
    return step_count(o);
  };
  EXPECT_EQ(count(1.0, 1e-3), 1000);
  EXPECT_EQ(count(10.0, 1e-3), 10000);
  EXPECT_EQ(count(0.3, 0.1), 3);
  EXPECT_EQ(count(1.0, 0.3), 4);
  EXPECT_EQ(count(1.0, 1.0), 1);
  for (const auto& [duration, dt] :
       {std::pair{1.0, 0.0}, {1.0, -1e-3}, {1.0, 2.0}, {0.0, 1e-3}, {1.0, std::nan("")}, {HUGE_VAL, 1e-3}})
    EXPECT_EQ(count(duration, dt), 0) << duration << " " << dt;
  const Robot robot;
  ConstantForces holding(Vector6::Constant(hold(robot)));
  ForwardDynamicsSummary summary;
  const auto samples = simulate(robot, holding, PlatformState::at_rest(reference_pose()), 1.0, 0.3, &summary);
  ASSERT_EQ(samples.size(), 5u);
  EXPECT_DOUBLE_EQ(samples[3].t, 0.9);
  EXPECT_EQ(samples[4].t, 1.0) << "the last step is shortened to end exactly at T";
  ConstantForces zero(Vector6::Zero());
  simulate(robot, zero, PlatformState::at_rest(reference_pose()), 1.0, 0.0, &summary);
  EXPECT_EQ(summary.stop, DynamicsStop::invalid_options);
}

}  // namespace
}  // namespace hexaglide
