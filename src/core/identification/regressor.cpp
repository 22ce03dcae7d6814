#include "hexaglide/identification/regressor.hpp"

#include <cmath>

#include "dynamics/actuator_wrench_solver.hpp"
#include "hexaglide/dynamics/mechanism_dynamics.hpp"
#include "hexaglide/dynamics/platform_dynamics.hpp"
#include "hexaglide/model/units.hpp"

namespace hexaglide {
namespace {

using WrenchColumns = Eigen::Matrix<double, 6, kDynamicParameters>;

/// The inertia's basis tensors E_k (robot-file order xx, yy, zz, xy, xz, yz), as in
/// dynamic_parameters.cpp.
Matrix3 inertia_basis(int k) {
  static constexpr int rows[6] = {0, 1, 2, 0, 0, 1}, cols[6] = {0, 1, 2, 1, 2, 2};
  Matrix3 e = Matrix3::Zero();
  e(rows[k], cols[k]) = e(cols[k], rows[k]) = 1.0;
  return e;
}

/// Each parameter's generalised force per unit (kg mm/s^2 on v_WC, kg mm^2/s^2 on w_W, per
/// the parameter's unit): the motion forces and weight of mechanism_dynamics.cpp taken apart
/// by parameter (docs/model.md "Identification").
WrenchColumns generalised_columns(const Robot& robot, const MechanismInstant& at, const Vector6& acceleration) {
  WrenchColumns G = WrenchColumns::Zero();
  const Vector3 g = gravity_W(robot);
  const Vector3 a_C = acceleration.head<3>(), alpha = acceleration.tail<3>();
  const Vector3 w = at.twist.tail<3>();
  // The platform about C: m (a_C - g) for the mass; for m c' (r = R m c'), the force
  // alpha x r + w x (w x r) and the moment r x (a_C - g); the inertia's moment R (E alpha_P +
  // w_P x E w_P), E in kg m^2.
  G.col(kPlatformMassIndex).head<3>() = a_C - g;
  for (int k = 0; k < 3; ++k) {
    const Vector3 u = at.R_WP.col(k);
    G.col(kFirstMomentIndex + k) << alpha.cross(u) + w.cross(w.cross(u)), u.cross(a_C - g);
  }
  const Vector3 w_P = at.R_WP.transpose() * w, alpha_P = at.R_WP.transpose() * alpha;
  for (int k = 0; k < 6; ++k) {
    const Matrix3 E = inertia_basis(k);
    G.col(kInertiaIndex + k).tail<3>() = (kMmPerM * kMmPerM) * (at.R_WP * (E * alpha_P + w_P.cross(E * w_P)));
  }
  const Vector6 z_ddot = slider_accelerations(robot, at, acceleration);
  for (int i = 0; i < kLegs; ++i) {
    const Vector3& a = robot.leg(i).rail_direction_W;
    const Vector3 r = at.ik.p_WB[static_cast<std::size_t>(i)] - at.ik.p_WC;
    const Vector3 a_B = a_C + alpha.cross(r) + w.cross(w.cross(r));
    const double u_ddot = z_ddot[i];
    const Vector6 j = -at.jinv.row(i).transpose();
    // The slider: its inertia along the rail and its weight (its height rises by a_z per unit
    // of travel).
    G.col(leg_parameter_index(i, DynamicGroup::slider_mass)) = (u_ddot - g.z() * a.z()) * j;
    // The rod: (1/6) [(2 a_S + a_B) . dv_S + (a_S + 2 a_B) . dv_B] with a_S = u_ddot a, and its
    // weight at its centre, half through the slider, half through the joint B.
    Vector6 pb, b;
    pb << u_ddot * a + 2.0 * a_B, r.cross(u_ddot * a + 2.0 * a_B);
    b << 0.0, 0.0, 1.0, r.y(), -r.x(), 0.0;
    G.col(leg_parameter_index(i, DynamicGroup::bar_mass)) =
        ((2.0 * u_ddot + a_B.dot(a)) * j + pb) / 6.0 - (g.z() / 2.0) * (a.z() * j + b);
  }
  return G;
}

}  // namespace

std::optional<DynamicsRegressor> dynamics_regressor(const Robot& robot, const Vector3& p_WC, const Matrix3& R_WP,
                                                    const Vector6& twist, const Vector6& acceleration) {
  const std::optional<MechanismInstant> at = mechanism_instant(robot, p_WC, R_WP, twist);
  if (!at) return std::nullopt;
  detail::ActuatorWrenchSolver solver;
  if (!solver.factor(robot, at->ik, at->jinv)) return std::nullopt;
  DynamicsRegressor Y =
      solver.forces<kDynamicParameters>(generalised_columns(robot, *at, acceleration) / kKgMmPerS2PerNewton);
  // Rail friction f = c_v z_dot + F_c tanh(z_dot / v_s) acts with the actuators (Jinv^T (tau +
  // f) supplies the motion), so tau takes -f: c_v per N s/m, z_dot in m/s.
  for (int i = 0; i < kLegs; ++i) {
    const double z_dot = at->slider_velocity[i];
    Y(i, leg_parameter_index(i, DynamicGroup::viscous_friction)) -= z_dot / kMmPerM;
    Y(i, leg_parameter_index(i, DynamicGroup::coulomb_friction)) -= std::tanh(z_dot / kCoulombSmoothingSpeed);
  }
  return Y;
}

std::optional<DynamicsRegressor> dynamics_regressor(const Robot& robot, const Pose& q, const Vector6& twist,
                                                    const Vector6& acceleration) {
  return dynamics_regressor(robot, q.position(), platform_rotation(q), twist, acceleration);
}

}  // namespace hexaglide
