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

/// Leg i's platform joint offset r = B_i - C, its acceleration a_B and the slider's z_ddot.
struct LegAcceleration {
  Vector3 r;
  Vector3 a_B;
  double z_ddot;
};

inline LegAcceleration leg_acceleration(const Robot& robot, const MechanismInstant& at, const Vector6& acceleration,
                                        int i) {
  const Vector3 v_C = at.twist.head<3>(), w = at.twist.tail<3>();
  const Vector3& B = at.ik.p_WB[static_cast<std::size_t>(i)];
  LegAcceleration leg;
  leg.r = B - at.ik.p_WC;
  const Vector3 w_x_r = w.cross(leg.r);
  leg.a_B = acceleration.head<3>() + acceleration.tail<3>().cross(leg.r) + w.cross(w_x_r);
  const Vector3 d = B - slider_point_W(robot, at.ik, i);
  // |d|^2 = l^2 differentiated twice: d . (a_B - a_S) + |v_B - v_S|^2 = 0, a_S = z_ddot e_z.
  const Vector3 relative = v_C + w_x_r - Vector3(0.0, 0.0, at.slider_velocity[i]);
  leg.z_ddot = (d.dot(leg.a_B) + relative.squaredNorm()) / d.z();
  return leg;
}

/// The payload's offset R_WP p' from C (world frame, mm).
Vector3 payload_offset(const Robot& robot, const Matrix3& R_WP) { return R_WP * robot.parameters().payload.position_P; }

/// M nu_dot + h and W in kg mm/s^2 (and kg mm^2/s^2), the units the sums are done in.
GeneralisedForces motion_forces_kg_mm(const Robot& robot, const MechanismInstant& at, const Vector6& acceleration) {
  const RobotParameters& p = robot.parameters();
  const Vector3 g = gravity_W(robot);
  const Vector3 w = at.twist.tail<3>();
  GeneralisedForces q;
  // The platform: m a and I_W alpha + w x I_W w (platform_dynamics.hpp's Newton-Euler).
  const Vector3 I = platform_inertia_P(robot);
  const Vector3 w_P = at.R_WP.transpose() * w;
  const Vector3 alpha_P = at.R_WP.transpose() * acceleration.tail<3>();
  q.platform << p.platform.mass * acceleration.head<3>(),
      at.R_WP * (I.cwiseProduct(alpha_P) + w_P.cross(I.cwiseProduct(w_P)));
  q.weight.head<3>() = -p.platform.mass * g;
  if (p.payload.mass != 0.0) {
    const Vector3 r = payload_offset(robot, at.R_WP);
    q.platform += p.payload.mass * point_transpose_times(r, point_acceleration(at.twist, acceleration, r));
    q.weight -= p.payload.mass * point_transpose_times(r, g);
  }
  const double m_s = p.legs.slider_mass, m_b = p.legs.bar_mass;
  if (m_s == 0.0 && m_b == 0.0) return q;
  for (int i = 0; i < kLegs; ++i) {
    const LegAcceleration leg = leg_acceleration(robot, at, acceleration, i);
    // j_i = d z_dot_i / d nu, the row of -Jinv; b_i = d v_B,z / d nu.
    const Vector6 j = -at.jinv.row(i).transpose();
    Vector6 b;
    b << 0.0, 0.0, 1.0, leg.r.y(), -leg.r.x(), 0.0;
    q.sliders += m_s * leg.z_ddot * j;
    // The rod: (m_b / 6) [(2 a_S + a_B) . dv_S + (a_S + 2 a_B) . dv_B], with a_S = z_ddot e_z.
    const Vector3 a_S(0.0, 0.0, leg.z_ddot);
    q.bars += (m_b / 6.0) * ((2.0 * leg.z_ddot + leg.a_B.z()) * j + point_transpose_times(leg.r, a_S + 2.0 * leg.a_B));
    // Gravity on the slider and on the rod's centre (v_G = (v_S + v_B) / 2).
    q.weight -= g.z() * (m_s * j + (m_b / 2.0) * (j + b));
  }
  return q;
}

}  // namespace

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
  for (int i = 0; i < kLegs; ++i) z_ddot[i] = leg_acceleration(robot, at, acceleration, i).z_ddot;
  return z_ddot;
}

GeneralisedForces motion_forces(const Robot& robot, const MechanismInstant& at, const Vector6& acceleration) {
  GeneralisedForces q = motion_forces_kg_mm(robot, at, acceleration);
  for (Vector6* part : {&q.platform, &q.sliders, &q.bars, &q.weight}) *part /= kKgMmPerS2PerNewton;
  return q;
}

