#pragma once
/// Forward dynamics (thesis section 8.1, docs/model.md "Rigid-body dynamics of the platform"):
/// the platform's motion under actuator forces given as a function of time, integrated with
/// classical RK4 on the coupled state (position, velocity, quaternion, angular velocity), the
/// wrench evaluated at the pose of every stage, the quaternion renormalised after every step.
#include <functional>
#include <string_view>

#include "hexaglide/dynamics/platform_dynamics.hpp"
#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide {

/// Actuator forces as a function of time: what forward dynamics takes. Implement forces() for
/// a profile of your own (the program has six expressions in t and a CSV table; a controller
/// has its control law). It is called in increasing t within a step (t, t + dt/2 twice,
/// t + dt), and must not allocate if the step is to run at 1 kHz.
class ActuatorForceProfile {
 public:
  virtual ~ActuatorForceProfile() = default;
  /// The six actuator forces tau (N, positive pushes the slider down) at time t (s). Must not
  /// throw: a force that cannot be given is NaN (or infinite), which ends a step with
  /// StepStatus::non_finite_forces and a simulation with DynamicsStop::non_finite_forces.
  virtual Vector6 forces(double t) = 0;
};

/// The same forces at every t.
class ConstantForces final : public ActuatorForceProfile {
 public:
  explicit ConstantForces(const Vector6& tau) : tau_(tau) {}
  Vector6 forces(double) override { return tau_; }

 private:
  Vector6 tau_;
};

/// How one RK4 step ended.
enum class StepStatus {
  ok,
  /// A stage's pose has a bar that does not reach its rail or is horizontal: Jinv, and so the
  /// wrench, is undefined there (a step too long for the motion, or the platform far outside).
  wrench_undefined,
  /// The profile gave a force that is NaN or infinite at a stage's time.
  non_finite_forces,
};

/// A short English phrase for a status.
std::string_view describe(StepStatus status);

/// The time derivative of the state at time t: (v_WC, a_WC) and the rates of the quaternion
/// (1/2 (0, w_W) Q_WP, docs/model.md; the thesis' eq. 8.27 drops the 1/2) and of w_W, with the
/// wrench Jinv^T (tau(t) + rail friction) at the state's pose: through the platform's
/// Newton-Euler when only the platform has mass and its centre of mass is C, through the whole
/// mechanism's mass matrix (mechanism_dynamics.hpp's uses_mechanism_dynamics) when the sliders,
/// bars or a payload have mass or the centre of mass is off C. Components of `rate` in the
/// order of PlatformState: p, v, then Q's coefficients (x, y, z, w), then w.
using StateRate = Eigen::Matrix<double, 13, 1>;
StepStatus platform_state_rate(const Robot& robot, ActuatorForceProfile& profile, double t, const PlatformState& s,
                               StateRate& rate);

/// One classical RK4 step of length dt (s) from time t: advances `state` in place (the
/// quaternion renormalised at the end, thesis eq. 8.33). On a status other than ok, `state` is
/// left as it was. No allocation, no I/O (its cost: tests/bench/README.md).
StepStatus rk4_step(const Robot& robot, ActuatorForceProfile& profile, double t, double dt, PlatformState& state);

/// One computed instant of a simulation.
struct DynamicsSample {
  int step = 0;    ///< 0 for the initial state
  double t = 0.0;  ///< s
  PlatformState state;
  Pose pose;        ///< state.pose()
  SliderHeights z;  ///< the slider heights there (mm)
};

/// What simulate_forward_dynamics runs.
struct ForwardDynamicsOptions {
  double duration = 1.0;  ///< simulated time T (s), > 0
  double dt = 1e-3;       ///< step (s), in (0, duration]; the last step is shortened to end at T
  /// What counts as leaving the workspace: a direct singularity does, since the actuators
  /// cannot hold the platform there.
  PoseCheckOptions workspace{.reject_singular = true, .min_bar_angle = 0.0};
};

/// Why a simulation ended.
enum class DynamicsStop {
  completed,          ///< it reached T
  left_workspace,     ///< a step ended outside the workspace (check_pose failed)
  wrench_undefined,   ///< a stage of a step had no wrench (StepStatus::wrench_undefined)
  non_finite_forces,  ///< the profile gave a NaN or infinite force
  invalid_options,    ///< duration or dt not positive and finite, dt > duration, or more
                      ///< steps than an int counts
};

/// A short English phrase for a stop.
std::string_view describe(DynamicsStop stop);

/// The outcome of a simulation.
struct ForwardDynamicsSummary {
  DynamicsStop stop = DynamicsStop::completed;
  /// Steps taken whose end state is kept (the samples given are steps + 1 with the initial one).
  int steps = 0;
  /// The last state kept, and its time (s).
  PlatformState final_state;
  double final_time = 0.0;
  /// For every stop but completed: the end time (s) of the step that failed, i.e. the first
  /// step time found outside (the platform left between final_time and exit_time). 0 when the
  /// initial state is outside already.
  double exit_time = 0.0;
  /// For left_workspace: the pose check that failed there (its reason: report_format's
  /// unreachable_reason in the program).
  PoseCheck exit_check;
  /// Largest speed |v_WC| (mm/s) and angular speed |w_W| (rad/s) over the kept samples, and when.
  double peak_speed = 0.0, peak_speed_time = 0.0;
  double peak_angular_speed = 0.0, peak_angular_speed_time = 0.0;

  /// True for left_workspace and wrench_undefined: the platform went where the model stops.
  bool left() const { return stop == DynamicsStop::left_workspace || stop == DynamicsStop::wrench_undefined; }
};

/// The number of steps of length dt that cover T (the last one may be shorter), or 0 when the
/// options are invalid. Steps end at min(k dt, T), k = 1..n.
long long step_count(const ForwardDynamicsOptions& options);

/// The end time (s) of step k of n (1 <= k <= n = step_count): k dt from the step number (not
/// summed), computed as k / (1 / dt) when 1 / dt is whole so that it is the double nearest the
/// decimal time; the last one exactly the duration.
double step_time(const ForwardDynamicsOptions& options, long long k, long long n);

/// Integrates from `initial` at t = 0 to T with rk4_step, and checks every step's end pose with
/// check_pose(robot, q, options.workspace): it stops at the first one outside, keeping what came
/// before. `on_sample` (may be empty) receives the initial state (when it is inside) and the
/// end state of every step kept, in order, as they are computed. Allocates nothing itself, so
/// its cost is that of the steps and of `on_sample`.
ForwardDynamicsSummary simulate_forward_dynamics(const Robot& robot, ActuatorForceProfile& profile,
                                                 const PlatformState& initial, const ForwardDynamicsOptions& options,
                                                 const std::function<void(const DynamicsSample&)>& on_sample = {});

}  // namespace hexaglide
