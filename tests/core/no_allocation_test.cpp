// The 1 kHz hot paths allocate nothing: IK, Jac, FK (with a reserved result) and their analysis.
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "hexaglide/ball_controller.hpp"
#include "hexaglide/forward_kinematics.hpp"
#include "hexaglide/jacobian.hpp"
#include "hexaglide/pose_check.hpp"

namespace hexaglide {
namespace {

using testing::AllocationCounter;

Pose thesis_jacobian_pose() { return Pose(200, 100, 400, std::numbers::pi / 6, 0, 0); }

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
  const Pose q = thesis_jacobian_pose();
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
  const PoseCheck inside = check_pose(robot, thesis_jacobian_pose(), all);
  const PoseCheck below = check_pose(robot, Pose(0, 0, 10, 0.3, 0, 0), all);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(inside.inside());
  EXPECT_EQ(below.fault, PoseFault::below_floor);
}

TEST(NoAllocation, JacobianAndItsAnalysis) {
  const Robot robot;
  const Pose q = thesis_jacobian_pose();
  const AllocationCounter counter;
  const std::optional<Matrix6> jac = inverse_jacobian(robot, q);
  const std::optional<JacobianAnalysis> analysis = analyse_jacobian(robot, q);
  EXPECT_EQ(counter.count(), 0u);
  ASSERT_TRUE(jac && analysis);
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

TEST(NoAllocation, BallStepAndControllerStep) {
  const Robot robot;
  const BallModel model(robot);
  const CameraOptions camera_options;
  BallCamera camera(camera_options, 0.001);
  BallController controller(robot, BallControllerOptions{}, camera_options);
  const BallPath circle = BallPath::circle(100, 4);
  BallState ball;
  std::size_t allocations = 0;
  for (std::int64_t k = 0; k < 500; ++k) {  // past the first frames, the blend and the filter's start
    const AllocationCounter counter;
    const std::optional<BallMeasurement> m = camera.tick(k, ball.p_PQ);
    const BallCommand c = controller.step(k, circle.at(k * 0.001), m);
    const PlatformMotion start = platform_at_rest(c.pose);
    const BallRates rates = step_ball(model, ball, start, start, start, 0.001);
    allocations += counter.count();
    ASSERT_EQ(ball_event(model, ball, rates.contact), BallEvent::none);
  }
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace hexaglide
