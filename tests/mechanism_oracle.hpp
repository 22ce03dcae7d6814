#pragma once
/// The mechanism's energy and statics computed here from positions alone, for the dynamics'
/// tests: every body placed by inverse kinematics (each slider's joint on its own rail, the
/// platform's centre of mass, the payload), velocities by central differences in time,
/// the kinetic energy about each body's centre of mass (not about C, as the code has it), the
/// potential energy from heights, and the static actuator forces by virtual work with partial
/// velocities by central differences of inverse kinematics in the pose's coordinates. Nothing
/// here calls the dynamics under test.
#include <array>
#include <cmath>
#include <functional>

#include <Eigen/LU>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide::test {

/// Every mass point of the mechanism at one pose (world frame, mm).
struct MechanismPlaces {
  Vector3 centre_of_mass;  ///< the platform's, C + R c'
  Vector3 payload;
  std::array<Vector3, kLegs> slider, joint;  ///< S_i on its rail, B_i on the platform
  SliderHeights z;                           ///< the readings
};

inline MechanismPlaces places(const Robot& robot, const Pose& q) {
  const RobotParameters& p = robot.parameters();
  const Matrix3 R = platform_rotation(q);
  const IkResult ik = inverse_kinematics(robot, q);
  MechanismPlaces m;
  m.centre_of_mass = q.position() + R * p.platform.centre_of_mass.value_or(Vector3::Zero());
  m.payload = q.position() + R * p.payload.position_P;
  m.z = ik.z;
  for (int i = 0; i < kLegs; ++i) {
    m.slider[static_cast<std::size_t>(i)] = robot.leg(i).slider_point_W(ik.z[i]);
    m.joint[static_cast<std::size_t>(i)] = ik.p_WB[static_cast<std::size_t>(i)];
  }
  return m;
}

/// The platform's inertia about C in the platform frame, kg mm^2 (the thin plate's by default:
/// docs/model.md "Rigid-body dynamics of the platform").
inline Matrix3 inertia_about_C(const Robot& robot) {
  const PlatformParameters& pl = robot.parameters().platform;
  if (pl.inertia) return *pl.inertia * 1e6;
  const double b = std::sqrt(3.0) * pl.circumradius, a = pl.mass * b * b / 24.0;
  return Vector3(a, a, 2.0 * a).asDiagonal();
}

/// The potential energy (J) at pose q: g times every mass' height.
inline double potential_energy_at(const Robot& robot, const Pose& q) {
  const RobotParameters& p = robot.parameters();
  const MechanismPlaces m = places(robot, q);
  double height_mass = p.platform.mass * m.centre_of_mass.z() + p.payload.mass * m.payload.z();
  for (int i = 0; i < kLegs; ++i) {
    const LegParameters& d = robot.leg(i).dynamics;
    const std::size_t k = static_cast<std::size_t>(i);
    height_mass += d.slider_mass * m.slider[k].z() + d.bar_mass * 0.5 * (m.slider[k].z() + m.joint[k].z());
  }
  return p.gravity * height_mass * 1e-3;  // m/s^2 kg mm to J
}

