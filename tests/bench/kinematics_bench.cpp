// The 1 kHz hot paths: IK of one pose, Jac of one pose, one FK solve of the thesis' example;
// and, offline, every assembly mode of the thesis' example heights (fk --all), on the thesis'
// robot and on one as built.
// See README.md beside this file for what the figures mean.
#include <benchmark/benchmark.h>

#include "hexaglide/certify/assembly_modes.hpp"
#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "perturbed_robot.hpp"
#include "thesis_values.hpp"

namespace hexaglide {
namespace {

/// Times `f(robot, q)` at the Fig. 5.2 pose (q passed through DoNotOptimize so that it is
/// not folded away), on the thesis' robot unless told otherwise.
template <class F>
void at_fig_5_2_pose(benchmark::State& state, F f, const Robot& robot = Robot()) {
  Pose q = thesis::fig_5_2_pose();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    auto result = f(robot, q);
    benchmark::DoNotOptimize(result);
  }
}

void BM_InverseKinematics(benchmark::State& state) {
  at_fig_5_2_pose(state, [](const Robot& r, const Pose& q) { return inverse_kinematics(r, q); });
}
BENCHMARK(BM_InverseKinematics);

/// A machine as built: every leg's geometry its own, every rail a few mrad off vertical
/// (docs/model.md "The machine as built"): the general formulas.
Robot as_built_robot() { return Robot(test::perturbed_robot_parameters(1)); }

void BM_InverseKinematicsAsBuilt(benchmark::State& state) {
  at_fig_5_2_pose(
      state, [](const Robot& r, const Pose& q) { return inverse_kinematics(r, q); }, as_built_robot());
}
BENCHMARK(BM_InverseKinematicsAsBuilt);

// The pose check that every command and fk_poses.csv's `reachable` column run per pose.
void BM_CheckPose(benchmark::State& state) {
  at_fig_5_2_pose(state, [](const Robot& r, const Pose& q) { return check_pose(r, q); });
}
BENCHMARK(BM_CheckPose);

void BM_InverseJacobian(benchmark::State& state) {
  at_fig_5_2_pose(state, [](const Robot& r, const Pose& q) { return inverse_jacobian(r, q); });
}
BENCHMARK(BM_InverseJacobian);

void BM_InverseJacobianAsBuilt(benchmark::State& state) {
  at_fig_5_2_pose(
      state, [](const Robot& r, const Pose& q) { return inverse_jacobian(r, q); }, as_built_robot());
}
BENCHMARK(BM_InverseJacobianAsBuilt);

void BM_JacobianAnalysis(benchmark::State& state) {
  at_fig_5_2_pose(state, [](const Robot& r, const Pose& q) { return analyse_jacobian(r, q); });
}
BENCHMARK(BM_JacobianAnalysis);

/// The direct-singularity test of every FK iterate: the reciprocal-condition estimate, and
/// at_direct_singularity, which gives the same answer from a bound (no estimate far from one).
void BM_PhiQReciprocalCondition(benchmark::State& state) {
  const Robot robot;
  const IkResult ik = inverse_kinematics(robot, thesis::fig_5_2_pose());
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik);
    const bool singular = !(phi_q_reciprocal_condition(robot, ik) >= kDirectSingularityReciprocalCondition);
    benchmark::DoNotOptimize(singular);
  }
}
BENCHMARK(BM_PhiQReciprocalCondition);

void BM_AtDirectSingularity(benchmark::State& state) {
  const Robot robot;
  const IkResult ik = inverse_kinematics(robot, thesis::fig_5_2_pose());
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik);
    const bool singular = at_direct_singularity(robot, ik);
    benchmark::DoNotOptimize(singular);
  }
}
BENCHMARK(BM_AtDirectSingularity);

/// The scaled Phi_q's condition number as the feasibility check takes it at every millisecond
/// (from the Gram matrix), at the Fig. 5.2 pose and at the symmetric reference pose, where
/// singular values coincide; BM_JacobianAnalysis takes it by the SVD.
void BM_PhiQConditionNumber(benchmark::State& state) {
  const Robot robot;
  const IkResult ik = inverse_kinematics(robot, state.range(0) == 0 ? thesis::fig_5_2_pose() : reference_pose());
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik);
    benchmark::DoNotOptimize(phi_q_condition_number(robot, ik));
  }
}
BENCHMARK(BM_PhiQConditionNumber)->Arg(0)->Arg(1);

void solve_thesis_example(benchmark::State& state, FkMethod method) {
  const Robot robot;
  const SliderHeights z = thesis_example_heights();
  FkOptions options;
  options.method = method;
  FkResult result;
  result.errors.reserve(static_cast<std::size_t>(options.max_iterations) + 1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(z);
    solve_forward_kinematics(robot, z, options, result);
    benchmark::DoNotOptimize(result.pose);
  }
  if (!result.converged()) state.SkipWithError("FK did not converge");
  state.counters["iterations"] = result.iterations;
}

void BM_ForwardKinematicsNewton(benchmark::State& state) { solve_thesis_example(state, FkMethod::newton); }
BENCHMARK(BM_ForwardKinematicsNewton);

void BM_ForwardKinematicsSeed(benchmark::State& state) { solve_thesis_example(state, FkMethod::seed); }
BENCHMARK(BM_ForwardKinematicsSeed);

/// Every assembly mode, proven complete (target: 10 s). Argument 0: the thesis' example
/// heights; 1: the reference pose's (all equal: symmetric modes).
/// A robot as built (docs/model.md "The machine as built"), at the scales of a real machine:
/// each rail 0.1 to 0.4 mm off its foot and 1 to 5 mrad off vertical, bars 0.03 to 0.09 mm off
/// 1000, joints 0.1 to 0.4 mm off, encoder offsets of 0.8 to 2.4 mm (fixed values, so that
/// every run times the same search).
Robot robot_as_built() {
  RobotParameters p;
  const Robot thesis;
  for (int i = 0; i < kLegs; ++i) {
    const double s = (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + 0.4 * i);  // 1, -1.4, 1.8, -2.2, 2.6, -3
    LegOverrides& o = p.leg_overrides[static_cast<std::size_t>(i)];
    o.rail_point = thesis.rail_feet_W()[i] + Vector3(0.1 * s, -0.07 * s, 0.05 * s);
    o.rail_direction = Vector3(1.3e-3 * s, 0.8e-3 * (3.5 - i), 1.0);
    o.bar_length = 1000.0 + 0.03 * s;
    o.platform_joint = thesis.joints_P()[i] + Vector3(-0.08 * s, 0.1 * s, 0.05 * (2.5 - i));
    o.encoder_offset = 0.8 * s;
  }
  return Robot(p);
}

void BM_AllAssemblyModes(benchmark::State& state) {
  const Robot robot = state.range(0) == 2 ? robot_as_built() : Robot();
  const SliderHeights z =
      state.range(0) != 1 ? thesis_example_heights() : inverse_kinematics(robot, reference_pose()).z;
  AssemblyModes r;
  for (auto _ : state) benchmark::DoNotOptimize(r = all_assembly_modes(robot, z));
  state.counters["modes"] = static_cast<double>(r.solutions.size());
  state.counters["boxes"] = static_cast<double>(r.boxes);
  state.counters["complete"] = r.complete ? 1 : 0;
}
BENCHMARK(BM_AllAssemblyModes)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace hexaglide

BENCHMARK_MAIN();
