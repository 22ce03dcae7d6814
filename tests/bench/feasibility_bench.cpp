// The feasibility check and the retiming (tests/bench/README.md has the targets), with
// assets/robots/lab.json: slider and bar masses, rail friction, a payload and every limit.
#include <cmath>
#include <numbers>
#include <vector>

#include <benchmark/benchmark.h>

#include "hexaglide/feasibility/retime.hpp"
#include "hexaglide/feasibility/trajectory_check.hpp"
#include "io/robot_file.hpp"

namespace hexaglide {
namespace {

Robot lab() { return io::load_robot(HEXAGLIDE_ASSETS_DIR "/robots/lab.json"); }

/// `rows` poses of a smooth motion over `duration` s, at rest at both ends: a 100 mm circle
/// with a tilt and a yaw.
struct Path {
  std::vector<double> t;
  std::vector<Pose> q;
  Path(int rows, double duration) {
    for (int k = 0; k < rows; ++k) {
      const double s = static_cast<double>(k) / (rows - 1);
      const double phase = 2 * std::numbers::pi * (s - std::sin(2 * std::numbers::pi * s) / (2 * std::numbers::pi));
      t.push_back(s * duration);
      q.emplace_back(100 * std::sin(phase), 100 * (1 - std::cos(phase)), 400 + 30 * std::sin(phase),
                     0.1 * std::sin(phase), -0.08 * std::sin(phase), 0.05 * std::sin(phase));
    }
  }
};

// check of 10,001 samples: 101 rows 0.1 s apart, each interval sampled every 1 ms.
void BM_Check10kSamples(benchmark::State& state) {
  const Robot robot = lab();
  const LimitEvaluator evaluator(robot);
  const Path path(101, 10.0);
  for (auto _ : state) {
    TrajectoryChecker checker(evaluator);
    TrajectorySampler::Sample sample;
    LimitUses uses;
    for (std::size_t k = 0; k < path.t.size(); ++k) checker.push(path.t[k], path.q[k]);
    checker.finish();
    while (checker.next(sample, uses)) benchmark::DoNotOptimize(uses);
    if (checker.record().samples() != 10001) state.SkipWithError("not 10,001 samples");
    if (!checker.record().feasible()) state.SkipWithError("the benchmark's motion breaks a limit");
  }
  state.SetLabel("10,001 samples");
}
BENCHMARK(BM_Check10kSamples)->Unit(benchmark::kMillisecond);

// The retiming of a 1,000-point path: the grid's answer (TOPP-RA, three passes with viscous
// friction), before the re-check.
void BM_Retime1000Points(benchmark::State& state) {
  const Robot robot = lab();
  const LimitEvaluator evaluator(robot);
  const Path path(1000, 10.0);
  RetimeOptions options;
  options.recheck = false;
  for (auto _ : state) {
    const Retimed r = retime(evaluator, path.t, path.q, options);
    if (!r.retimed()) state.SkipWithError("not retimed");
    benchmark::DoNotOptimize(r.duration);
  }
  state.SetLabel("1,000 points");
}
BENCHMARK(BM_Retime1000Points)->Unit(benchmark::kMillisecond);

// The same with the re-check at every 1 ms of the result and the refinement it asks for.
void BM_Retime1000PointsRechecked(benchmark::State& state) {
  const Robot robot = lab();
  const LimitEvaluator evaluator(robot);
  const Path path(1000, 10.0);
  for (auto _ : state) {
    const Retimed r = retime(evaluator, path.t, path.q);
    if (!r.retimed()) state.SkipWithError("not retimed");
    benchmark::DoNotOptimize(r.duration);
    state.counters["refinements"] = r.refinements;
    state.counters["grid"] = static_cast<double>(r.s.size());
  }
}
BENCHMARK(BM_Retime1000PointsRechecked)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hexaglide

BENCHMARK_MAIN();
