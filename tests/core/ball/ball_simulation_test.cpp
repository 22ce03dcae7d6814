// The ball's plant one tick at a time (simulation.hpp's BallSimulation): the reference
// controller stepped by hand gives run_ball_scenario's run, and a held tilt acceleration moves
// the plate and the ball as B10 says (docs/ball_model.md).
#include <cmath>

#include <gtest/gtest.h>

#include "hexaglide/ball/simulation.hpp"

namespace hexaglide {
namespace {

TEST(BallSimulation, TheReferenceControllerSteppedByHandGivesRunBallScenariosRun) {
  const Robot robot;
  BallScenario scenario;
  scenario.duration = 3.0;
  scenario.start_position = Vector2(40.0, -25.0);
  scenario.target = BallPath::point(Vector2(-30.0, 10.0));
  scenario.kick = BallKick{1.5, Vector2(80.0, 40.0)};
  scenario.level_error = Vector2(0.004, -0.003);
  const BallRun run = run_ball_scenario(robot, scenario);
  ASSERT_EQ(run.stop, BallEvent::none);

  BallSimulation plant(robot, scenario);
  BallController controller(robot, scenario.controller, scenario.camera);
  for (const BallSample& expected : run.samples) {
    const std::int64_t k = plant.tick();
    const BallCommand command = controller.step(k, scenario.target.at(plant.time()), plant.measurement());
    const BallSample got = plant.advance(command.tilt);
    ASSERT_EQ(got.t, expected.t);
    ASSERT_EQ(got.ball.p_PQ, expected.ball.p_PQ) << "tick " << k;
    ASSERT_EQ(got.ball.v_PQ, expected.ball.v_PQ) << "tick " << k;
    ASSERT_EQ(Vector6(got.pose), Vector6(expected.pose)) << "tick " << k;
    ASSERT_EQ(got.p_WB, expected.p_WB) << "tick " << k;
    ASSERT_EQ(got.contact.normal_force, expected.contact.normal_force) << "tick " << k;
  }
  EXPECT_EQ(plant.event(), BallEvent::none);
}

TEST(BallSimulation, AHeldTiltAccelerationTiltsThePlateAndRollsTheBallAsB10Says) {
  const Robot robot;
  BallScenario scenario;
  BallSimulation plant(robot, scenario);
  const double a = 0.5;  // rad/s^2 about B10's first axis (theta_x = ry)
  const int ticks = 200;
  for (int k = 0; k < ticks; ++k) plant.advance(Vector2(a, 0.0));
  const double t = ticks * plant.tick_period();
  EXPECT_EQ(plant.tick(), ticks);
  EXPECT_NEAR(plant.tilt().angle.x(), a * t * t / 2, 1e-14);
  EXPECT_NEAR(plant.tilt().rate.x(), a * t, 1e-14);
  EXPECT_EQ(plant.tilt().angle.y(), 0.0);
  // B10: x_ddot = b theta - l theta_ddot with theta = a t^2 / 2, so x = b a t^4 / 24 - l a t^2 / 2
  // to first order in the tilt (0.01 rad at the end: the second-order terms are 1e-4 of it).
  const BallParameters& ball = robot.parameters().ball;
  const double k = ball.inertia_ratio, g = robot.parameters().gravity * 1000.0;
  const double b = g / (1 + k), l = (robot.parameters().platform.thickness + ball.radius + k * ball.radius) / (1 + k);
  const double x = b * a * std::pow(t, 4) / 24 - l * a * t * t / 2;
  EXPECT_NEAR(plant.ball().p_PQ.x(), x, 1e-3 * std::abs(x) + 1e-9);
  EXPECT_NEAR(plant.ball().p_PQ.y(), 0.0, 1e-12);
  EXPECT_EQ(plant.event(), BallEvent::none);
}

TEST(BallSimulation, ABallAtRestOnALevelStillPlateStaysAtRest) {
  const Robot robot;
  BallScenario scenario;
  scenario.start_position = Vector2(12.0, -7.0);
  BallSimulation plant(robot, scenario);
  for (int k = 0; k < 500; ++k) plant.advance(Vector2::Zero());
  EXPECT_EQ(plant.ball().p_PQ, Vector2(12.0, -7.0));
  EXPECT_EQ(plant.ball().v_PQ, Vector2::Zero());
}

}  // namespace
}  // namespace hexaglide
