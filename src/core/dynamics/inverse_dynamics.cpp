#include "hexaglide/dynamics/inverse_dynamics.hpp"

#include <algorithm>

#include "hexaglide/dynamics/mechanism_dynamics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"

namespace hexaglide {

std::string_view describe(InverseDynamicsFault fault) {
  switch (fault) {
    case InverseDynamicsFault::none: return "none";
    case InverseDynamicsFault::jacobian_undefined: return "a bar does not reach its rail or is horizontal";
    case InverseDynamicsFault::singular:
      return "the pose is at a direct singularity: no forces hold the platform there";
  }
  return "unknown fault";
}

namespace {

/// The weights of the d-th derivative (d = 1 or 2) at t[k] of the polynomial through samples
/// first .. first + size - 1 (size <= 4): the derivatives of the Lagrange basis polynomials
/// L_j(x) = prod_(i != j) (x - x_i) / (x_j - x_i), times measured from t[k].
DerivativeStencil lagrange_stencil(std::span<const double> t, int k, int first, int size, int d) {
  DerivativeStencil s;
  s.first = first;
  s.size = size;
  double x[4];
  for (int j = 0; j < size; ++j) x[j] = t[first + j] - t[k];
  for (int j = 0; j < size; ++j) {
    double denominator = 1.0;
    for (int i = 0; i < size; ++i)
      if (i != j) denominator *= x[j] - x[i];
    // The d-th derivative at 0 of prod_(i != j) (x - x_i): sums over d factors left out.
    double numerator = 0.0;
    for (int a = 0; a < size; ++a) {
      if (a == j) continue;
      if (d == 1) {
        double p = 1.0;
        for (int i = 0; i < size; ++i)
          if (i != j && i != a) p *= -x[i];
        numerator += p;
        continue;
      }
      for (int b = 0; b < size; ++b) {
        if (b == j || b == a) continue;
        double p = 1.0;
        for (int i = 0; i < size; ++i)
          if (i != j && i != a && i != b) p *= -x[i];
        numerator += p;  // the ordered pairs (a, b) count each pair twice, as d^2/dx^2 does
      }
    }
    s.w[j] = numerator / denominator;
  }
  return s;
}

}  // namespace

DerivativeStencil first_derivative_stencil(std::span<const double> t, int k) {
  const int n = static_cast<int>(t.size());
  return lagrange_stencil(t, k, std::clamp(k - 1, 0, n - 3), 3, 1);
}

DerivativeStencil second_derivative_stencil(std::span<const double> t, int k) {
  const int n = static_cast<int>(t.size());
  if (n < 4) return lagrange_stencil(t, k, 0, n, 2);
  return lagrange_stencil(t, k, std::clamp(k - 1, 0, n - 4), 4, 2);
}

namespace {

/// The vector w of the skew-symmetric part of m: m ~ [w]x.
Vector3 vee_of_skew_part(const Matrix3& m) {
  return 0.5 * Vector3(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

/// sum_j w_j f(first + j), evaluated (an Eigen expression of the temporaries f returns would
/// outlive them).
template <class F>
auto apply(const DerivativeStencil& s, F&& f) -> decltype(f(0)) {
  decltype(f(0)) sum = s.w[0] * f(s.first);
  for (int j = 1; j < s.size; ++j) sum += s.w[j] * f(s.first + j);
  return sum;
}

}  // namespace

void differentiate_trajectory(std::span<const double> t, std::span<const Pose> q, std::span<Matrix3> R_WP,
                              const TrajectoryMotion& out) {
  const int n = static_cast<int>(t.size());
  for (int k = 0; k < n; ++k) R_WP[k] = platform_rotation(q[k]);
  const auto position = [&](int j) { return Vector3(q[j].head<3>()); };
  const auto rotation = [&](int j) { return Matrix3(R_WP[j]); };
  for (int k = 0; k < n; ++k) {
    const DerivativeStencil d1 = first_derivative_stencil(t, k), d2 = second_derivative_stencil(t, k);
    const Matrix3 R_T = R_WP[k].transpose();
    out.twist[k] << apply(d1, position), vee_of_skew_part(apply(d1, rotation) * R_T);
    out.acceleration[k] << apply(d2, position), vee_of_skew_part(apply(d2, rotation) * R_T);
  }
}

namespace {

/// actuator_loads, with `carried` (may be null) added to the wrench the actuators supply.
std::optional<ActuatorLoads> loads_for(const Robot& robot, const Vector3& p_WC, const Matrix3& R_WP,
                                       const Vector6& twist, const Vector6& acceleration, const Vector6* carried,
                                       InverseDynamicsFault* fault) {
  const auto fail = [fault](InverseDynamicsFault f) {
    if (fault != nullptr) *fault = f;
    return std::nullopt;
  };
  const std::optional<MechanismInstant> at = mechanism_instant(robot, p_WC, R_WP, twist);
  if (!at) return fail(InverseDynamicsFault::jacobian_undefined);
  // The platform alone with its centre of mass at C: the thesis' Newton-Euler in closed form
  // (eqs. 8.34-8.35), so that its figures stay what they were; with leg or payload masses or
  // the centre of mass off C, the whole mechanism.
  Vector6 sigma = uses_mechanism_dynamics(robot)
                      ? motion_forces(robot, *at, acceleration).total()
                      : wrench_for_acceleration(robot, at->R_WP, twist.tail<3>(), acceleration);
  if (carried != nullptr) sigma += *carried;
  std::optional<Vector6> tau = actuator_forces_for_wrench(robot, at->ik, at->jinv, sigma);
  if (!tau) return fail(InverseDynamicsFault::singular);
  // Jinv^T (tau + f) supplies the motion, so the actuators give tau = (that) - f.
  if (robot.has_rail_friction()) *tau -= rail_friction(robot, at->slider_velocity);
  if (fault != nullptr) *fault = InverseDynamicsFault::none;
  return ActuatorLoads{*tau, -at->slider_velocity, -slider_accelerations(robot, *at, acceleration)};
}

}  // namespace

std::optional<ActuatorLoads> actuator_loads(const Robot& robot, const Pose& q, const Vector6& twist,
                                            const Vector6& acceleration, InverseDynamicsFault* fault) {
  return loads_for(robot, q.position(), platform_rotation(q), twist, acceleration, nullptr, fault);
}

std::optional<ActuatorLoads> actuator_loads(const Robot& robot, const Vector3& p_WC, const Matrix3& R_WP,
                                            const Vector6& twist, const Vector6& acceleration,
                                            InverseDynamicsFault* fault) {
  return loads_for(robot, p_WC, R_WP, twist, acceleration, nullptr, fault);
}

std::optional<ActuatorLoads> actuator_loads(const Robot& robot, const Pose& q, const Vector6& twist,
                                            const Vector6& acceleration, const Vector6& carried_wrench,
                                            InverseDynamicsFault* fault) {
  return loads_for(robot, q.position(), platform_rotation(q), twist, acceleration, &carried_wrench, fault);
}

std::optional<ForceBreakdown> actuator_force_breakdown(const Robot& robot, const Pose& q, const Vector6& twist,
                                                       const Vector6& acceleration) {
  const std::optional<MechanismInstant> at = mechanism_instant(robot, q.position(), platform_rotation(q), twist);
  if (!at) return std::nullopt;
  const GeneralisedForces g = motion_forces(robot, *at, acceleration);
  ForceBreakdown b;
  // tau depends linearly on the generalised force: each part's share is its own solve.
  for (const auto& [part, share] :
       {std::pair{&g.platform, &b.platform}, {&g.sliders, &b.sliders}, {&g.bars, &b.bars}, {&g.weight, &b.gravity}}) {
    const std::optional<Vector6> tau = actuator_forces_for_wrench(robot, at->ik, at->jinv, *part);
    if (!tau) return std::nullopt;
    *share = *tau;
  }
  b.friction = -rail_friction(robot, at->slider_velocity);
  return b;
}

}  // namespace hexaglide
