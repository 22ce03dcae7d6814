// Calibration's speed (tests/bench/README.md): the fit of the default parameters from 100
// whole poses, and the plan of 50 poses.
#include <random>

#include <benchmark/benchmark.h>

#include "hexaglide/calibration/calibration.hpp"
#include "hexaglide/calibration/calibration_plan.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "perturbed_robot.hpp"

namespace hexaglide {
namespace {

std::vector<CalibrationMeasurement> measurements(int count) {
  RobotParameters truth = test::perturbed_robot_parameters(3);
  const Robot nominal;
  for (int i = 0; i < kLegs; ++i) truth.leg_overrides[static_cast<std::size_t>(i)].platform_joint->z() = 0.0;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> xy(-200, 200), z(250, 650), angle(-0.25, 0.25);
  std::vector<Pose> poses;
  while (static_cast<int>(poses.size()) < count) {
    const Pose q(xy(rng), xy(rng), z(rng), angle(rng), angle(rng), angle(rng));
    if (check_pose(nominal, q).inside()) poses.push_back(q);
  }
  return simulate_measurements(Robot(truth), poses, MeasurementNoise{}, 2).measurements;
}

void BM_Calibrate100Poses(benchmark::State& state) {
  const Robot nominal;
  const std::vector<CalibrationMeasurement> m = measurements(100);
  for (auto _ : state) {
    CalibrationResult r = calibrate(nominal, m);
    if (!r.solved()) state.SkipWithError(r.message.c_str());
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Calibrate100Poses)->Unit(benchmark::kMillisecond);

void BM_Plan50Poses(benchmark::State& state) {
  const Robot nominal;
  for (auto _ : state) {
    CalibrationPlan plan = plan_calibration(nominal, 50);
    benchmark::DoNotOptimize(plan);
  }
}
BENCHMARK(BM_Plan50Poses)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace hexaglide

BENCHMARK_MAIN();
