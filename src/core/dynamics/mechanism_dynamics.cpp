#include "hexaglide/dynamics/mechanism_dynamics.hpp"

#include <cmath>

#include <Eigen/Cholesky>

#include "hexaglide/dynamics/platform_dynamics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/model/units.hpp"

namespace hexaglide {
namespace {

/// P^T x for the map P = [I, -[r]x] of a twist to the velocity of the point C + r: (x, r x x).
Vector6 point_transpose_times(const Vector3& r, const Vector3& x) {
  Vector6 out;
  out << x, r.cross(x);
  return out;
}

/// P^T P for P = [I, -[r]x]: [[I, -[r]x], [[r]x, |r|^2 I - r r^T]].
Matrix6 point_gram(const Vector3& r) {
  Matrix3 r_x;
  r_x << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  Matrix6 m;
  m << Matrix3::Identity(), -r_x, r_x, r.squaredNorm() * Matrix3::Identity() - r * r.transpose();
  return m;
}

/// The acceleration of the point C + r: a_WC + alpha x r + w x (w x r).
Vector3 point_acceleration(const Vector6& twist, const Vector6& acceleration, const Vector3& r) {
  const Vector3 w = twist.tail<3>();
  return acceleration.head<3>() + acceleration.tail<3>().cross(r) + w.cross(w.cross(r));
}

/// Leg i's platform joint offset r = B_i - C, its acceleration a_B and the slider's travel
/// acceleration u_ddot along the rail.
struct LegAcceleration {
  Vector3 r;
  Vector3 a_B;
  double u_ddot;
};

inline LegAcceleration leg_acceleration(const Robot& robot, const MechanismInstant& at, const Vector6& acceleration,
                                        int i) {
  const Vector3 v_C = at.twist.head<3>(), w = at.twist.tail<3>();
  const Vector3& B = at.ik.p_WB[static_cast<std::size_t>(i)];
  const Vector3& a = robot.leg(i).rail_direction_W;
  LegAcceleration leg;
  leg.r = B - at.ik.p_WC;
  const Vector3 w_x_r = w.cross(leg.r);
  leg.a_B = acceleration.head<3>() + acceleration.tail<3>().cross(leg.r) + w.cross(w_x_r);
  const Vector3 d = B - slider_point_W(robot, at.ik, i);
  // |d|^2 = l^2 differentiated twice: d . (a_B - a_S) + |v_B - v_S|^2 = 0 with the slider's
  // v_S = u_dot a and a_S = u_ddot a along its rail (d . a = d_z for a vertical one).
  const Vector3 relative = v_C + w_x_r - at.slider_velocity[i] * a;
  leg.u_ddot = (d.dot(leg.a_B) + relative.squaredNorm()) / d.dot(a);
  return leg;
}

/// True when a slider or a bar has mass.
bool has_leg_mass(const Robot& robot) {
  for (const Leg& leg : robot.legs())
    if (leg.dynamics.slider_mass != 0.0 || leg.dynamics.bar_mass != 0.0) return true;
  return false;
}

/// The payload's offset R_WP p' from C (world frame, mm).
Vector3 payload_offset(const Robot& robot, const Matrix3& R_WP) { return R_WP * robot.parameters().payload.position_P; }

/// The platform's centre of mass' offset r = R_WP c' from C (world frame, mm).
Vector3 centre_offset(const Robot& robot, const Matrix3& R_WP) { return R_WP * platform_centre_of_mass_P(robot); }

/// M nu_dot + h and W in kg mm/s^2 (and kg mm^2/s^2), the units the sums are done in.
GeneralisedForces motion_forces_kg_mm(const Robot& robot, const MechanismInstant& at, const Vector6& acceleration) {
  const RobotParameters& p = robot.parameters();
  const double m = p.platform.mass;
  const Vector3 g = gravity_W(robot);
  const Vector3 w = at.twist.tail<3>();
  GeneralisedForces q;
  // The platform about C with its centre of mass at C + r (docs/model.md "The machine as
  // built"): m a_G and I_W alpha + w x I_W w + m r x a_C, a_G = a_C + alpha x r + w x (w x r);
  // its weight m g at C + r.
  const Matrix3 I = platform_inertia_P(robot);
  const Vector3 w_P = at.R_WP.transpose() * w;
  const Vector3 alpha_P = at.R_WP.transpose() * acceleration.tail<3>();
  const Vector3 r_G = centre_offset(robot, at.R_WP);
  q.platform << m * point_acceleration(at.twist, acceleration, r_G),
      at.R_WP * (I * alpha_P + w_P.cross(I * w_P)) + m * r_G.cross(acceleration.head<3>());
  q.weight = -m * point_transpose_times(r_G, g);
  if (p.payload.mass != 0.0) {
    const Vector3 r = payload_offset(robot, at.R_WP);
    q.platform += p.payload.mass * point_transpose_times(r, point_acceleration(at.twist, acceleration, r));
    q.weight -= p.payload.mass * point_transpose_times(r, g);
  }
  for (int i = 0; i < kLegs; ++i) {
    const LegParameters& legs = robot.leg(i).dynamics;
    const double m_s = legs.slider_mass, m_b = legs.bar_mass;
    if (m_s == 0.0 && m_b == 0.0) continue;
    const Vector3& a = robot.leg(i).rail_direction_W;
    const LegAcceleration leg = leg_acceleration(robot, at, acceleration, i);
    // j_i = d u_dot_i / d nu, the row of -Jinv; v_S = u_dot a and v_B = P_i nu.
    const Vector6 j = -at.jinv.row(i).transpose();
    q.sliders += m_s * leg.u_ddot * j;
    // The rod: (m_b / 6) [(2 a_S + a_B) . dv_S + (a_S + 2 a_B) . dv_B], with a_S = u_ddot a.
    q.bars += (m_b / 6.0) *
              ((2.0 * leg.u_ddot + leg.a_B.dot(a)) * j + point_transpose_times(leg.r, leg.u_ddot * a + 2.0 * leg.a_B));
    // Gravity on the slider (its height rises by a_z per unit of travel) and on the rod's
    // centre (v_G = (v_S + v_B) / 2); g is vertical, so g . dv_B = g_z e_z^T P_i.
    Vector6 b;
    b << 0.0, 0.0, 1.0, leg.r.y(), -leg.r.x(), 0.0;
    q.weight -= g.z() * ((m_s * a.z()) * j + (m_b / 2.0) * (a.z() * j + b));
  }
  return q;
}

}  // namespace

bool uses_mechanism_dynamics(const Robot& robot) {
  return robot.has_leg_or_payload_mass() || has_platform_centre_offset(robot);
}

std::optional<MechanismInstant> mechanism_instant(const Robot& robot, const Vector3& p_WC, const Matrix3& R_WP,
                                                  const Vector6& twist) {
  MechanismInstant at;
  at.R_WP = R_WP;
  at.ik = inverse_kinematics(robot, p_WC, R_WP);
  const std::optional<Matrix6> jinv = inverse_jacobian(robot, at.ik);
  if (!jinv) return std::nullopt;
  at.jinv = *jinv;
  at.twist = twist;
  at.slider_velocity = -(*jinv * twist);
  return at;
}

Vector6 slider_accelerations(const Robot& robot, const MechanismInstant& at, const Vector6& acceleration) {
  Vector6 z_ddot;
  for (int i = 0; i < kLegs; ++i) z_ddot[i] = leg_acceleration(robot, at, acceleration, i).u_ddot;
  return z_ddot;
}

GeneralisedForces motion_forces(const Robot& robot, const MechanismInstant& at, const Vector6& acceleration) {
  GeneralisedForces q = motion_forces_kg_mm(robot, at, acceleration);
  for (Vector6* part : {&q.platform, &q.sliders, &q.bars, &q.weight}) *part /= kKgMmPerS2PerNewton;
  return q;
}

Matrix6 mass_matrix(const Robot& robot, const MechanismInstant& at) {
  const RobotParameters& p = robot.parameters();
  const double mass = p.platform.mass;
  Matrix6 m = Matrix6::Zero();
  // The platform about C: [[m I, -m [r]x], [m [r]x, I_W]] with r = R c' (I_W about C already
  // holds the offset's share).
  const Vector3 r_G = centre_offset(robot, at.R_WP);
  Matrix3 r_G_x;
  r_G_x << 0.0, -r_G.z(), r_G.y(), r_G.z(), 0.0, -r_G.x(), -r_G.y(), r_G.x(), 0.0;
  m.topLeftCorner<3, 3>() = mass * Matrix3::Identity();
  m.topRightCorner<3, 3>() = -mass * r_G_x;
  m.bottomLeftCorner<3, 3>() = mass * r_G_x;
  m.bottomRightCorner<3, 3>() = at.R_WP * platform_inertia_P(robot) * at.R_WP.transpose();
  if (p.payload.mass != 0.0) m += p.payload.mass * point_gram(payload_offset(robot, at.R_WP));
  if (!has_leg_mass(robot)) return m;
  // Leg i with alpha_i = m_s + m_b/3, beta_i = m_b/6, gamma_i = m_b/3 and b_i = a_i^T P_i (the
  // map of the twist to the rail's component of v_B): alpha j^T j + beta (j^T b + b^T j) is
  // alpha y^T y - (beta^2 / alpha) b^T b with y = j + (beta / alpha) b, so the six legs take
  // two 6x6 products, Y^T diag(alpha) Y and Bm^T diag(beta^2 / alpha) Bm.
  Matrix6 y = -at.jinv, b_rows;
  Vector6 alpha, c;
  double gamma_sum = 0.0;
  Vector3 r_sum = Vector3::Zero();
  Matrix3 r_outer = Matrix3::Zero();
  for (int i = 0; i < kLegs; ++i) {
    const LegParameters& legs = robot.leg(i).dynamics;
    const Vector3& a = robot.leg(i).rail_direction_W;
    const Vector3 r = at.ik.p_WB[static_cast<std::size_t>(i)] - at.ik.p_WC;
    const double beta = legs.bar_mass / 6.0, gamma = legs.bar_mass / 3.0;
    alpha[i] = legs.slider_mass + gamma;
    // A massless leg (alpha = 0, so beta = 0) adds nothing.
    const double k = alpha[i] > 0.0 ? beta / alpha[i] : 0.0;
    c[i] = beta * k;
    b_rows.row(i) << a.transpose(), r.cross(a).transpose();
    y.row(i) += k * b_rows.row(i);
    gamma_sum += gamma;
    r_sum += gamma * r;
    r_outer.noalias() += gamma * r * r.transpose();
  }
  m.noalias() += y.transpose() * (alpha.asDiagonal() * y);
  m.noalias() -= b_rows.transpose() * (c.asDiagonal() * b_rows);
  // sum_i gamma_i P_i^T P_i, with P_i^T P_i = [[I, -[r]x], [[r]x, |r|^2 I - r r^T]].
  Matrix3 r_sum_x;
  r_sum_x << 0.0, -r_sum.z(), r_sum.y(), r_sum.z(), 0.0, -r_sum.x(), -r_sum.y(), r_sum.x(), 0.0;
  m.topLeftCorner<3, 3>().diagonal().array() += gamma_sum;
  m.topRightCorner<3, 3>() -= r_sum_x;
  m.bottomLeftCorner<3, 3>() += r_sum_x;
  m.bottomRightCorner<3, 3>() += r_outer.trace() * Matrix3::Identity() - r_outer;
  return m;
}

Vector6 rail_friction(const Robot& robot, const Vector6& slider_velocity) {
  Vector6 f;
  for (int i = 0; i < kLegs; ++i) {
    const LegParameters& legs = robot.leg(i).dynamics;
    const double v = slider_velocity[i];
    // c_v in N s/m on a speed in mm/s.
    f[i] = legs.viscous_friction * v / kMmPerM;
    if (legs.coulomb_friction != 0.0) f[i] += legs.coulomb_friction * std::tanh(v / kCoulombSmoothingSpeed);
  }
  return f;
}

Vector6 rail_friction_slope(const Robot& robot, const Vector6& slider_velocity) {
  Vector6 d;
  for (int i = 0; i < kLegs; ++i) {
    const LegParameters& legs = robot.leg(i).dynamics;
    d[i] = legs.viscous_friction / kMmPerM;
    if (legs.coulomb_friction != 0.0) {
      const double c = std::cosh(slider_velocity[i] / kCoulombSmoothingSpeed);
      d[i] += legs.coulomb_friction / (kCoulombSmoothingSpeed * c * c);
    }
  }
  return d;
}

Vector6 mechanism_acceleration(const Robot& robot, const MechanismInstant& at, const Vector6& tau) {
  const Vector6 applied = at.jinv.transpose() * (tau + rail_friction(robot, at.slider_velocity)) * kKgMmPerS2PerNewton;
  const Vector6 rhs = applied - motion_forces_kg_mm(robot, at, Vector6::Zero()).total();
  return Eigen::LLT<Matrix6>(mass_matrix(robot, at)).solve(rhs);
}

double mechanism_kinetic_energy(const Robot& robot, const MechanismInstant& at) {
  const RobotParameters& p = robot.parameters();
  const double m = p.platform.mass;
  const Vector3 v_C = at.twist.head<3>(), w = at.twist.tail<3>();
  const Vector3 w_P = at.R_WP.transpose() * w;
  // The platform about C: 1/2 m v_C^2 + m v_C . (w x r) + 1/2 w . I_C w, r = R c'.
  double t = 0.5 * (m * v_C.squaredNorm() + w_P.dot(platform_inertia_P(robot) * w_P)) +
             m * v_C.dot(w.cross(centre_offset(robot, at.R_WP)));
  const Vector3 r_p = payload_offset(robot, at.R_WP);
  t += 0.5 * p.payload.mass * (v_C + w.cross(r_p)).squaredNorm();
  for (int i = 0; i < kLegs; ++i) {
    const Leg& leg = robot.leg(i);
    const double l = leg.bar_length;
    const Vector3 B = at.ik.p_WB[static_cast<std::size_t>(i)], S = slider_point_W(robot, at.ik, i);
    const Vector3 v_B = v_C + w.cross(B - at.ik.p_WC), v_S = at.slider_velocity[i] * leg.rail_direction_W;
    const Vector3 u = (B - S) / l;
    const Vector3 w_bar = u.cross(v_B - v_S) / l;
    t += 0.5 * leg.dynamics.slider_mass * v_S.squaredNorm();
    t += 0.5 * leg.dynamics.bar_mass * (0.25 * (v_S + v_B).squaredNorm() + l * l / 12.0 * w_bar.squaredNorm());
  }
  return t * kJoulesPerKgMm2PerS2;
}

double mechanism_potential_energy(const Robot& robot, const MechanismInstant& at) {
  const RobotParameters& p = robot.parameters();
  const double g = p.gravity * kMmPerM;
  double height_mass = p.platform.mass * (at.ik.p_WC + centre_offset(robot, at.R_WP)).z();
  height_mass += p.payload.mass * (at.ik.p_WC + payload_offset(robot, at.R_WP)).z();
  for (int i = 0; i < kLegs; ++i) {
    const LegParameters& leg = robot.leg(i).dynamics;
    // The slider's height, not its reading: they differ by the encoder offset and, on a tilted
    // rail, by the travel's horizontal share.
    const double s_z = slider_point_W(robot, at.ik, i).z();
    height_mass += leg.slider_mass * s_z;
    height_mass += leg.bar_mass * 0.5 * (s_z + at.ik.p_WB[static_cast<std::size_t>(i)].z());
  }
  return g * height_mass * kJoulesPerKgMm2PerS2;
}

}  // namespace hexaglide
