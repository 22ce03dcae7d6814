#include "io/robot_file.hpp"

#include <array>
#include <functional>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "io/errors.hpp"
#include "io/json_file.hpp"

namespace hexaglide::io {
namespace {

using nlohmann::json;

/// Reads the number at `key` into `target`, or throws naming the dotted key.
void read_number(const json& value, const std::string& key, std::string_view source, double& target) {
  // JSON booleans are not numbers in nlohmann::json, so `true` fails here as it should.
  if (!value.is_number())
    throw InputError(std::string(source) + ": " + key + ": expected a number, got " + value.type_name());
  target = value.get<double>();
}

/// Reads an array of three numbers at `key` into `target`, or throws naming the dotted key.
void read_point(const json& value, const std::string& key, std::string_view source, Vector3& target) {
  if (!value.is_array() || value.size() != 3)
    throw InputError(std::string(source) + ": " + key + ": expected an array of three numbers (mm)");
  for (int k = 0; k < 3; ++k) read_number(value[static_cast<std::size_t>(k)], key, source, target[k]);
}

/// Reads an array of six numbers Ixx, Iyy, Izz, Ixy, Ixz, Iyz at `key` into a symmetric tensor.
void read_inertia(const json& value, const std::string& key, std::string_view source, Matrix3& target) {
  if (!value.is_array() || value.size() != 6)
    throw InputError(std::string(source) + ": " + key +
                     ": expected an array of six numbers [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)");
  std::array<double, 6> v{};
  for (std::size_t k = 0; k < v.size(); ++k) read_number(value[k], key, source, v[k]);
  target << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
}

using Fields = std::map<std::string, std::function<void(const json&)>, std::less<>>;

/// Applies `fields` to the members of `object`, rejecting a non-object and unknown keys.
void read_object(const json& object, const std::string& prefix, std::string_view source, const Fields& fields) {
  const std::string where = prefix.empty() ? "the top level" : prefix;
  if (!object.is_object())
    throw RobotKeyError(std::string(source) + ": " + where + ": expected an object, got " + object.type_name());
  for (const auto& [key, value] : object.items()) {
    const auto field = fields.find(key);
    if (field == fields.end()) {
      std::string known;
      for (const auto& [name, unused] : fields) known += (known.empty() ? "" : ", ") + name;
      throw RobotKeyError(std::string(source) + ": unknown key '" + prefix + (prefix.empty() ? "" : ".") + key +
                          "' (known keys" + (prefix.empty() ? "" : " of " + prefix) + ": " + known + ")");
    }
    field->second(value);
  }
}

}  // namespace

RobotParameters parse_robot_parameters(std::string_view json_text, std::string_view source) {
  const json root = parse_json_text(json_text, source);
  return robot_parameters_from_json(root, source);
}

RobotParameters robot_parameters_from_json(const nlohmann::json& root, std::string_view source) {
  RobotParameters p;
  PlatformParameters& pl = p.platform;
  auto number = [source](const char* key, double& target) {
    return [source, key, &target](const json& v) { read_number(v, key, source, target); };
  };
  const Fields platform_fields{
      {"circumradius", number("platform.circumradius", pl.circumradius)},
      {"short_bar_position", number("platform.short_bar_position", pl.short_bar_position)},
      {"short_bar_length", number("platform.short_bar_length", pl.short_bar_length)},
      {"mass", number("platform.mass", pl.mass)},
      {"thickness", number("platform.thickness", pl.thickness)},
      {"centre_of_mass",
       [&](const json& v) { read_point(v, "platform.centre_of_mass", source, pl.centre_of_mass.emplace()); }},
      {"inertia", [&](const json& v) { read_inertia(v, "platform.inertia", source, pl.inertia.emplace()); }},
  };
  BallParameters& ball = p.ball;
  const Fields ball_fields{
      {"radius", number("ball.radius", ball.radius)},
      {"mass", number("ball.mass", ball.mass)},
      {"inertia_ratio", number("ball.inertia_ratio", ball.inertia_ratio)},
      {"friction", number("ball.friction", ball.friction)},
      {"rolling_resistance", number("ball.rolling_resistance", ball.rolling_resistance)},
  };
  LegParameters& legs = p.legs;
  const Fields slider_fields{{"mass", number("sliders.mass", legs.slider_mass)}};
  LimitParameters& limits = p.limits;
  const Fields bar_fields{
      {"mass", number("bars.mass", legs.bar_mass)},
      {"diameter", number("bars.diameter", limits.bar_diameter)},
  };
  const Fields rail_fields{
      {"viscous_friction", number("rails.viscous_friction", legs.viscous_friction)},
      {"coulomb_friction", number("rails.coulomb_friction", legs.coulomb_friction)},
      {"diameter", number("rails.diameter", limits.rail_diameter)},
  };
  // A limit or the lead may be null: not checked, no drive (docs/interface.md "Robot parameters").
  auto optional_number = [source](const char* key, std::optional<double>& target) {
    return [source, key, &target](const json& v) {
      if (v.is_null()) {
        target.reset();
        return;
      }
      double value = 0.0;
      read_number(v, key, source, value);
      target = value;
    };
  };
  const Fields actuator_fields{
      {"max_speed", optional_number("actuators.max_speed", limits.max_slider_speed)},
      {"max_acceleration", optional_number("actuators.max_acceleration", limits.max_slider_acceleration)},
      {"max_force", optional_number("actuators.max_force", limits.max_force)},
  };
  const Fields joint_fields{
      {"slider_max_angle", optional_number("joints.slider_max_angle", limits.slider_max_angle)},
      {"platform_max_angle", optional_number("joints.platform_max_angle", limits.platform_max_angle)},
  };
  PayloadParameters& payload = p.payload;
  const Fields payload_fields{
      {"mass", number("payload.mass", payload.mass)},
      {"position", [&](const json& v) { read_point(v, "payload.position", source, payload.position_P); }},
  };
  DriveParameters& drives = p.drives;
  const Fields drive_fields{
      // null: no drive (docs/interface.md "Robot parameters").
      {"screw_lead", optional_number("drives.screw_lead", drives.screw_lead)},
      {"efficiency", number("drives.efficiency", drives.efficiency)},
      {"rotor_inertia", number("drives.rotor_inertia", drives.rotor_inertia)},
      {"gear_ratio", number("drives.gear_ratio", drives.gear_ratio)},
      {"max_torque", optional_number("drives.max_torque", limits.max_motor_torque)},
  };
  // Each leg's own values (docs/interface.md "Robot parameters": `legs`), keyed "legs.3.bar_length".
  auto read_legs = [&](const json& v) {
    if (!v.is_array() || v.size() != static_cast<std::size_t>(kLegs))
      throw InputError(std::string(source) +
                       ": legs: expected an array of six objects, one per leg, leg 1 first; got " +
                       (v.is_array() ? "an array of " + std::to_string(v.size()) : std::string(v.type_name())));
    for (int i = 0; i < kLegs; ++i) {
      LegOverrides& o = p.leg_overrides[static_cast<std::size_t>(i)];
      const std::string prefix = "legs." + std::to_string(i + 1);
      auto point_of = [&](const char* field, std::optional<Vector3>& target) {
        return [&, field](const json& value) { read_point(value, prefix + "." + field, source, target.emplace()); };
      };
      auto number_of = [&](const char* field, std::optional<double>& target) {
        return [&, field](const json& value) { read_number(value, prefix + "." + field, source, target.emplace()); };
      };
      const Fields leg_fields{
          {"rail_point", point_of("rail_point", o.rail_point)},
          {"rail_direction", point_of("rail_direction", o.rail_direction)},
          {"bar_length", number_of("bar_length", o.bar_length)},
          {"platform_joint", point_of("platform_joint", o.platform_joint)},
          {"encoder_offset", number_of("encoder_offset", o.encoder_offset)},
          {"slider_mass", number_of("slider_mass", o.slider_mass)},
          {"bar_mass", number_of("bar_mass", o.bar_mass)},
          {"viscous_friction", number_of("viscous_friction", o.viscous_friction)},
          {"coulomb_friction", number_of("coulomb_friction", o.coulomb_friction)},
      };
      read_object(v[static_cast<std::size_t>(i)], prefix, source, leg_fields);
    }
  };
  const Fields fields{
      {"legs", read_legs},
      {"base_radius", number("base_radius", p.base_radius)},
      {"rail_offset", number("rail_offset", p.rail_offset)},
      {"rail_bottom", number("rail_bottom", p.rail_bottom)},
      {"rail_length", number("rail_length", p.rail_length)},
      {"bar_length", number("bar_length", p.bar_length)},
      {"gravity", number("gravity", p.gravity)},
      {"platform", [&](const json& v) { read_object(v, "platform", source, platform_fields); }},
      {"ball", [&](const json& v) { read_object(v, "ball", source, ball_fields); }},
      {"sliders", [&](const json& v) { read_object(v, "sliders", source, slider_fields); }},
      {"bars", [&](const json& v) { read_object(v, "bars", source, bar_fields); }},
      {"rails", [&](const json& v) { read_object(v, "rails", source, rail_fields); }},
      {"payload", [&](const json& v) { read_object(v, "payload", source, payload_fields); }},
      {"drives", [&](const json& v) { read_object(v, "drives", source, drive_fields); }},
      {"actuators", [&](const json& v) { read_object(v, "actuators", source, actuator_fields); }},
      {"joints", [&](const json& v) { read_object(v, "joints", source, joint_fields); }},
      {"max_condition_number", number("max_condition_number", limits.max_condition_number)},
  };
  read_object(root, "", source, fields);
  if (const auto error = find_parameter_error(p))
    throw InputError(std::string(source) + ": " + error->key + ": " + error->message);
  return p;
}

RobotParameters load_robot_parameters(const std::filesystem::path& file) {
  return parse_robot_parameters(read_parameter_file(file, "robot file"), file.string());
}

Robot load_robot(const std::filesystem::path& file) {
  if (file.empty()) return Robot();
  return Robot(load_robot_parameters(file));
}

}  // namespace hexaglide::io
