#pragma once
/// Inverse dynamics (thesis section 8.2, docs/model.md "Rigid-body dynamics of the platform"): the actuator forces
/// that make the platform follow a sampled pose trajectory, and what sizing the actuators needs.
#include <optional>
#include <span>
#include <string_view>

#include "hexaglide/dynamics/platform_dynamics.hpp"

namespace hexaglide {

/// The weights of a finite-difference derivative at sample k of strictly increasing times t:
/// f^(d)(t_k) ~ sum_j w[j] f(t_(first + j)), j < size. Lagrange stencils on the actual times,
/// so any spacing is allowed.
struct DerivativeStencil {
  int first = 0;
  int size = 0;
  double w[4] = {0.0, 0.0, 0.0, 0.0};
};

/// The first derivative from three samples (at least 3 in t): central (k-1, k, k+1) inside,
/// one-sided (0, 1, 2) and (n-3, n-2, n-1) at the ends. Exact for quadratics, second order.
DerivativeStencil first_derivative_stencil(std::span<const double> t, int k);

/// The second derivative from four samples (at least 4 in t): (k-1, k, k+1, k+2) inside
/// ((n-3 .. n) at k = n-2), one-sided (0..3) and (n-4..n-1) at the ends. Exact for cubics, so
/// second order for any spacing; on uniform times the inside stencil is the central
/// (1, -2, 1) / h^2. With 3 samples: the parabola's (constant) second derivative, first order.
DerivativeStencil second_derivative_stencil(std::span<const double> t, int k);

/// The twist and acceleration of a sampled trajectory (pose.hpp, platform_dynamics.hpp
/// conventions), each array as long as `t`.
struct TrajectoryMotion {
  std::span<Vector6> twist;         ///< (v_WC mm/s, w_W rad/s)
  std::span<Vector6> acceleration;  ///< (a_WC mm/s^2, alpha_W rad/s^2)
};

/// Differentiates poses q at strictly increasing times t (s; at least 3 samples; any spacing),
/// second-order accurate (first_derivative_stencil, second_derivative_stencil): v_WC and a_WC
/// from the positions; w_W and alpha_W from the rotation matrices, not from the angles:
/// R_dot = [w]x R and R_ddot = ([alpha]x + [w]x^2) R (thesis eq. 8.26), so w and alpha are the
/// skew-symmetric parts of R_dot R^T and R_ddot R^T ([w]x^2 is symmetric).
/// Preconditions: q.size() == t.size() == out's sizes >= 3, t strictly increasing. No
/// allocation; `R_WP` is scratch of the same size (the rotation of each pose). (For the
/// motion between samples, e.g. to drive the ball, see differentiate_pose_trajectory in
/// platform_motion.hpp: a spline.)
void differentiate_trajectory(std::span<const double> t, std::span<const Pose> q, std::span<Matrix3> R_WP,
                              const TrajectoryMotion& out);

/// What the actuators do at one instant of a motion.
struct ActuatorLoads {
  Vector6 forces;  ///< tau (N), positive pushes the slider down
  /// lambda_dot = Jinv twist (mm/s, along the rail, positive down: -z_i dot)
  Vector6 slider_velocity;
  Vector6 slider_acceleration;  ///< lambda_ddot (mm/s^2, along the rail, positive down: -z_i ddot)
  /// Mechanical power tau_i lambda_dot_i of each actuator (W): positive when it drives.
  Vector6 power() const { return forces.cwiseProduct(slider_velocity) * kWattsPerNewtonMmPerS; }
};

/// Why the forces of an instant cannot be computed.
enum class InverseDynamicsFault {
  none,
  jacobian_undefined,  ///< a bar does not reach its rail or is horizontal
  singular,            ///< Phi_q is (numerically) singular: no forces hold the platform
};

std::string_view describe(InverseDynamicsFault fault);

/// The actuator forces for the platform at pose q with `twist` and `acceleration`, and the
/// sliders' velocities and accelerations, or the fault. When only the platform has mass, at C:
/// thesis eqs. 8.34-8.39 (wrench_for_acceleration, then Jinv^T tau = sigma); when the sliders,
/// bars or a payload have mass or the platform's centre of mass is off C, sigma is the whole
/// mechanism's (mechanism_dynamics.hpp's motion_forces). Rail friction f is then taken off:
/// tau = Jinv^-T sigma - f. No allocation.
std::optional<ActuatorLoads> actuator_loads(const Robot& robot, const Pose& q, const Vector6& twist,
                                            const Vector6& acceleration, InverseDynamicsFault* fault = nullptr);

/// The same for the platform centre p_WC (mm) and orientation R_WP, for callers that hold the
/// rotation (the feasibility check, a controller): no trigonometry.
std::optional<ActuatorLoads> actuator_loads(const Robot& robot, const Vector3& p_WC, const Matrix3& R_WP,
                                            const Vector6& twist, const Vector6& acceleration,
                                            InverseDynamicsFault* fault = nullptr);

/// The same for a platform that carries something pushing on it (a ball, a tool in contact):
/// `carried_wrench` (N, N mm, about C, world frame) is the wrench the actuators must supply for
/// it, minus what it applies to the platform, so that Jinv^T (tau + f) = sigma + carried_wrench.
std::optional<ActuatorLoads> actuator_loads(const Robot& robot, const Pose& q, const Vector6& twist,
                                            const Vector6& acceleration, const Vector6& carried_wrench,
                                            InverseDynamicsFault* fault = nullptr);

/// What an instant's actuator forces are made of, each a share of tau (N): the platform's and
/// payload's inertia, the sliders', the bars', the rail friction and every body's weight.
struct ForceBreakdown {
  Vector6 platform = Vector6::Zero();
  Vector6 sliders = Vector6::Zero();
  Vector6 bars = Vector6::Zero();
  Vector6 friction = Vector6::Zero();
  Vector6 gravity = Vector6::Zero();
  /// The actuator forces (equal to actuator_loads' to rounding).
  Vector6 total() const { return platform + sliders + bars + friction + gravity; }
};

/// The breakdown of actuator_loads' forces at one instant, or nothing where those are not
/// defined. No allocation.
std::optional<ForceBreakdown> actuator_force_breakdown(const Robot& robot, const Pose& q, const Vector6& twist,
                                                       const Vector6& acceleration);

}  // namespace hexaglide
