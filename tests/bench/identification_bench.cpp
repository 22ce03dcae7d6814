// Identification's speed (tests/bench/README.md): the regressor of one sample, the
// identification of every parameter from a 20 s log at 1 kHz (its motion by filter and FK, the
// stacked regressor, the base parameters and the weighted solve), and the plan of a 20 s
// excitation.
#include <benchmark/benchmark.h>

#include "as_built_robot.hpp"
#include "hexaglide/identification/excitation.hpp"
#include "hexaglide/identification/identification.hpp"
#include "hexaglide/identification/log_simulation.hpp"
#include "hexaglide/identification/regressor.hpp"

namespace hexaglide {
namespace {

/// lab.json's masses, friction and limits on a machine as built.
Robot lab_as_built() {
  RobotParameters p = test::as_built_parameters(11);
  p.limits.max_slider_speed = 500.0;
  p.limits.max_slider_acceleration = 10000.0;
  p.limits.max_force = 140.0;
  return Robot(p);
}

void BM_DynamicsRegressor(benchmark::State& state) {
  const Robot robot = lab_as_built();
  const Pose q(20.0, -30.0, 450.0, 0.1, -0.05, 0.2);
  Vector6 twist, acceleration;
  twist << 100.0, -50.0, 80.0, 0.3, -0.2, 0.5;
  acceleration << 1000.0, 2000.0, -500.0, 3.0, -2.0, 1.0;
  for (auto _ : state) benchmark::DoNotOptimize(dynamics_regressor(robot, q, twist, acceleration));
}
BENCHMARK(BM_DynamicsRegressor);

void BM_PlanExcitation20s(benchmark::State& state) {
  const Robot robot = lab_as_built();
  for (auto _ : state) {
    const ExcitationPlan plan = plan_excitation(robot);
    if (!plan.found) state.SkipWithError(plan.message.c_str());
    benchmark::DoNotOptimize(plan);
  }
}
BENCHMARK(BM_PlanExcitation20s)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_IdentifyFrom20sLogAt1kHz(benchmark::State& state) {
  const Robot robot = lab_as_built();
  const ExcitationPlan plan = plan_excitation(robot);
  LogSimulationOptions noise;
  noise.force_noise = 0.2;
  const LogSimulation log = simulate_log(robot, plan.t, plan.q, noise);
  std::vector<double> t;
  std::vector<SliderHeights> z;
  std::vector<Vector6> forces;
  for (const LogRow& row : log.rows) {
    t.push_back(row.t);
    z.push_back(row.z);
    forces.push_back(row.forces);
  }
  for (auto _ : state) {
    const LogMotionResult motion = logged_motion(robot, t, z);
    const IdentificationResult id = identify_dynamics(robot, motion.motion, forces);
    if (!id.solved()) state.SkipWithError(id.message.c_str());
    benchmark::DoNotOptimize(id);
  }
}
BENCHMARK(BM_IdentifyFrom20sLogAt1kHz)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hexaglide
BENCHMARK_MAIN();
