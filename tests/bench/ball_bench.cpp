// The ball's hot paths (docs/benchmarks.md): one RK4 step of the ball, one controller step
// (estimate, LQI, limits, IK, pose check), and a whole 10 s controlled scenario in the core.
// See README.md beside this file for what the figures mean.
#include <benchmark/benchmark.h>

#include "hexaglide/ball/figures.hpp"
#include "hexaglide/ball/simulation.hpp"

namespace hexaglide {
namespace {

void BM_BallStep(benchmark::State& state) {
  const Robot robot;
  const BallModel model(robot);
  // A tilting, turning plate: every term of B6 is at work.
  PlatformMotion start =
      platform_motion(Pose(0, 0, 400, 0.03, -0.02, 0.1), (Vector6() << 10, 0, 0, 0.2, 0.1, 0.05).finished(),
                      (Vector6() << 0, 100, 0, 1, -2, 0.5).finished());
  PlatformMotion middle = start, end = start;
  BallState ball;
  ball.p_PQ = Vector2(30, -20);
  ball.v_PQ = Vector2(50, 40);
  for (auto _ : state) {
    benchmark::DoNotOptimize(start);
    BallState s = ball;
    const BallRates rates = step_ball(model, s, start, middle, end, 0.001);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(rates);
  }
}
BENCHMARK(BM_BallStep);

void BM_ControllerStep(benchmark::State& state) {
  const Robot robot;
  const BallModel model(robot);
  const CameraOptions camera_options;
  BallCamera camera(camera_options, 0.001);
  BallController controller(robot, BallControllerOptions{}, camera_options);
  const BallPath circle = BallPath::circle(100, 4);
  // The plant runs outside the timed section: only the controller's step is measured, with a
  // frame arriving every 16.7 ms as in a real run.
  BallState ball;
  std::int64_t k = 0;
  BallCommand command;
  for (auto _ : state) {
    state.PauseTiming();
    const std::optional<BallMeasurement> m = camera.tick(k, ball.p_PQ);
    const BallReference target = circle.at(k * 0.001);
    state.ResumeTiming();
    command = controller.step(k, target, m);
    benchmark::DoNotOptimize(command);
    state.PauseTiming();
    const PlatformMotion s0 = tilting_platform(controller.options().centre, command.tilt, 0.0);
    const PlatformMotion s1 = tilting_platform(controller.options().centre, command.tilt, 0.0005);
    const PlatformMotion s2 = tilting_platform(controller.options().centre, command.tilt, 0.001);
    step_ball(model, ball, s0, s1, s2, 0.001);
    ++k;
    state.ResumeTiming();
  }
}
BENCHMARK(BM_ControllerStep);

void BM_ControlledRun10s(benchmark::State& state) {
  const Robot robot;
  BallScenario scenario;
  scenario.target = BallPath::circle(100, 4);
  for (auto _ : state) {
    const BallRun run = run_ball_scenario(robot, scenario);
    const BallFigures figures = ball_figures(run, scenario);
    benchmark::DoNotOptimize(figures);
  }
}
BENCHMARK(BM_ControlledRun10s)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hexaglide

BENCHMARK_MAIN();
