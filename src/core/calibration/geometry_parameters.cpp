#include "hexaglide/calibration/geometry_parameters.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "hexaglide/kinematics/inverse_kinematics.hpp"

namespace hexaglide {
namespace {

constexpr const char* kAxes[] = {"x", "y", "z"};

/// The robot-file field a group's values live in.
constexpr std::string_view kGroupNames[] = {"rail_point", "rail_direction", "bar_length", "platform_joint",
                                            "encoder_offset"};

}  // namespace

std::string_view group_name(GeometryGroup group) { return kGroupNames[static_cast<int>(group)]; }

std::optional<GeometryGroup> group_named(std::string_view name) {
  for (const GeometryGroup g : kGeometryGroups)
    if (group_name(g) == name) return g;
  return std::nullopt;
}

int group_size(GeometryGroup group) {
  switch (group) {
    case GeometryGroup::rail_point:
    case GeometryGroup::rail_direction: return 2;
    case GeometryGroup::platform_joint: return 3;
    case GeometryGroup::bar_length:
    case GeometryGroup::encoder_offset: return 1;
  }
  return 0;
}

std::string parameter_name(const GeometryParameter& parameter) {
  std::string name = "legs." + std::to_string(parameter.leg + 1) + "." + std::string(group_name(parameter.group));
  if (group_size(parameter.group) > 1) (name += ".") += kAxes[parameter.component];
  return name;
}

std::optional<GeometryParameter> parameter_named(std::string_view name) {
  constexpr std::string_view prefix = "legs.";
  if (!name.starts_with(prefix)) return std::nullopt;
  name.remove_prefix(prefix.size());
  int leg = 0;
  const auto [end, error] = std::from_chars(name.data(), name.data() + name.size(), leg);
  if (error != std::errc() || leg < 1 || leg > kLegs || end == name.data() + name.size() || *end != '.')
    return std::nullopt;
  name.remove_prefix(static_cast<std::size_t>(end - name.data()) + 1);
  for (const GeometryGroup g : kGeometryGroups) {
    const std::string_view field = group_name(g);
    if (!name.starts_with(field)) continue;
    const std::string_view rest = name.substr(field.size());
    if (group_size(g) == 1) {
      if (rest.empty()) return GeometryParameter{leg - 1, g, 0};
      continue;
    }
    for (int c = 0; c < group_size(g); ++c)
      if (rest.size() == 2 && rest[0] == '.' && rest.substr(1) == kAxes[c]) return GeometryParameter{leg - 1, g, c};
  }
  return std::nullopt;
}

std::vector<GeometryParameter> parameters_of(std::span<const GeometryGroup> groups) {
  std::vector<GeometryParameter> out;
  for (int leg = 0; leg < kLegs; ++leg)
    for (const GeometryGroup g : kGeometryGroups) {
      if (std::find(groups.begin(), groups.end(), g) == groups.end()) continue;
      for (int c = 0; c < group_size(g); ++c) out.push_back({leg, g, c});
    }
  return out;
}

double parameter_value(const Robot& robot, const GeometryParameter& parameter) {
  const Leg& leg = robot.leg(parameter.leg);
  const int c = parameter.component;
  switch (parameter.group) {
    case GeometryGroup::rail_point: return leg.rail_point_W[c];
    case GeometryGroup::rail_direction: return leg.rail_direction_W[c] / leg.rail_direction_W.z();
    case GeometryGroup::bar_length: return leg.bar_length;
    case GeometryGroup::platform_joint: return leg.joint_P[c];
    case GeometryGroup::encoder_offset: return leg.encoder_offset;
  }
  return 0.0;
}

void set_parameter(RobotParameters& p, const Robot& robot, const GeometryParameter& parameter, double value) {
  const Leg& leg = robot.leg(parameter.leg);
  LegOverrides& o = p.leg_overrides[static_cast<std::size_t>(parameter.leg)];
  const int c = parameter.component;
  switch (parameter.group) {
    case GeometryGroup::rail_point: {
      Vector3 point = o.rail_point.value_or(leg.rail_point_W);
      point[c] = value;
      o.rail_point = point;
      return;
    }
    case GeometryGroup::rail_direction: {
      // Slopes over a unit z: the robot normalises it, and (0, 0, 1) stays exactly vertical.
      const Vector3 a = o.rail_direction.value_or(leg.rail_direction_W);
      Vector3 slopes(a.x() / a.z(), a.y() / a.z(), 1.0);
      slopes[c] = value;
      o.rail_direction = slopes;
      return;
    }
    case GeometryGroup::bar_length: o.bar_length = value; return;
    case GeometryGroup::platform_joint: {
      Vector3 joint = o.platform_joint.value_or(leg.joint_P);
      joint[c] = value;
      o.platform_joint = joint;
      return;
    }
    case GeometryGroup::encoder_offset: o.encoder_offset = value; return;
  }
}

Eigen::Matrix<double, 6, Eigen::Dynamic> reading_sensitivity(const Robot& robot, const Pose& q,
                                                             std::span<const GeometryParameter> parameters) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> out(6, parameters.size());
  reading_sensitivity(robot, inverse_kinematics(robot, q), parameters, out);
  return out;
}

void reading_sensitivity(const Robot& robot, const IkResult& ik, std::span<const GeometryParameter> parameters,
                         Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> out) {
  out.setZero();
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const GeometryParameter& parameter = parameters[k];
    const int i = parameter.leg;
    const Leg& leg = robot.leg(i);
    const Vector3& a = leg.rail_direction_W;
    const double l = leg.bar_length;
    // With d = B - P, s = sqrt(radicand) and n the bar's unit vector from slider to joint
    // (d_perp - s a) / l: dz/dd = a + (-d + (a.d) a) / s = -(l / s) n, dz/dl = l / s and,
    // through u = a.d + s for a unit a, du/da = (u / s) d (docs/model.md "The machine as built").
    const Vector3 d = ik.p_WB[static_cast<std::size_t>(i)] - leg.rail_point_W;
    const double s = std::sqrt(ik.radicand[i]);
    const Vector3 n = (d - a.dot(d) * a - s * a) / l;
    const int c = parameter.component;
    double derivative = 0.0;
    switch (parameter.group) {
      case GeometryGroup::rail_point: derivative = (l / s) * n[c]; break;
      case GeometryGroup::rail_direction: {
        // a = v / |v| with v = (s_x, s_y, 1): da/ds_c = (e_c - a a_c) / |v|, and 1 / |v| = a_z.
        const double u = a.dot(d) + s;
        derivative = (u / s) * (d[c] - a.dot(d) * a[c]) * a.z();
        break;
      }
      case GeometryGroup::bar_length: derivative = l / s; break;
      case GeometryGroup::platform_joint: derivative = -(l / s) * (ik.R_WP.transpose() * n)[c]; break;
      case GeometryGroup::encoder_offset: derivative = 1.0; break;
    }
    out(i, static_cast<Eigen::Index>(k)) = derivative;
  }
}

}  // namespace hexaglide
