#pragma once
/// Rigid-body dynamics of the platform (thesis chapter 8, docs/model.md "Rigid-body dynamics of
/// the platform"): its state, its inertia, the wrench the actuators apply through the bars, and
/// Newton-Euler both ways. Shared by forward dynamics, inverse dynamics and the ball.
///
/// Conventions (every function below keeps to them):
/// - pose q = (x, y, z, rx, ry, rz) as in pose.hpp (mm, rad);
/// - twist (v_WC, w_W): the velocity of the platform centre C (mm/s) and the angular velocity
///   (rad/s), both in the world frame, so that lambda_dot = Jinv * twist (jacobian.hpp);
/// - acceleration (a_WC, alpha_W): their time derivatives in the world frame (mm/s^2, rad/s^2);
/// - wrench sigma = (F_C, M_C): the resultant force (N) and moment about C (N mm) of the six
///   bars on the platform, world frame;
/// - actuator forces tau (N) along -a_i, a_i the rail's upward direction ((0, 0, 1) for the
///   thesis' vertical rails): a positive tau_i pushes slider i down its rail, and the platform
///   is held up by negative forces (tau_i = -m g / 6 at the reference pose).
#include <optional>

#include <Eigen/Geometry>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"
#include "hexaglide/model/units.hpp"

namespace hexaglide {

// Units: kg, mm and s, with the conversions of units.hpp.

/// The platform's motion state: what forward dynamics integrates.
struct PlatformState {
  Vector3 p_WC = Vector3(0.0, 0.0, 400.0);                   ///< position of C, world (mm)
  Vector3 v_WC = Vector3::Zero();                            ///< velocity of C, world (mm/s)
  Eigen::Quaterniond Q_WP = Eigen::Quaterniond::Identity();  ///< unit quaternion: R_WP
  Vector3 w_W = Vector3::Zero();                             ///< angular velocity, world (rad/s)

  /// At rest at pose q.
  static PlatformState at_rest(const Pose& q);
  /// R_WP, from the quaternion (normalised first, so an un-normalised one still gives a rotation).
  Matrix3 R_WP() const;
  /// The pose (roll-pitch-yaw of R_WP, pose.hpp's rpy_from_rotation).
  Pose pose() const;
  /// (v_WC, w_W).
  Vector6 twist() const;
  /// The angular velocity in the platform frame, R_WP^T w_W (rad/s).
  Vector3 w_P() const { return R_WP().transpose() * w_W; }
};

/// The platform's inertia tensor about C in the platform frame (kg mm^2): the robot file's
/// `platform.inertia` (given in kg m^2), or by default the thin equilateral plate of side b and
/// mass m, diag(m b^2/24, m b^2/24, m b^2/12) (docs/model.md corrects the thesis' eq. 8.3).
Matrix3 platform_inertia_P(const Robot& robot);

/// c', the platform's centre of mass in the platform frame (mm): `platform.centre_of_mass`, or C
/// (zero) by default (docs/model.md "The machine as built").
Vector3 platform_centre_of_mass_P(const Robot& robot);

/// True when the platform's centre of mass is off C: its weight then has a moment about C and
/// its translation and rotation are coupled, which the closed-form Newton-Euler below does not
/// take (mechanism_dynamics.hpp does).
bool has_platform_centre_offset(const Robot& robot);

/// Gravity's acceleration g_W = (0, 0, -g) in mm/s^2.
Vector3 gravity_W(const Robot& robot);

/// The wrench sigma = Jinv^T tau of the bars on the platform for actuator forces tau (N), at
/// the pose whose inverse kinematics is `ik`: bar i pushes the platform with
/// tau_i n_i / (a_i^T n_i) at its joint B_i (docs/model.md; the thesis' eq. 8.4 multiplies by
/// a_i^T n_i, which contradicts its own eq. 8.38). Nothing where Jinv is undefined (a bar
/// does not reach its rail or is horizontal). No allocation.
std::optional<Vector6> actuator_wrench(const Robot& robot, const IkResult& ik, const Vector6& tau);

/// The same with Jinv already computed (jacobian.hpp's inverse_jacobian).
inline Vector6 actuator_wrench(const Matrix6& jinv, const Vector6& tau) { return jinv.transpose() * tau; }

/// The actuator forces tau (N) whose wrench is sigma, i.e. the solution of Jinv^T tau = sigma
/// (docs/model.md "Rigid-body dynamics of the platform"), at the pose of `ik`. Nothing where Jinv is undefined or
/// Phi_q is singular (reciprocal condition below kDirectSingularityReciprocalCondition). No
/// allocation.
std::optional<Vector6> actuator_forces_for_wrench(const Robot& robot, const IkResult& ik, const Vector6& sigma);

/// The same with Jinv of the pose of `ik` already computed (inverse_jacobian(robot, ik)).
std::optional<Vector6> actuator_forces_for_wrench(const Robot& robot, const IkResult& ik, const Matrix6& jinv,
                                                  const Vector6& sigma);

/// Newton-Euler forward (thesis eqs. 8.7, 8.8 as corrected by docs/model.md): the acceleration
/// (a_WC, alpha_W) (mm/s^2, rad/s^2) of the platform with orientation R_WP and angular velocity
/// w_W (rad/s) under the wrench sigma (N, N mm) and gravity:
///   m a = F_C + m g,   I w_P_dot = M_P - w_P x (I w_P),   alpha_W = R_WP w_P_dot,
/// with w_P = R_WP^T w_W, M_P = R_WP^T M_C, I = platform_inertia_P (the plate's diagonal divided
/// out, a full tensor solved by Cholesky). Precondition: the centre of mass at C
/// (!has_platform_centre_offset).
Vector6 platform_acceleration(const Robot& robot, const Matrix3& R_WP, const Vector3& w_W, const Vector6& sigma);

/// Newton-Euler inverse (thesis eqs. 8.34, 8.35): the wrench sigma (N, N mm) the bars must apply
/// for the platform to have acceleration (a_WC, alpha_W) at orientation R_WP and angular
/// velocity w_W: F_C = m (a - g), M_C = I_W alpha_W + w_W x (I_W w_W), I_W = R I R^T.
/// The inverse of platform_acceleration. Precondition: the centre of mass at C.
Vector6 wrench_for_acceleration(const Robot& robot, const Matrix3& R_WP, const Vector3& w_W,
                                const Vector6& acceleration);

/// Kinetic energy of the platform (J): 1/2 m v_C^2 + m v_C . (w x r) + 1/2 w_P . I w_P with
/// r = R_WP c' and I about C.
double kinetic_energy(const Robot& robot, const PlatformState& s);

/// Potential energy m g z_G of the platform above the floor (J), z_G the height of C + R_WP c'.
double potential_energy(const Robot& robot, const PlatformState& s);

/// Angular momentum about C, R_WP I w_P + m r x v_C (r = R_WP c'), world frame (kg mm^2/s).
Vector3 angular_momentum_W(const Robot& robot, const PlatformState& s);

/// The forces (N) that hold the platform alone still at pose q against gravity: Jinv^T tau =
/// (-m g, -r x m g) (N, N mm; r = R c', zero by default). -m g / 6 each at the reference pose.
/// Nothing where they are undefined (actuator_forces_for_wrench).
std::optional<Vector6> holding_forces(const Robot& robot, const Pose& q);

}  // namespace hexaglide
