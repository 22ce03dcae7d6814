#pragma once
/// The dynamics regressor (docs/model.md "Identification"): the actuator forces of inverse
/// dynamics are tau = Y(q, nu, nu_dot) theta, linear in the parameters of
/// dynamic_parameters.hpp, gravity and friction included (nothing is left outside Y).
#include <optional>

#include "hexaglide/identification/dynamic_parameters.hpp"
#include "hexaglide/kinematics/pose.hpp"

namespace hexaglide {

/// 6 actuator forces (N) by kDynamicParameters: column j is the forces per unit of theta_j.
using DynamicsRegressor = Eigen::Matrix<double, 6, kDynamicParameters>;

/// Y at the platform pose (p_WC, R_WP) moving with `twist` (v_WC mm/s, w_W rad/s) and
/// `acceleration` (a_WC mm/s^2, alpha_W rad/s^2): Y dynamic_parameters(r) is actuator_loads'
/// forces for every robot r with `robot`'s geometry and gravity (its masses and friction do
/// not enter Y). Nothing where actuator_loads has none (Jinv undefined, Phi_q singular). No
/// allocation.
std::optional<DynamicsRegressor> dynamics_regressor(const Robot& robot, const Vector3& p_WC, const Matrix3& R_WP,
                                                    const Vector6& twist, const Vector6& acceleration);

/// The same at pose q.
std::optional<DynamicsRegressor> dynamics_regressor(const Robot& robot, const Pose& q, const Vector6& twist,
                                                    const Vector6& acceleration);

}  // namespace hexaglide
