// The 1 kHz hot paths allocate nothing: IK, Jac, FK (with a reserved result) and their analysis.
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "as_built_robot.hpp"
#include "ball_rig.hpp"
#include "core/feasibility/limited_robot.hpp"
#include "hexaglide/ball/controller.hpp"
#include "hexaglide/calibration/accuracy.hpp"
#include "hexaglide/dynamics/forward_dynamics.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/dynamics/mechanism_dynamics.hpp"
#include "hexaglide/feasibility/limits.hpp"
#include "hexaglide/identification/regressor.hpp"
#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/clearances.hpp"
#include "hexaglide/workspace/joint_angles.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "hexaglide/workspace/workspace.hpp"
#include "thesis_values.hpp"

namespace hexaglide {
namespace {

using testing::AllocationCounter;

TEST(NoAllocation, CounterSeesAllocations) {
  // Guards the guard: if interposing stopped working, every test below would pass vacuously.
  const AllocationCounter counter;
  std::vector<double>* v = new std::vector<double>(100);
  std::string s(1000, 'x');
  delete v;
  EXPECT_GE(counter.count(), 2u);
}

TEST(NoAllocation, InverseKinematics) {
  const Robot robot;
  const Pose q = thesis::fig_5_2_pose();
  const AllocationCounter counter;
  const IkResult ik = inverse_kinematics(robot, q);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(ik.reachable());
}

TEST(NoAllocation, PoseCheckWithEveryOption) {
  const Robot robot;
  PoseCheckOptions all;
  all.reject_singular = true;
  all.min_bar_angle = 0.1;
  const AllocationCounter counter;
  const PoseCheck inside = check_pose(robot, thesis::fig_5_2_pose(), all);
  const PoseCheck below = check_pose(robot, Pose(0, 0, 10, 0.3, 0, 0), all);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(inside.inside());
  EXPECT_EQ(below.fault, PoseFault::below_floor);
}

TEST(NoAllocation, WorkspaceColumnAndConditioning) {
  // What a controller may ask at every step: how far the platform is from the workspace's
  // ends on its vertical line, and how close to a direct singularity.
  const Robot robot;
  const AllocationCounter counter;
  const FixedOrientation o(robot, Vector3(0.2, -0.1, 0.3));
  const ColumnInterval c = column_interval(o, 50.0, -30.0);
  const PhiQConditioning k = column_conditioning(o, 50.0, -30.0);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(c.reachable());
  EXPECT_GT(k.condition, 1.0);
}

TEST(NoAllocation, PoseErrorAtAPose) {
  // accuracy's per-pose step (docs/accuracy.md): the map allocates its points only.
  const Robot robot;
  Tolerances t;
  t.parameters = parameters_of(kGeometryGroups);
  t.sd.assign(t.parameters.size(), 0.05);
  PoseErrorModel model(robot, t);
  const AllocationCounter counter;
  const std::optional<PoseError> a = model.evaluate(thesis::fig_5_2_pose());
  const std::optional<PoseError> b = model.evaluate(Pose(60, -40, 450, 0.1, -0.05, 0.2));
  EXPECT_EQ(counter.count(), 0u);
  ASSERT_TRUE(a && b);
  EXPECT_GT(a->position_rms, 0.0);
}

TEST(NoAllocation, WorkspaceColumnAndConditioningWithATiltedRail) {
  // The same with rail 3 tilted (docs/model.md "The machine as built"): its pieces along the
  // line and the conditioning at a height, where Phi_q depends on it.
  RobotParameters p;
  p.leg_overrides[2].rail_direction = Vector3(0.1, -0.05, 1.0);
  const Robot robot(p);
  const FixedOrientation o(robot, Vector3(0.2, -0.1, 0.3));
  const AllocationCounter counter;
  const ColumnInterval c = column_interval(o, 50.0, -30.0);
  const PhiQConditioning k = conditioning_at(o, 50.0, -30.0, 0.5 * (c.z_low + c.z_high));
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(c.reachable());
  EXPECT_FALSE(c.split);
  EXPECT_GT(k.condition, 1.0);
}

TEST(NoAllocation, JacobianAndItsAnalysis) {
  const Robot robot;
  const Pose q = thesis::fig_5_2_pose();
  const AllocationCounter counter;
  const std::optional<Matrix6> jinv = inverse_jacobian(robot, q);
  const std::optional<JacobianAnalysis> analysis = analyse_jacobian(robot, q);
  EXPECT_EQ(counter.count(), 0u);
  ASSERT_TRUE(jinv && analysis);
  EXPECT_GT(analysis->condition_number, 1.0);
}

TEST(NoAllocation, ForwardKinematicsBothMethods) {
  const Robot robot;
  const SliderHeights z = thesis_example_heights();
  FkOptions newton, seed;
  seed.method = FkMethod::seed;
  FkResult result;
  result.errors.reserve(static_cast<std::size_t>(newton.max_iterations) + 1);
  const AllocationCounter counter;
  solve_forward_kinematics(robot, z, newton, result);
  const bool newton_converged = result.converged();
  solve_forward_kinematics(robot, z, seed, result);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(newton_converged);
  EXPECT_TRUE(result.converged());
}

// A controller's bad sample (NaN from a sensor) takes the same allocation-free paths.
TEST(NoAllocation, NonFiniteInputs) {
  const Robot robot;
  const Pose bad(0, 0, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0);
  SliderHeights z = thesis_example_heights();
  z[3] = std::numeric_limits<double>::infinity();
  FkResult result;
  result.errors.reserve(101);
  const AllocationCounter counter;
  const IkResult ik = inverse_kinematics(robot, bad);
  const PoseCheck check = check_pose(robot, bad);
  const bool no_jinv = !inverse_jacobian(robot, bad) && !analyse_jacobian(robot, ik);
  const double rcond = phi_q_reciprocal_condition(robot, ik);
  solve_forward_kinematics(robot, z, FkOptions{}, result);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_FALSE(ik.reachable());
  EXPECT_EQ(check.fault, PoseFault::non_finite);
  EXPECT_TRUE(no_jinv);
  EXPECT_EQ(rcond, 0.0);
  EXPECT_EQ(result.status, FkStatus::non_finite_input);
}

TEST(NoAllocation, DynamicsStepWrenchAndInverseDynamics) {
  // What a 1 kHz controller calls: one RK4 step (four wrench evaluations), the wrench and its
  // inverse, Newton-Euler both ways, and the loads of one instant; for the thesis' plate and
  // for a full inertia tensor (solved by Cholesky).
  RobotParameters tensor;
  tensor.platform.inertia = test::as_built_parameters(32).platform.inertia;
  for (const Robot& robot : {Robot(), Robot(tensor)}) {
    ConstantForces holding(Vector6::Constant(-3.0 * 9.81 / 6.0));
    PlatformState state = PlatformState::at_rest(thesis::fig_5_2_pose());
    state.w_W = Vector3(0.1, -0.2, 0.3);
    const IkResult ik = inverse_kinematics(robot, thesis::fig_5_2_pose());
    const AllocationCounter counter;
    const StepStatus status = rk4_step(robot, holding, 0.0, 1e-3, state);
    const std::optional<Vector6> sigma = actuator_wrench(robot, ik, Vector6::Constant(-5.0));
    const std::optional<Vector6> tau = actuator_forces_for_wrench(robot, ik, *sigma);
    const Vector6 a = platform_acceleration(robot, state.R_WP(), state.w_W, *sigma);
    const Vector6 back = wrench_for_acceleration(robot, state.R_WP(), state.w_W, a);
    const std::optional<ActuatorLoads> loads = actuator_loads(robot, state.pose(), state.twist(), a);
    EXPECT_EQ(counter.count(), 0u);
    EXPECT_EQ(status, StepStatus::ok);
    ASSERT_TRUE(tau && loads);
    EXPECT_LE((back - *sigma).norm(), 1e-9);
  }
}

TEST(NoAllocation, DynamicsWithSliderAndBarMasses) {
  // The same calls with the whole mechanism's mass matrix, friction and a payload: lab.json's
  // masses, and a machine as built (each leg's geometry, masses and friction its own, the
  // platform's centre of mass off C and a full inertia tensor).
  RobotParameters p;
  p.legs = LegParameters{.slider_mass = 1.2, .bar_mass = 0.35, .viscous_friction = 20.0, .coulomb_friction = 2.0};
  p.payload = PayloadParameters{.mass = 0.4, .position_P = Vector3(30.0, -20.0, 25.0)};
  for (const Robot& robot : {Robot(p), Robot(test::as_built_parameters(31))}) {
    ConstantForces holding(Vector6::Constant(-20.0));
    PlatformState state = PlatformState::at_rest(thesis::fig_5_2_pose());
    state.w_W = Vector3(0.1, -0.2, 0.3);
    const Vector6 a = Vector6::Constant(100.0);
    const AllocationCounter counter;
    const StepStatus status = rk4_step(robot, holding, 0.0, 1e-3, state);
    const std::optional<ActuatorLoads> loads = actuator_loads(robot, state.pose(), state.twist(), a);
    const std::optional<ForceBreakdown> parts = actuator_force_breakdown(robot, state.pose(), state.twist(), a);
    const std::optional<MechanismInstant> at = mechanism_instant(robot, state.p_WC, state.R_WP(), state.twist());
    const Matrix6 m = mass_matrix(robot, *at);
    const Vector6 back = mechanism_acceleration(robot, *at, loads->forces);
    const double energy = mechanism_kinetic_energy(robot, *at) + mechanism_potential_energy(robot, *at);
    // The identification's regressor, for a controller that adapts its model on line.
    const std::optional<DynamicsRegressor> Y = dynamics_regressor(robot, state.pose(), state.twist(), a);
    EXPECT_EQ(counter.count(), 0u);
    ASSERT_TRUE(Y);
    EXPECT_EQ(status, StepStatus::ok);
    ASSERT_TRUE(loads && parts);
    EXPECT_GT(m.trace(), 0.0);
    EXPECT_GT(energy, 0.0);
    EXPECT_LE((back - a).norm(), 1e-6);
  }
}

TEST(NoAllocation, JointAnglesAndClearances) {
  const Robot robot;
  const Pose q = thesis::fig_5_2_pose();
  const IkResult ik = inverse_kinematics(robot, q);
  const Matrix3 R = platform_rotation(q);
  const AllocationCounter counter;
  const JointAngles a = joint_angles(robot, ik, R);
  const Clearances c = clearances(robot, ik);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(a.platform.maxCoeff(), 0.0);
  EXPECT_GT(c.bar_bar.distance, 0.0);
}

// The feasibility check's every limit at one instant, with the full dynamics (not the
// sampler, whose spline allocates once a block).
TEST(NoAllocation, EveryLimitAtAnInstant) {
  const Robot robot = testing::limited_robot();
  const LimitEvaluator evaluator(robot);
  const Pose q = thesis::fig_5_2_pose();
  const Vector6 twist = Vector6::Constant(10.0), acceleration = Vector6::Constant(100.0);
  const AllocationCounter counter;
  const LimitUses u = evaluator.uses(q, twist, acceleration);
  const double c = phi_q_condition_number(robot, inverse_kinematics(robot, q));
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(u[static_cast<std::size_t>(Limit::force)].use, 0.0);
  EXPECT_EQ(u[static_cast<std::size_t>(Limit::condition)].value, c);
}

TEST(NoAllocation, SimulationLoopWithAnObserver) {
  // The loop itself allocates nothing: a small observer fits std::function's own buffer.
  const Robot robot;
  ConstantForces holding(Vector6::Constant(-3.0 * 9.81 / 6.0));
  ForwardDynamicsOptions options;
  options.duration = 0.1;
  double highest = 0.0;
  const std::function<void(const DynamicsSample&)> observer = [&highest](const DynamicsSample& s) {
    highest = std::max(highest, s.pose[2]);
  };
  const AllocationCounter counter;
  const ForwardDynamicsSummary summary =
      simulate_forward_dynamics(robot, holding, PlatformState::at_rest(reference_pose()), options, observer);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(summary.steps, 100);
  EXPECT_NEAR(highest, 400.0, 1e-9);
}

TEST(NoAllocation, BallStepAndControllerStep) {
  testing::BallRig rig;
  BallController controller = rig.controller();
  const BallPath circle = BallPath::circle(100, 4);
  BallState ball;
  std::size_t allocations = 0;
  for (std::int64_t k = 0; k < 500; ++k) {  // past the first frames, the blend and the filter's start
    const AllocationCounter counter;
    const std::optional<BallMeasurement> m = rig.camera.tick(k, ball.p_PQ);
    const BallCommand c = controller.step(k, circle.at(k * rig.kTick), m);
    const PlatformMotion start = platform_at_rest(c.pose);
    const BallRates rates = step_ball(rig.model, ball, start, start, start, rig.kTick);
    allocations += counter.count();
    ASSERT_EQ(ball_event(rig.model, ball, rates.contact), BallEvent::none);
  }
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace hexaglide
