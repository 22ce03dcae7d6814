// The dynamics' speed targets (docs/benchmarks.md): one RK4 step, 10 s of forward dynamics at 1 ms, the
// inverse dynamics of 10,000 samples, in the core; and the fd and id commands run in-process
// without images (CSV reading and writing included). See README.md beside this file.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <vector>

#include <benchmark/benchmark.h>

#include "as_built_robot.hpp"
#include "commands/dynamics/fd.hpp"
#include "commands/dynamics/id.hpp"
#include "hexaglide/dynamics/forward_dynamics.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/dynamics/mechanism_dynamics.hpp"

namespace hexaglide {
namespace {

/// Holding forces plus sinusoids: the platform moves in all six coordinates and stays inside.
class WobblingForces final : public ActuatorForceProfile {
 public:
  explicit WobblingForces(double hold) : hold_(hold) {}
  Vector6 forces(double t) override {
    Vector6 tau;
    for (int i = 0; i < kLegs; ++i) tau[i] = hold_ + 0.3 * std::sin(5.0 * t + 1.1 * i);
    return tau;
  }

 private:
  double hold_;
};

/// assets/robots/lab.json's masses and friction (docs/model.md "Dynamics with slider and bar
/// masses"), with a payload: every term of the mechanism's dynamics at work.
Robot lab_robot() {
  RobotParameters p;
  p.legs = LegParameters{.slider_mass = 1.2, .bar_mass = 0.35, .viscous_friction = 20.0, .coulomb_friction = 2.0};
  p.payload = PayloadParameters{.mass = 0.4, .position_P = Vector3(30.0, -20.0, 25.0)};
  return Robot(p);
}

/// RK4 steps of 1 ms under the robot's holding forces plus sinusoids.
void rk4_steps(benchmark::State& state, const Robot& robot) {
  WobblingForces forces(actuator_loads(robot, reference_pose(), Vector6::Zero(), Vector6::Zero())->forces.mean());
  const PlatformState start = PlatformState::at_rest(Pose(20, -10, 420, 0.05, -0.03, 0.1));
  PlatformState s = start;
  double t = 0.0;
  for (auto _ : state) {
    if (rk4_step(robot, forces, t, 1e-3, s) != StepStatus::ok) s = start;
    t += 1e-3;
    benchmark::DoNotOptimize(s);
  }
}

void BM_Rk4Step(benchmark::State& state) { rk4_steps(state, Robot()); }
BENCHMARK(BM_Rk4Step);

// The mass matrix, its velocity-product terms and a Cholesky solve in each of the four stages.
void BM_Rk4StepWithMasses(benchmark::State& state) { rk4_steps(state, lab_robot()); }
BENCHMARK(BM_Rk4StepWithMasses);

// The machine as built (tests/as_built_robot.hpp): each leg's geometry, masses and friction its
// own, the platform's centre of mass off C and a full inertia tensor.
void BM_Rk4StepAsBuilt(benchmark::State& state) { rk4_steps(state, Robot(test::as_built_parameters(41))); }
BENCHMARK(BM_Rk4StepAsBuilt);

/// One evaluation of forward dynamics' right-hand side (platform_state_rate: IK, Jac, the mass
/// matrix, the velocity terms, friction and a Cholesky solve) at a moving state.
void state_rate(benchmark::State& state, const Robot& robot) {
  ConstantForces forces(actuator_loads(robot, reference_pose(), Vector6::Zero(), Vector6::Zero())->forces);
  PlatformState s = PlatformState::at_rest(Pose(20, -10, 420, 0.05, -0.03, 0.1));
  s.v_WC = Vector3(120.0, -80.0, 60.0);
  s.w_W = Vector3(0.4, -0.3, 0.5);
  StateRate rate;
  for (auto _ : state) {
    benchmark::DoNotOptimize(platform_state_rate(robot, forces, 0.0, s, rate));
    benchmark::DoNotOptimize(rate);
  }
}

void BM_StateRateWithMasses(benchmark::State& state) { state_rate(state, lab_robot()); }
BENCHMARK(BM_StateRateWithMasses);
void BM_StateRateAsBuilt(benchmark::State& state) { state_rate(state, Robot(test::as_built_parameters(41))); }
BENCHMARK(BM_StateRateAsBuilt);

/// The inverse dynamics of one sample: actuator_loads at a moving pose.
void one_sample(benchmark::State& state, const Robot& robot) {
  const Pose q(20, -10, 420, 0.05, -0.03, 0.1);
  const Vector6 twist = (Vector6() << 120.0, -80.0, 60.0, 0.4, -0.3, 0.5).finished();
  const Vector6 acceleration = (Vector6() << 900.0, -600.0, 400.0, 3.0, -2.0, 4.0).finished();
  for (auto _ : state) benchmark::DoNotOptimize(actuator_loads(robot, q, twist, acceleration));
}

void BM_InverseDynamicsSampleWithMasses(benchmark::State& state) { one_sample(state, lab_robot()); }
BENCHMARK(BM_InverseDynamicsSampleWithMasses);
void BM_InverseDynamicsSampleAsBuilt(benchmark::State& state) {
  one_sample(state, Robot(test::as_built_parameters(41)));
}
BENCHMARK(BM_InverseDynamicsSampleAsBuilt);

void BM_ForwardDynamics10s(benchmark::State& state) {
  // 10,000 steps of 1 ms, each with the pose check (reject_singular), as fd runs them.
  const Robot robot;
  WobblingForces forces(-4.905);
  ForwardDynamicsOptions options;
  options.duration = 10.0;
  options.dt = 1e-3;
  for (auto _ : state) {
    const ForwardDynamicsSummary s =
        simulate_forward_dynamics(robot, forces, PlatformState::at_rest(reference_pose()), options);
    if (s.steps != 10000) state.SkipWithError("the motion left the workspace");
    benchmark::DoNotOptimize(s);
  }
  state.SetLabel("10,000 steps");
}
BENCHMARK(BM_ForwardDynamics10s)->Unit(benchmark::kMillisecond);

/// 10,000 poses of a smooth motion over 10 s.
struct Samples {
  std::vector<double> t;
  std::vector<Pose> q;
  Samples() {
    for (int k = 0; k < 10000; ++k) {
      const double x = k * 1e-3, w = 2 * std::numbers::pi * x / 10;
      t.push_back(x);
      q.emplace_back(80 * std::sin(w), 50 * std::sin(2 * w), 420 + 40 * std::sin(3 * w), 0.1 * std::sin(w),
                     0.08 * std::cos(2 * w) - 0.08, 0.15 * std::sin(w));
    }
  }
};

/// Differentiation and the forces of every sample, the buffers allocated once outside.
void inverse_dynamics_10k(benchmark::State& state, const Robot& robot) {
  const Samples samples;
  const std::size_t n = samples.t.size();
  std::vector<Vector6> twist(n), acceleration(n);
  std::vector<Matrix3> R(n);
  std::vector<ActuatorLoads> loads(n);
  for (auto _ : state) {
    differentiate_trajectory(samples.t, samples.q, R, TrajectoryMotion{twist, acceleration});
    for (std::size_t k = 0; k < n; ++k) loads[k] = *actuator_loads(robot, samples.q[k], twist[k], acceleration[k]);
    benchmark::DoNotOptimize(loads.data());
  }
  state.SetLabel("10,000 samples");
}

void BM_InverseDynamics10k(benchmark::State& state) { inverse_dynamics_10k(state, Robot()); }
BENCHMARK(BM_InverseDynamics10k)->Unit(benchmark::kMillisecond);

// The same with lab.json's slider and bar masses, friction and a payload.
void BM_InverseDynamics10kWithMasses(benchmark::State& state) { inverse_dynamics_10k(state, lab_robot()); }
BENCHMARK(BM_InverseDynamics10kWithMasses)->Unit(benchmark::kMillisecond);

/// A temporary folder for the commands' files, removed at the end.
struct Folder {
  std::filesystem::path path = std::filesystem::temp_directory_path() / "hexaglide_dynamics_bench";
  Folder() { std::filesystem::create_directories(path); }
  ~Folder() { std::filesystem::remove_all(path); }
};

app::ExitStatus run_command(const std::filesystem::path& out, auto&& run, const Robot& robot = Robot()) {
  app::CommonOptions common;
  common.output_dir = out;
  common.no_images = true;
  common.json = true;
  std::ostringstream text, errors;
  app::Context ctx(robot, common, text, errors);
  return run(ctx);
}

void BM_FdCommand10s(benchmark::State& state) {
  // `fd --forces ... --time 10 --dt 0.001 --no-images` in-process: the expressions parsed and
  // evaluated by muParser, fd_trajectory.csv (10,001 rows) written.
  const Folder folder;
  app::FdOptions options;
  options.forces =
      "[-4.905+0.3*sin(5*t) -4.905+0.3*sin(5*t+1.1) -4.905+0.3*sin(5*t+2.2) -4.905+0.3*sin(5*t+3.3) "
      "-4.905+0.3*sin(5*t+4.4) -4.905+0.3*sin(5*t+5.5)]";
  options.time = 10.0;
  for (auto _ : state) {
    if (run_command(folder.path, [&](app::Context& ctx) { return app::run_fd(options, ctx); }) != app::ExitStatus::ok)
      state.SkipWithError("fd failed");
  }
}
BENCHMARK(BM_FdCommand10s)->Unit(benchmark::kMillisecond);

/// `id --trajectory FILE --no-images` in-process on 10,000 poses: the CSV read and checked,
/// every pose checked, differentiated, solved, id_forces.csv written.
void id_command_10k(benchmark::State& state, const Robot& robot) {
  const Folder folder;
  const Samples samples;
  {
    std::ofstream f(folder.path / "poses.csv");
    f.precision(17);
    f << "t,x,y,z,rx,ry,rz\n";
    for (std::size_t k = 0; k < samples.t.size(); ++k) {
      f << samples.t[k];
      for (int c = 0; c < 6; ++c) f << ',' << samples.q[k][c];
      f << '\n';
    }
  }
  const app::IdOptions options{folder.path / "poses.csv"};
  for (auto _ : state) {
    if (run_command(
            folder.path / "out", [&](app::Context& ctx) { return app::run_id(options, ctx); }, robot) !=
        app::ExitStatus::ok)
      state.SkipWithError("id failed");
  }
}

void BM_IdCommand10k(benchmark::State& state) { id_command_10k(state, Robot()); }
BENCHMARK(BM_IdCommand10k)->Unit(benchmark::kMillisecond);

// With lab.json's masses, friction and drives: the motor figures too.
void BM_IdCommand10kWithMasses(benchmark::State& state) {
  RobotParameters p = lab_robot().parameters();
  p.drives = DriveParameters{.screw_lead = 10.0, .efficiency = 0.9, .rotor_inertia = 1.3e-5, .gear_ratio = 1.0};
  id_command_10k(state, Robot(p));
}
BENCHMARK(BM_IdCommand10kWithMasses)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hexaglide

BENCHMARK_MAIN();
