// The workspace for a fixed orientation (closed form per column, against the thesis'
// point-by-point way), its boundary mesh, the singularity scan at its defaults, and the accuracy
// map over it (docs/accuracy.md).
// See README.md beside this file for what the figures mean.
#include <numbers>

#include <benchmark/benchmark.h>

#include "hexaglide/calibration/accuracy.hpp"
#include "hexaglide/workspace/singularity_scan.hpp"
#include "hexaglide/workspace/workspace.hpp"
#include "hexaglide/workspace/workspace_boundary.hpp"

namespace hexaglide {
namespace {

constexpr double kPi = std::numbers::pi;

/// Argument 0: the level orientation; 1: the thesis' Fig. 6.2 (pi/6, pi/6, 0).
Vector3 orientation(const benchmark::State& state) {
  return state.range(0) == 0 ? Vector3::Zero() : Vector3(kPi / 6, kPi / 6, 0);
}

void BM_Workspace10mm(benchmark::State& state) {
  const Robot robot;
  const Vector3 rpy = orientation(state);
  for (auto _ : state) benchmark::DoNotOptimize(compute_workspace(robot, rpy, 10.0).volume);
}
BENCHMARK(BM_Workspace10mm)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// The same with rail 2 tilted by 0.15 rad (docs/model.md "Workspace for a fixed orientation",
/// the machine as built): that leg's pieces per column, and Phi_q at every grid point inside.
void BM_Workspace10mmTiltedRail(benchmark::State& state) {
  RobotParameters p;
  p.leg_overrides[1].rail_direction = Vector3(0.09313, 0.11684, 0.98877);
  const Robot robot(p);
  const Vector3 rpy = orientation(state);
  for (auto _ : state) benchmark::DoNotOptimize(compute_workspace(robot, rpy, 10.0).volume);
}
BENCHMARK(BM_Workspace10mmTiltedRail)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// docs/interface.md's example tolerances: all 54 parameters.
Tolerances example_tolerances() {
  Tolerances t;
  t.parameters = parameters_of(kGeometryGroups);
  for (const GeometryParameter& p : t.parameters)
    t.sd.push_back(p.group == GeometryGroup::rail_direction ? 0.0005
                   : p.group == GeometryGroup::rail_point   ? 0.1
                                                            : 0.05);
  return t;
}

void BM_AccuracyMap10mm(benchmark::State& state) {
  const Robot robot;
  const Vector3 rpy = orientation(state);
  const Tolerances t = example_tolerances();
  for (auto _ : state) benchmark::DoNotOptimize(map_accuracy(robot, t, rpy, 10.0).position_rms);
}
BENCHMARK(BM_AccuracyMap10mm)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_AccuracyMonteCarlo200(benchmark::State& state) {
  const Robot robot;
  const Tolerances t = example_tolerances();
  for (auto _ : state)
    benchmark::DoNotOptimize(monte_carlo_pose_error(robot, t, Pose(0, 0, 450, 0, 0, 0), 200, 1).position_rms);
}
BENCHMARK(BM_AccuracyMonteCarlo200)->Unit(benchmark::kMillisecond);

void BM_Workspace2mm(benchmark::State& state) {
  const Robot robot;
  const Vector3 rpy = orientation(state);
  for (auto _ : state) benchmark::DoNotOptimize(compute_workspace(robot, rpy, 2.0).volume);
}
BENCHMARK(BM_Workspace2mm)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_WorkspacePointByPoint10mm(benchmark::State& state) {
  const Robot robot;
  const Vector3 rpy = orientation(state);
  for (auto _ : state) benchmark::DoNotOptimize(workspace_by_point_check(robot, rpy, 10.0).points);
}
BENCHMARK(BM_WorkspacePointByPoint10mm)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_WorkspaceBoundary(benchmark::State& state) {
  const Robot robot;
  const Vector3 rpy = orientation(state);
  for (auto _ : state) benchmark::DoNotOptimize(workspace_boundary(robot, rpy, default_boundary_cell(robot)).triangles);
}
BENCHMARK(BM_WorkspaceBoundary)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_SingularityScanDefaults(benchmark::State& state) {
  const Robot robot;
  for (auto _ : state) benchmark::DoNotOptimize(scan_singularities(robot).samples);
}
BENCHMARK(BM_SingularityScanDefaults)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace hexaglide

BENCHMARK_MAIN();