Matrix6 mass_matrix(const Robot& robot, const MechanismInstant& at) {
  const RobotParameters& p = robot.parameters();
  Matrix6 m = Matrix6::Zero();
  const Vector3 I = platform_inertia_P(robot);
  m.topLeftCorner<3, 3>() = p.platform.mass * Matrix3::Identity();
  m.bottomRightCorner<3, 3>() = at.R_WP * I.asDiagonal() * at.R_WP.transpose();
  if (p.payload.mass != 0.0) m += p.payload.mass * point_gram(payload_offset(robot, at.R_WP));
  const double m_s = p.legs.slider_mass, m_b = p.legs.bar_mass;
  if (m_s == 0.0 && m_b == 0.0) return m;
  // With alpha = m_s + m_b/3, beta = m_b/6: alpha j^T j + beta (j^T b + b^T j) is
  // alpha y^T y - (beta^2 / alpha) b^T b with y = j + (beta / alpha) b: one 6x6 product, not two.
  const double alpha = m_s + m_b / 3.0, beta = m_b / 6.0, k = beta / alpha;
  Matrix6 y = -at.jinv;
  Vector3 r_sum = Vector3::Zero();
  Matrix3 r_outer = Matrix3::Zero();
  for (int i = 0; i < kLegs; ++i) {
    const Vector3 r = at.ik.p_WB[static_cast<std::size_t>(i)] - at.ik.p_WC;
    // b_i = e_z^T B_i = (0, 0, 1, r_y, -r_x, 0).
    y(i, 2) += k;
    y(i, 3) += k * r.y();
    y(i, 4) -= k * r.x();
    r_sum += r;
    r_outer.noalias() += r * r.transpose();
  }
  m.noalias() += alpha * (y.transpose() * y);
  // (m_b / 3) sum_i B_i^T B_i, with B_i^T B_i = [[I, -[r]x], [[r]x, |r|^2 I - r r^T]].
  Matrix3 r_sum_x;
  r_sum_x << 0.0, -r_sum.z(), r_sum.y(), r_sum.z(), 0.0, -r_sum.x(), -r_sum.y(), r_sum.x(), 0.0;
  const double gamma = m_b / 3.0;
  m.topLeftCorner<3, 3>().diagonal().array() += gamma * kLegs;
  m.topRightCorner<3, 3>() -= gamma * r_sum_x;
  m.bottomLeftCorner<3, 3>() += gamma * r_sum_x;
  m.bottomRightCorner<3, 3>() += gamma * (r_outer.trace() * Matrix3::Identity() - r_outer);
  // - (beta^2 / alpha) sum_i b_i^T b_i, nonzero in rows and columns 2, 3, 4 only.
  Matrix3 bz;
  bz << kLegs, r_sum.y(), -r_sum.x(), r_sum.y(), r_outer(1, 1), -r_outer(0, 1), -r_sum.x(), -r_outer(0, 1),
      r_outer(0, 0);
  m.block<3, 3>(2, 2) -= (beta * k) * bz;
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
  const Vector3 v_C = at.twist.head<3>(), w = at.twist.tail<3>();
  const Vector3 w_P = at.R_WP.transpose() * w;
  double t = 0.5 * (p.platform.mass * v_C.squaredNorm() + w_P.dot(platform_inertia_P(robot).cwiseProduct(w_P)));
  const Vector3 r_p = payload_offset(robot, at.R_WP);
  t += 0.5 * p.payload.mass * (v_C + w.cross(r_p)).squaredNorm();
  for (int i = 0; i < kLegs; ++i) {
    const LegParameters& leg = robot.leg(i).dynamics;
    const double l = robot.bar_length(i);
    const Vector3 B = at.ik.p_WB[static_cast<std::size_t>(i)], S = slider_point_W(robot, at.ik, i);
    const Vector3 v_B = v_C + w.cross(B - at.ik.p_WC), v_S(0.0, 0.0, at.slider_velocity[i]);
    const Vector3 u = (B - S) / l;
    const Vector3 w_bar = u.cross(v_B - v_S) / l;
    t += 0.5 * leg.slider_mass * v_S.squaredNorm();
    t += 0.5 * leg.bar_mass * (0.25 * (v_S + v_B).squaredNorm() + l * l / 12.0 * w_bar.squaredNorm());
  }
  return t * kJoulesPerKgMm2PerS2;
}

double mechanism_potential_energy(const Robot& robot, const MechanismInstant& at) {
  const RobotParameters& p = robot.parameters();
  const double g = p.gravity * kMmPerM;
  double height_mass = p.platform.mass * at.ik.p_WC.z();
  height_mass += p.payload.mass * (at.ik.p_WC + payload_offset(robot, at.R_WP)).z();
  for (int i = 0; i < kLegs; ++i) {
    const LegParameters& leg = robot.leg(i).dynamics;
    height_mass += leg.slider_mass * at.ik.z[i];
    height_mass += leg.bar_mass * 0.5 * (at.ik.z[i] + at.ik.p_WB[static_cast<std::size_t>(i)].z());
  }
  return g * height_mass * kJoulesPerKgMm2PerS2;
}

}  // namespace hexaglide
