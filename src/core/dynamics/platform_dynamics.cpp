#include "hexaglide/dynamics/platform_dynamics.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "dynamics/actuator_wrench_solver.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "kinematics/lu_bounds.hpp"

namespace hexaglide {

PlatformState PlatformState::at_rest(const Pose& q) {
  PlatformState s;
  s.p_WC = q.position();
  s.Q_WP = Eigen::Quaterniond(platform_rotation(q));
  return s;
}

Matrix3 PlatformState::R_WP() const { return Q_WP.normalized().toRotationMatrix(); }

Pose PlatformState::pose() const {
  // + 0: the angles of a level platform are +0, not atan2's -0 (which prints as "-0").
  return Pose(pose_from(p_WC, R_WP()) + Vector6::Zero());
}

Vector6 PlatformState::twist() const {
  Vector6 t;
  t << v_WC, w_W;
  return t;
}

Matrix3 platform_inertia_P(const Robot& robot) {
  const PlatformParameters& pl = robot.parameters().platform;
  if (pl.inertia) return *pl.inertia * (kMmPerM * kMmPerM);  // kg m^2 to kg mm^2
  const double b = robot.platform_side();
  const double in_plane = pl.mass * b * b / 24.0;
  return Vector3(in_plane, in_plane, 2.0 * in_plane).asDiagonal();
}

Vector3 platform_centre_of_mass_P(const Robot& robot) {
  return robot.parameters().platform.centre_of_mass.value_or(Vector3::Zero());
}

bool has_platform_centre_offset(const Robot& robot) { return platform_centre_of_mass_P(robot) != Vector3::Zero(); }

Vector3 gravity_W(const Robot& robot) { return Vector3(0.0, 0.0, -robot.parameters().gravity * kMmPerM); }

std::optional<Vector6> actuator_wrench(const Robot& robot, const IkResult& ik, const Vector6& tau) {
  const std::optional<Matrix6> jinv = inverse_jacobian(robot, ik);
  if (!jinv) return std::nullopt;
  return actuator_wrench(*jinv, tau);
}

std::optional<Vector6> actuator_forces_for_wrench(const Robot& robot, const IkResult& ik, const Vector6& sigma) {
  const std::optional<Matrix6> jinv = inverse_jacobian(robot, ik);
  if (!jinv) return std::nullopt;
  return actuator_forces_for_wrench(robot, ik, *jinv, sigma);
}

std::optional<Vector6> actuator_forces_for_wrench(const Robot& robot, const IkResult& ik, const Matrix6& jinv,
                                                  const Vector6& sigma) {
  detail::ActuatorWrenchSolver solver;
  if (!solver.factor(robot, ik, jinv)) return std::nullopt;
  return Vector6(solver.forces<1>(sigma));
}

namespace detail {

bool ActuatorWrenchSolver::factor(const Robot& robot, const IkResult& ik, const Matrix6& jinv) {
  s2_ = robot.joint_radius();
  for (int i = 0; i < kLegs; ++i) a_n_[i] = std::sqrt(std::max(ik.radicand[i], 0.0)) / robot.bar_length(i);
  Matrix6 phi_s = a_n_.asDiagonal() * jinv;
  phi_s.rightCols<3>() /= s2_;
  lu_.compute(phi_s);
  return !lu_says_direct_singularity(phi_s, lu_);
}

}  // namespace detail

Vector6 platform_acceleration(const Robot& robot, const Matrix3& R_WP, const Vector3& w_W, const Vector6& sigma) {
  const double m = robot.parameters().platform.mass;
  const Matrix3 I = platform_inertia_P(robot);
  // Forces in N, moments in N mm; in kg and mm they are kKgMmPerS2PerNewton times larger.
  const Vector3 F = sigma.head<3>() * kKgMmPerS2PerNewton;
  const Vector3 M_P = R_WP.transpose() * sigma.tail<3>() * kKgMmPerS2PerNewton;
  const Vector3 w_P = R_WP.transpose() * w_W;
  // Euler's equation (thesis eq. 8.8 with its sign corrected): the plate's principal moments
  // divided out as they always were, a given tensor solved.
  const Vector3 rhs = M_P - w_P.cross(I * w_P);
  const Vector3 w_dot_P =
      robot.parameters().platform.inertia ? Vector3(I.llt().solve(rhs)) : Vector3(rhs.cwiseQuotient(I.diagonal()));
  Vector6 a;
  a << F / m + gravity_W(robot), R_WP * w_dot_P;
  return a;
}

Vector6 wrench_for_acceleration(const Robot& robot, const Matrix3& R_WP, const Vector3& w_W,
                                const Vector6& acceleration) {
  const double m = robot.parameters().platform.mass;
  const Matrix3 I = platform_inertia_P(robot);
  const Vector3 w_P = R_WP.transpose() * w_W;
  const Vector3 alpha_P = R_WP.transpose() * acceleration.tail<3>();
  // In the platform frame I_W alpha + w x I_W w is R (I alpha_P + w_P x I w_P).
  const Vector3 M_P = I * alpha_P + w_P.cross(I * w_P);
  Vector6 sigma;
  sigma << m * (acceleration.head<3>() - gravity_W(robot)), R_WP * M_P;
  return sigma / kKgMmPerS2PerNewton;
}

double kinetic_energy(const Robot& robot, const PlatformState& s) {
  const double m = robot.parameters().platform.mass;
  const Vector3 w_P = s.w_P();
  const Vector3 r = s.R_WP() * platform_centre_of_mass_P(robot);
  const double t = m * s.v_WC.squaredNorm() + w_P.dot(platform_inertia_P(robot) * w_P);
  return (0.5 * t + m * s.v_WC.dot(s.w_W.cross(r))) * kJoulesPerKgMm2PerS2;
}

double potential_energy(const Robot& robot, const PlatformState& s) {
  const Vector3 p_WG = s.p_WC + s.R_WP() * platform_centre_of_mass_P(robot);
  return -robot.parameters().platform.mass * gravity_W(robot).dot(p_WG) * kJoulesPerKgMm2PerS2;
}

Vector3 angular_momentum_W(const Robot& robot, const PlatformState& s) {
  const Matrix3 R = s.R_WP();
  const Vector3 r = R * platform_centre_of_mass_P(robot);
  return R * (platform_inertia_P(robot) * (R.transpose() * s.w_W)) + robot.parameters().platform.mass * r.cross(s.v_WC);
}

std::optional<Vector6> holding_forces(const Robot& robot, const Pose& q) {
  // Minus the weight m g at C + r, reduced to C (wrench_for_acceleration's at rest when r = 0).
  const Matrix3 R = platform_rotation(q);
  const Vector3 up = -robot.parameters().platform.mass * gravity_W(robot) / kKgMmPerS2PerNewton;
  Vector6 sigma;
  sigma << up, (R * platform_centre_of_mass_P(robot)).cross(up);
  return actuator_forces_for_wrench(robot, inverse_kinematics(robot, q), sigma);
}

}  // namespace hexaglide
