#pragma once
/// The scalar parameters of the machine as built that calibration identifies and accuracy
/// propagates (docs/model.md "Calibration"), their names, values and the readings' derivatives.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide {

/// A group of per-leg parameters, named as the robot file's `legs` keys.
enum class GeometryGroup {
  rail_point,      ///< P_i's x and y (mm): across the rail; along it P_i is not separable from o_i
  rail_direction,  ///< a_i's slopes a_x / a_z and a_y / a_z (rad, to first order)
  bar_length,      ///< l_i (mm)
  platform_joint,  ///< B'_i's x, y and z (mm, platform frame)
  encoder_offset,  ///< o_i (mm)
};

/// Every group, in the order above.
inline constexpr GeometryGroup kGeometryGroups[] = {GeometryGroup::rail_point, GeometryGroup::rail_direction,
                                                    GeometryGroup::bar_length, GeometryGroup::platform_joint,
                                                    GeometryGroup::encoder_offset};

/// The group's key, e.g. "rail_point".
std::string_view group_name(GeometryGroup group);
/// The group of a key, or nothing for a name that is not one.
std::optional<GeometryGroup> group_named(std::string_view name);
/// How many scalars a leg has in the group (2, 2, 1, 3, 1).
int group_size(GeometryGroup group);

/// One scalar: leg (0..5), group, component (0..group_size - 1).
struct GeometryParameter {
  int leg = 0;
  GeometryGroup group = GeometryGroup::bar_length;
  int component = 0;
  bool operator==(const GeometryParameter&) const = default;
};

/// The parameter's name: "legs.3.bar_length", "legs.1.rail_point.x", "legs.6.rail_direction.y".
std::string parameter_name(const GeometryParameter& parameter);
/// The parameter of a name as parameter_name writes it, or nothing.
std::optional<GeometryParameter> parameter_named(std::string_view name);

/// Every parameter of the groups, leg by leg (leg 1's first), each leg's in the order of
/// kGeometryGroups and then of components.
std::vector<GeometryParameter> parameters_of(std::span<const GeometryGroup> groups);

/// The parameter's value on `robot` (mm, or a slope for rail_direction).
double parameter_value(const Robot& robot, const GeometryParameter& parameter);

/// `p` with the parameter set to `value`, written into p.leg_overrides: the leg's other
/// components of the same field keep `robot`'s resolved values. Precondition: `robot` was made
/// from `p` (or agrees with it on that leg).
void set_parameter(RobotParameters& p, const Robot& robot, const GeometryParameter& parameter, double value);

/// d z_i / d theta_k at pose q for each parameter (6 x n; row i is leg i's reading, which
/// depends on its own leg's parameters only): the analytic derivative of docs/model.md "The
/// machine as built"'s inverse kinematics. Precondition: every leg reaches its rail at q with
/// a positive radicand (inverse_kinematics(robot, q).intersects() and no horizontal bar).
Eigen::Matrix<double, 6, Eigen::Dynamic> reading_sensitivity(const Robot& robot, const Pose& q,
                                                             std::span<const GeometryParameter> parameters);

/// The same at the pose of `ik` (inverse_kinematics at q, under the same precondition), into
/// `out` (6 x parameters.size(), sized by the caller): no allocation, for a loop over poses.
void reading_sensitivity(const Robot& robot, const IkResult& ik, std::span<const GeometryParameter> parameters,
                         Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> out);

}  // namespace hexaglide