/// The kinetic energy (J) at time t of the motion q(t), every velocity by a central difference
/// of step h (s): each point's, and the angular velocity w from R_dot R^T = [w]x; the platform
/// about its centre of mass (I_G = I_C - m (|c'|^2 I - c' c'^T), moved to the world frame);
/// each bar a uniform rod, (m_b / 6) (v_S^2 + v_S . v_B + v_B^2).
inline double kinetic_energy_at(const Robot& robot, const std::function<Pose(double)>& q, double t, double h = 1e-6) {
  const RobotParameters& p = robot.parameters();
  const MechanismPlaces a = places(robot, q(t - h)), b = places(robot, q(t + h));
  const auto rate = [h](const Vector3& x0, const Vector3& x1) { return Vector3((x1 - x0) / (2.0 * h)); };
  const Vector3 c = p.platform.centre_of_mass.value_or(Vector3::Zero());
  const double m = p.platform.mass;
  const Matrix3 I_G = inertia_about_C(robot) - m * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
  const Matrix3 R = platform_rotation(q(t));
  const Matrix3 w_x = (platform_rotation(q(t + h)) - platform_rotation(q(t - h))) / (2.0 * h) * R.transpose();
  const Vector3 w = 0.5 * Vector3(w_x(2, 1) - w_x(1, 2), w_x(0, 2) - w_x(2, 0), w_x(1, 0) - w_x(0, 1));
  double energy = 0.5 * m * rate(a.centre_of_mass, b.centre_of_mass).squaredNorm() +
                  0.5 * w.dot(R * I_G * R.transpose() * w) +
                  0.5 * p.payload.mass * rate(a.payload, b.payload).squaredNorm();
  for (int i = 0; i < kLegs; ++i) {
    const LegParameters& d = robot.leg(i).dynamics;
    const std::size_t k = static_cast<std::size_t>(i);
    const Vector3 v_S = rate(a.slider[k], b.slider[k]), v_B = rate(a.joint[k], b.joint[k]);
    energy += 0.5 * d.slider_mass * v_S.squaredNorm() +
              d.bar_mass / 6.0 * (v_S.squaredNorm() + v_S.dot(v_B) + v_B.squaredNorm());
  }
  return energy * 1e-6;  // kg (mm/s)^2 to J
}

/// The power balance at time t of the motion q(t) under the actuator forces tau (N) there: the
/// actuators' power -tau . z_dot less the friction's f(z_dot) . z_dot (docs/model.md's law, each
/// leg's c_v and F_c, smoothed over 1 mm/s), minus the rate of kinetic plus potential energy
/// (W), every rate by central differences (h for velocities, H for the energy's rate). 0 when
/// tau is what inverse dynamics must give. `scale` receives the size of the terms (W).
inline double power_imbalance(const Robot& robot, const std::function<Pose(double)>& q, double t, const Vector6& tau,
                              double& scale, double h = 1e-6, double H = 1e-4) {
  const auto energy = [&](double s) { return kinetic_energy_at(robot, q, s, h) + potential_energy_at(robot, q(s)); };
  const Vector6 z_dot = (places(robot, q(t + h)).z - places(robot, q(t - h)).z) / (2.0 * h);
  double actuators = 0.0, friction = 0.0;
  for (int i = 0; i < kLegs; ++i) {
    const LegParameters& d = robot.leg(i).dynamics;
    actuators += -tau[i] * z_dot[i] * 1e-3;  // N mm/s to W
    friction +=
        (d.viscous_friction * z_dot[i] * 1e-3 + d.coulomb_friction * std::tanh(z_dot[i] / 1.0)) * z_dot[i] * 1e-3;
  }
  const double rate = (energy(t + H) - energy(t - H)) / (2.0 * H);
  scale = std::abs(actuators) + std::abs(friction) + std::abs(rate);
  return actuators - friction - rate;
}

/// The actuator forces (N, positive pushing the slider down its rail) that hold the robot
/// still at pose q, by virtual work: a displacement dq of the pose moves reading i by
/// dz_i = A_ik dq_k, along which the actuator does -tau_i dz_i, and gravity takes dV; so
/// A^T (-tau) = grad V, with A and grad V by central differences (steps 1e-3 mm and 1e-6 rad).
inline Vector6 static_forces_by_virtual_work(const Robot& robot, const Pose& q) {
  Matrix6 A;
  Vector6 grad;
  for (int k = 0; k < 6; ++k) {
    const double h = k < 3 ? 1e-3 : 1e-6;
    const Pose up(q + h * Vector6::Unit(k)), down(q - h * Vector6::Unit(k));
    A.col(k) = (places(robot, up).z - places(robot, down).z) / (2.0 * h);
    grad[k] = (potential_energy_at(robot, up) - potential_energy_at(robot, down)) / (2.0 * h) * 1e3;  // J to N mm
  }
  return -A.transpose().partialPivLu().solve(grad);
}

}  // namespace hexaglide::test
