#include "hexaglide/dynamics/forward_dynamics.hpp"

#include <cmath>
#include <limits>

#include "hexaglide/dynamics/mechanism_dynamics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/model/units.hpp"

namespace hexaglide {

std::string_view describe(StepStatus status) {
  switch (status) {
    case StepStatus::ok: return "ok";
    case StepStatus::wrench_undefined:
      return "a stage of the step put the platform where a bar does not reach its rail or is horizontal, so the "
             "actuators' wrench is undefined (a smaller time step may help)";
    case StepStatus::non_finite_forces: return "an actuator force is not finite";
  }
  return "unknown status";
}

std::string_view describe(DynamicsStop stop) {
  switch (stop) {
    case DynamicsStop::completed: return "reached the end of the simulation";
    case DynamicsStop::left_workspace: return "left the workspace";
    case DynamicsStop::wrench_undefined: return describe(StepStatus::wrench_undefined);
    case DynamicsStop::non_finite_forces: return describe(StepStatus::non_finite_forces);
    case DynamicsStop::invalid_options:
      return "the duration and the time step must be positive, dt at most the duration";
  }
  return "unknown stop";
}

namespace {

StateRate pack(const PlatformState& s) {
  StateRate x;
  x << s.p_WC, s.v_WC, s.Q_WP.coeffs(), s.w_W;
  return x;
}

PlatformState unpack(const StateRate& x) {
  PlatformState s;
  s.p_WC = x.segment<3>(0);
  s.v_WC = x.segment<3>(3);
  s.Q_WP.coeffs() = x.segment<4>(6);
  s.w_W = x.segment<3>(10);
  return s;
}

}  // namespace

StepStatus platform_state_rate(const Robot& robot, ActuatorForceProfile& profile, double t, const PlatformState& s,
                               StateRate& rate) {
  const Matrix3 R_WP = s.R_WP();
  Vector6 a;
  if (uses_mechanism_dynamics(robot)) {
    // The whole mechanism's mass matrix (docs/model.md "Dynamics with slider and bar masses",
    // "The machine as built").
    const std::optional<MechanismInstant> at = mechanism_instant(robot, s.p_WC, R_WP, s.twist());
    if (!at) return StepStatus::wrench_undefined;
    const Vector6 tau = profile.forces(t);
    if (!tau.allFinite()) return StepStatus::non_finite_forces;
    a = mechanism_acceleration(robot, *at, tau);
  } else {
    // The platform alone: its Newton-Euler in closed form, the thesis' model.
    const IkResult ik = inverse_kinematics(robot, s.p_WC, R_WP);
    const std::optional<Matrix6> jinv = inverse_jacobian(robot, ik);
    if (!jinv) return StepStatus::wrench_undefined;
    Vector6 tau = profile.forces(t);
    if (!tau.allFinite()) return StepStatus::non_finite_forces;
    if (robot.has_rail_friction()) tau += rail_friction(robot, -(*jinv * s.twist()));
    a = platform_acceleration(robot, R_WP, s.w_W, actuator_wrench(*jinv, tau));
  }
  // Q_dot = 1/2 (0, w_W) Q (docs/model.md), a quaternion product.
  const Eigen::Quaterniond w(0.0, s.w_W.x(), s.w_W.y(), s.w_W.z());
  rate << s.v_WC, a.head<3>(), 0.5 * (w * s.Q_WP).coeffs(), a.tail<3>();
  return StepStatus::ok;
}

StepStatus rk4_step(const Robot& robot, ActuatorForceProfile& profile, double t, double dt, PlatformState& state) {
  const StateRate x = pack(state);
  StateRate k1, k2, k3, k4;
  StepStatus status = platform_state_rate(robot, profile, t, state, k1);
  if (status == StepStatus::ok)
    status = platform_state_rate(robot, profile, t + 0.5 * dt, unpack(x + 0.5 * dt * k1), k2);
  if (status == StepStatus::ok)
    status = platform_state_rate(robot, profile, t + 0.5 * dt, unpack(x + 0.5 * dt * k2), k3);
  if (status == StepStatus::ok) status = platform_state_rate(robot, profile, t + dt, unpack(x + dt * k3), k4);
  if (status != StepStatus::ok) return status;
  PlatformState next = unpack(x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
  next.Q_WP.normalize();  // thesis eq. 8.33
  state = next;
  return StepStatus::ok;
}

long long step_count(const ForwardDynamicsOptions& o) {
  if (!(std::isfinite(o.duration) && std::isfinite(o.dt) && o.dt > 0.0 && o.duration > 0.0 && o.dt <= o.duration))
    return 0;
  // A duration that is a whole number of steps up to rounding (1 / 0.001) has that many.
  const double n = o.duration / o.dt;
  const double whole = std::round(n);
  return static_cast<long long>(std::abs(n - whole) <= 1e-9 * whole ? whole : std::ceil(n));
}

double step_time(const ForwardDynamicsOptions& o, long long k, long long n) {
  if (k >= n) return o.duration;
  return tick_time(k, o.dt);
}

ForwardDynamicsSummary simulate_forward_dynamics(const Robot& robot, ActuatorForceProfile& profile,
                                                 const PlatformState& initial, const ForwardDynamicsOptions& options,
                                                 const std::function<void(const DynamicsSample&)>& on_sample) {
  ForwardDynamicsSummary summary;
  summary.final_state = initial;
  const long long n = step_count(options);
  if (n == 0 || n > std::numeric_limits<int>::max()) {
    summary.stop = DynamicsStop::invalid_options;
    return summary;
  }
  DynamicsSample sample;
  sample.state = initial;
  sample.pose = initial.pose();
  const auto keep = [&](const PoseCheck& check) {
    sample.z = check.ik.z;
    summary.final_state = sample.state;
    summary.final_time = sample.t;
    const double speed = sample.state.v_WC.norm(), angular_speed = sample.state.w_W.norm();
    if (speed > summary.peak_speed) {
      summary.peak_speed = speed;
      summary.peak_speed_time = sample.t;
    }
    if (angular_speed > summary.peak_angular_speed) {
      summary.peak_angular_speed = angular_speed;
      summary.peak_angular_speed_time = sample.t;
    }
    if (on_sample) on_sample(sample);
  };
  PoseCheck check = check_pose(robot, sample.pose, options.workspace);
  if (!check.inside()) {
    summary.stop = DynamicsStop::left_workspace;
    summary.exit_check = check;
    return summary;
  }
  keep(check);
  for (long long k = 1; k <= n; ++k) {
    const double t0 = sample.t;
    const double t1 = step_time(options, k, n);
    const StepStatus status = rk4_step(robot, profile, t0, t1 - t0, sample.state);
    if (status != StepStatus::ok) {
      summary.stop =
          status == StepStatus::wrench_undefined ? DynamicsStop::wrench_undefined : DynamicsStop::non_finite_forces;
      summary.exit_time = t1;
      return summary;
    }
    sample.step = static_cast<int>(k);
    sample.t = t1;
    sample.pose = sample.state.pose();
    check = check_pose(robot, sample.pose, options.workspace);
    if (!check.inside()) {
      summary.stop = DynamicsStop::left_workspace;
      summary.exit_time = t1;
      summary.exit_check = check;
      return summary;
    }
    summary.steps = static_cast<int>(k);
    keep(check);
  }
  return summary;
}

}  // namespace hexaglide
