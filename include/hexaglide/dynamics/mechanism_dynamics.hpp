#pragma once
/// The dynamics of the whole mechanism (docs/model.md "Dynamics with slider and bar masses, and
/// rail friction", "The machine as built"): the platform (its centre of mass c' anywhere, its
/// inertia tensor about C a full one) and its payload, six sliders (point masses m_s,i on their
/// rails, each along its own direction a_i), six bars (uniform thin rods of mass m_b,i) and
/// rail friction, each leg with its own masses and friction, written in the platform's twist
/// nu = (v_WC, w_W) by virtual power:
///
///   M(q) nu_dot + h(q, nu) + W(q) = Jinv^T (tau + f(z_dot)),
///
/// with M the mass matrix, h the velocity-product terms, W minus gravity's generalised force,
/// f the rail friction along -a_i (down the rail) and tau the actuator forces along -a_i
/// (platform_dynamics.hpp's conventions). Every velocity of the mechanism is linear in nu: the
/// slider's travel rate z_dot = -Jinv nu (its reading's rate; the slider moves at z_dot a_i),
/// v_B = v_WC + w_W x (B_i - C) for the bars' platform ends, so a body's share of M and of the
/// forces comes from these maps. With m_s = m_b = payload = 0 and c' = C the model is the
/// platform's Newton-Euler of platform_dynamics.hpp, which the dynamics then use unchanged.
#include <optional>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide {

/// What the mechanism's dynamics need at one instant, computed once from the pose and twist.
struct MechanismInstant {
  Matrix3 R_WP;
  IkResult ik;
  Matrix6 jinv;             ///< inverse_jacobian at the pose
  Vector6 twist;            ///< (v_WC mm/s, w_W rad/s)
  Vector6 slider_velocity;  ///< z_dot_i (mm/s, up the rail positive) = -Jinv twist
};

/// The instant at the platform pose (p_WC, R_WP) with `twist`, or nothing where Jinv is
/// undefined (a bar does not reach its rail or is horizontal). No allocation.
std::optional<MechanismInstant> mechanism_instant(const Robot& robot, const Vector3& p_WC, const Matrix3& R_WP,
                                                  const Vector6& twist);

/// Generalised forces, dual to the twist (N on v_WC, N mm on w_W), of each kind of body: what
/// the actuators and friction must supply through Jinv^T for the mechanism to move as it does.
struct GeneralisedForces {
  Vector6 platform = Vector6::Zero();  ///< the platform's and the payload's inertia (no gravity)
  Vector6 sliders = Vector6::Zero();   ///< the sliders' inertia
  Vector6 bars = Vector6::Zero();      ///< the bars' inertia
  Vector6 weight = Vector6::Zero();    ///< W: minus gravity's generalised force on every body
  Vector6 total() const { return platform + sliders + bars + weight; }
};

/// True when the dynamics need the whole mechanism's mass matrix: a slider, a bar or a payload
/// has mass, or the platform's centre of mass is off C. Otherwise the platform's closed-form
/// Newton-Euler (platform_dynamics.hpp) is the whole model.
bool uses_mechanism_dynamics(const Robot& robot);

/// M(q) nu_dot + h(q, nu) and W(q), body by body, for the acceleration (a_WC mm/s^2, alpha_W
/// rad/s^2). The platform: m a_G and I_W alpha + w x I_W w + m r x a_C about C (r = R c', a_G =
/// a_C + alpha x r + w x (w x r)), its weight at C + r. Each slider's travel acceleration along
/// its rail is z_ddot = (d . a_B + |v_B - v_S|^2) / (d . a_i) (d = B_i - S_i, v_S = z_dot a_i:
/// the bar-length constraint differentiated twice); a thin rod whose ends move with v_S, v_B
/// and accelerate with a_S = z_ddot a_i, a_B takes (m_b / 6) [(2 a_S + a_B) . dv_S + (a_S +
/// 2 a_B) . dv_B] (its mass along a line: no inertia about its own axis); gravity does work on
/// a slider by a_i,z per unit of travel. No allocation.
GeneralisedForces motion_forces(const Robot& robot, const MechanismInstant& at, const Vector6& acceleration);

/// The sliders' travel accelerations z_ddot_i along their rails (mm/s^2, up the rail positive;
/// the second derivative of each reading) for the platform's acceleration.
Vector6 slider_accelerations(const Robot& robot, const MechanismInstant& at, const Vector6& acceleration);

/// The mass matrix M(q) (kg on translation, kg mm across, kg mm^2 on rotation): the Hessian of
/// the kinetic energy in the twist. Symmetric, positive definite. With j_i the row i of -Jinv,
/// P_i = [I, -[B_i - C]x] the map of the twist to v_B and b_i = a_i^T P_i:
///   M = [[m I, -m [r]x], [m [r]x, I_W]] + m_p P^T P + sum_i (m_s,i + m_b,i/3) j_i^T j_i
///       + (m_b,i/6) (j_i^T b_i + b_i^T j_i) + (m_b,i/3) P_i^T P_i,
/// the platform's about C (r = R c', I_W = R I R^T about C), the payload's P at its point, the
/// bar's share from its kinetic energy (m_b/6) (v_S^2 + v_S . v_B + v_B^2). No allocation.
Matrix6 mass_matrix(const Robot& robot, const MechanismInstant& at);

/// Below this slider speed (mm/s) Coulomb friction F_c sign(z_dot) is smoothed into
/// F_c tanh(z_dot / kCoulombSmoothingSpeed) (docs/model.md): the same law in forward and inverse
/// dynamics, within 1e-8 F_c of the exact one above 10 mm/s, and 0 at rest, so that the
/// actuators alone carry the static load.
inline constexpr double kCoulombSmoothingSpeed = 1.0;

/// Rail friction f_i (N) on each slider along -a_i (down its rail), c_v,i z_dot_i + F_c,i
/// tanh(z_dot_i / v_s) for travel rates z_dot (mm/s, up the rail positive), each leg's own
/// c_v and F_c: it opposes the slider's motion.
Vector6 rail_friction(const Robot& robot, const Vector6& slider_velocity);

/// The derivative of each slider's rail_friction with respect to its velocity (N per mm/s):
/// c_v + F_c / v_s sech^2(z_dot / v_s), for the retiming's bounds (retime.hpp).
Vector6 rail_friction_slope(const Robot& robot, const Vector6& slider_velocity);

/// Forward dynamics of the mechanism: the acceleration (a_WC, alpha_W) under actuator forces
/// tau (N), solving M nu_dot = Jinv^T (tau + f) - h - W by Cholesky. No allocation.
Vector6 mechanism_acceleration(const Robot& robot, const MechanismInstant& at, const Vector6& tau);

/// Kinetic energy (J) of every body, each computed on its own: the platform (about C with its
/// centre of mass at C + r), the payload, 1/2 m_s |z_dot a_i|^2 per slider, and per bar
/// 1/2 m_b |v_G|^2 + 1/2 (m_b l_i^2 / 12) |w_b|^2 with its centre's velocity v_G and angular
/// velocity w_b = u x (v_B - v_S) / l_i. (An independent route to M: its Hessian in the twist
/// is mass_matrix.)
double mechanism_kinetic_energy(const Robot& robot, const MechanismInstant& at);

/// Potential energy (J) above the floor of the platform (at its centre of mass), payload,
/// sliders (at their true heights S_i,z, not their readings) and bars.
double mechanism_potential_energy(const Robot& robot, const MechanismInstant& at);

}  // namespace hexaglide
