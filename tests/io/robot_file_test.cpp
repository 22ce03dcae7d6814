// Robot parameter files (docs/interface.md "Robot parameters"): defaults, and every way to be wrong.
#include "io/robot_file.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hexaglide/kinematics/jacobian.hpp"
#include "io/errors.hpp"
#include "thesis_geometry_check.hpp"

namespace hexaglide::io {
namespace {

/// The message of the InputError that parsing `json` throws, or "" when it does not throw.
std::string robot_file_error_of(const std::string& json) {
  try {
    parse_robot_parameters(json, "robot.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotFile, EmptyObjectIsTheThesisRobot) {
  const RobotParameters p = parse_robot_parameters("{}", "robot.json");
  const RobotParameters d;
  EXPECT_EQ(p.base_radius, d.base_radius);
  EXPECT_EQ(p.rail_length, 1500.0);
  EXPECT_EQ(p.platform.circumradius, d.platform.circumradius);
  EXPECT_EQ(p.gravity, 9.81);
}

TEST(RobotFile, MissingKeysKeepTheirDefaults) {
  const RobotParameters p = load_robot_parameters(HEXAGLIDE_TEST_DATA_DIR "/robot_custom.json");
  EXPECT_EQ(p.base_radius, 1000.0);  // an integer is fine as a number
  EXPECT_EQ(p.rail_length, 1600.0);
  EXPECT_EQ(p.platform.mass, 5.0);
  EXPECT_EQ(p.gravity, 9.0);
  EXPECT_EQ(p.rail_offset, 354.7);
  EXPECT_EQ(p.platform.short_bar_length, 42.33);
}

// docs/interface.md "Robot parameters": the example file gives the thesis' robot, checked on every
// derived point against docs/model.md's tables (not against the defaults, which it might share a
// mistake with). The file leaves out `platform.thickness` and the `ball` object: no parameter
// of the robot holds them yet.
TEST(RobotFile, TheDocumentedExampleIsTheThesisRobot) {
  thesis::expect_thesis_geometry(load_robot(HEXAGLIDE_TEST_DATA_DIR "/robot_thesis.json"));
}

TEST(RobotFile, BallAndThicknessKeysAreRead) {
  const RobotParameters p = parse_robot_parameters(
      R"({"platform": {"thickness": 12}, "ball": {"radius": 20, "mass": 0.0027, "inertia_ratio": 0.6666666666666666,
          "friction": 0.5, "rolling_resistance": 0.001}})",
      "robot.json");
  EXPECT_EQ(p.platform.thickness, 12.0);
  EXPECT_EQ(p.ball.mass, 0.0027);
  EXPECT_EQ(p.ball.inertia_ratio, 0.6666666666666666);
  EXPECT_EQ(p.ball.friction, 0.5);
  EXPECT_EQ(p.ball.rolling_resistance, 0.001);
  EXPECT_EQ(p.ball.radius, 20.0);
  // Missing ball keys keep the steel ball's defaults.
  const RobotParameters q = parse_robot_parameters(R"({"ball": {"mass": 0.1}})", "robot.json");
  EXPECT_EQ(q.ball.radius, 20.0);
  EXPECT_EQ(q.ball.inertia_ratio, 0.4);
  const RobotParameters thesis = load_robot_parameters(HEXAGLIDE_TEST_DATA_DIR "/robot_thesis.json");
  EXPECT_EQ(thesis.ball.mass, 0.263);
  EXPECT_EQ(thesis.platform.thickness, 0.0);
}

TEST(RobotFile, BadBallKeysAreNamed) {
  EXPECT_EQ(robot_file_error_of(R"({"ball": {"radius": 0}})"), "robot.json: ball.radius: must be positive");
  EXPECT_EQ(robot_file_error_of(R"({"ball": {"mass": -1}})"), "robot.json: ball.mass: must be positive");
  EXPECT_EQ(robot_file_error_of(R"({"ball": {"mass": "heavy"}})"),
            "robot.json: ball.mass: expected a number, got string");
  EXPECT_EQ(robot_file_error_of(R"({"ball": 3})"), "robot.json: ball: expected an object, got number");
  EXPECT_NE(robot_file_error_of(R"({"ball": {"radius": 200}})")
                .find("robot.json: ball.radius: the ball is larger than the plate"),
            std::string::npos);
  EXPECT_NE(robot_file_error_of(R"({"ball": {"diameter": 40}})").find("unknown key 'ball.diameter'"),
            std::string::npos);
  EXPECT_EQ(robot_file_error_of(R"({"platform": {"thickness": -5}})"),
            "robot.json: platform.thickness: must not be negative");
}

TEST(RobotFile, LegPayloadAndDriveKeysAreRead) {
  const RobotParameters p = parse_robot_parameters(
      R"({"sliders": {"mass": 1.2}, "bars": {"mass": 0.35},
          "rails": {"viscous_friction": 20, "coulomb_friction": 2},
          "payload": {"mass": 0.5, "position": [10, -20, 30]},
          "drives": {"screw_lead": 10, "efficiency": 0.9, "rotor_inertia": 1.3e-5, "gear_ratio": 2}})",
      "robot.json");
  EXPECT_EQ(p.legs.slider_mass, 1.2);
  EXPECT_EQ(p.legs.bar_mass, 0.35);
  EXPECT_EQ(p.legs.viscous_friction, 20.0);
  EXPECT_EQ(p.legs.coulomb_friction, 2.0);
  EXPECT_EQ(p.payload.mass, 0.5);
  EXPECT_EQ(p.payload.position_P, Vector3(10.0, -20.0, 30.0));
  ASSERT_TRUE(p.drives.screw_lead.has_value());
  EXPECT_EQ(*p.drives.screw_lead, 10.0);
  EXPECT_EQ(p.drives.efficiency, 0.9);
  EXPECT_EQ(p.drives.rotor_inertia, 1.3e-5);
  EXPECT_EQ(p.drives.gear_ratio, 2.0);
  // The documented defaults: every mass and friction 0, no drive (a null lead).
  const RobotParameters d = parse_robot_parameters(
      R"({"sliders": {"mass": 0}, "bars": {"mass": 0}, "rails": {"viscous_friction": 0, "coulomb_friction": 0},
          "payload": {"mass": 0, "position": [0, 0, 0]},
          "drives": {"screw_lead": null, "efficiency": 1, "rotor_inertia": 0, "gear_ratio": 1}})",
      "robot.json");
  EXPECT_FALSE(Robot(d).has_leg_or_payload_mass());
  EXPECT_FALSE(Robot(d).has_rail_friction());
  EXPECT_FALSE(d.drives.screw_lead.has_value());
}

TEST(RobotFile, BadLegPayloadAndDriveKeysAreNamed) {
  EXPECT_EQ(robot_file_error_of(R"({"sliders": {"mass": -1}})"), "robot.json: sliders.mass: must not be negative");
  EXPECT_EQ(robot_file_error_of(R"({"bars": {"mass": -0.1}})"), "robot.json: bars.mass: must not be negative");
  EXPECT_EQ(robot_file_error_of(R"({"rails": {"viscous_friction": -2}})"),
            "robot.json: rails.viscous_friction: must not be negative");
  EXPECT_EQ(robot_file_error_of(R"({"rails": {"coulomb_friction": -2}})"),
            "robot.json: rails.coulomb_friction: must not be negative");
  EXPECT_EQ(robot_file_error_of(R"({"payload": {"mass": -3}})"), "robot.json: payload.mass: must not be negative");
  EXPECT_EQ(robot_file_error_of(R"({"payload": {"position": [400, 0, 0]}})"),
            "robot.json: payload.position: (x, y) must lie on the platform's triangle (platform frame, mm)");
  // Just outside the side facing 180 deg (x = -h_1 / 2 = -137.74 mm), and just inside it.
  EXPECT_NE(robot_file_error_of(R"({"payload": {"position": [-138, 0, 0]}})"), "");
  EXPECT_EQ(robot_file_error_of(R"({"payload": {"position": [-137, 0, 0]}})"), "");
  EXPECT_EQ(robot_file_error_of(R"({"payload": {"position": [0, 0]}})"),
            "robot.json: payload.position: expected an array of three numbers (mm)");
  EXPECT_EQ(robot_file_error_of(R"({"payload": {"position": [0, "a", 0]}})"),
            "robot.json: payload.position: expected a number, got string");
  EXPECT_EQ(robot_file_error_of(R"({"drives": {"screw_lead": 0}})"), "robot.json: drives.screw_lead: must be positive");
  EXPECT_EQ(robot_file_error_of(R"({"drives": {"screw_lead": -10}})"),
            "robot.json: drives.screw_lead: must be positive");
  EXPECT_EQ(robot_file_error_of(R"({"drives": {"efficiency": 0}})"),
            "robot.json: drives.efficiency: must lie in (0, 1]");
  EXPECT_EQ(robot_file_error_of(R"({"drives": {"efficiency": 1.01}})"),
            "robot.json: drives.efficiency: must lie in (0, 1]");
  EXPECT_EQ(robot_file_error_of(R"({"drives": {"rotor_inertia": -1e-5}})"),
            "robot.json: drives.rotor_inertia: must not be negative");
  EXPECT_EQ(robot_file_error_of(R"({"drives": {"gear_ratio": 0}})"), "robot.json: drives.gear_ratio: must be positive");
  EXPECT_NE(robot_file_error_of(R"({"drives": {"lead": 10}})").find("unknown key 'drives.lead'"), std::string::npos);
  // Bounds far beyond any Hexaglide keep the dynamics inside double's range.
  EXPECT_EQ(robot_file_error_of(R"({"sliders": {"mass": 1e308}})"), "robot.json: sliders.mass: must be at most 1e4");
  EXPECT_EQ(robot_file_error_of(R"({"drives": {"screw_lead": 1e300}})"),
            "robot.json: drives.screw_lead: must be at most 1e4 (mm)");
  EXPECT_EQ(robot_file_error_of(R"({"drives": {"rotor_inertia": 1e300}})"),
            "robot.json: drives.rotor_inertia: must be at most 1e4");
  EXPECT_EQ(robot_file_error_of(R"({"payload": {"position": [0, 0, 1e308]}})"),
            "robot.json: payload.position: z must lie within bar_length of the joints' plane (platform frame, mm)");
  EXPECT_EQ(robot_file_error_of(R"({"sliders": {"mass": 1e4}, "payload": {"position": [0, 0, -1000]}})"), "");
}

// docs/interface.md "Robot parameters": `legs`, six objects, each key optional.
TEST(RobotFile, EachLegsKeysAreReadAndAnAbsentKeyKeepsTheSymmetricValue) {
  const RobotParameters p = parse_robot_parameters(
      R"({"legs": [{}, {"bar_length": 1000.25}, {"rail_point": [523.5, -656.75, 301], "rail_direction": [0.01, -0.02, 2],
          "bar_length": 999.5, "platform_joint": [244.5, -66.5, 0.25], "encoder_offset": -0.125, "slider_mass": 1.5,
          "bar_mass": 0.25, "viscous_friction": 21, "coulomb_friction": 2.5}, {}, {"encoder_offset": 0.5}, {}],
          "platform": {"centre_of_mass": [1, -2, 3], "inertia": [0.03, 0.04, 0.06, 0.001, -0.002, 0.003]}})",
      "robot.json");
  const LegOverrides& o = p.leg_overrides[2];
  EXPECT_EQ(o.rail_point, Vector3(523.5, -656.75, 301.0));
  EXPECT_EQ(o.rail_direction, Vector3(0.01, -0.02, 2.0));  // as given: the Robot normalises it
  EXPECT_EQ(o.bar_length, 999.5);
  EXPECT_EQ(o.platform_joint, Vector3(244.5, -66.5, 0.25));
  EXPECT_EQ(o.encoder_offset, -0.125);
  EXPECT_EQ(o.slider_mass, 1.5);
  EXPECT_EQ(o.bar_mass, 0.25);
  EXPECT_EQ(o.viscous_friction, 21.0);
  EXPECT_EQ(o.coulomb_friction, 2.5);
  LegOverrides bar, offset;
  bar.bar_length = 1000.25;
  offset.encoder_offset = 0.5;
  EXPECT_EQ(p.leg_overrides[1], bar);
  EXPECT_EQ(p.leg_overrides[4], offset);
  for (const std::size_t i : {0, 3, 5}) EXPECT_EQ(p.leg_overrides[i], LegOverrides{}) << "leg " << i + 1;
  EXPECT_EQ(p.platform.centre_of_mass, Vector3(1.0, -2.0, 3.0));
  ASSERT_TRUE(p.platform.inertia.has_value());
  Matrix3 inertia;
  inertia << 0.03, 0.001, -0.002, 0.001, 0.04, 0.003, -0.002, 0.003, 0.06;
  EXPECT_EQ(*p.platform.inertia, inertia);
  // The robot: leg 3's direction normalised (|(0.01, -0.02, 2)| = sqrt(4.0005)), the other legs
  // as the file without `legs` gives them.
  const Robot robot(p);
  const Robot symmetric;
  EXPECT_NEAR((robot.leg(2).rail_direction_W - Vector3(0.01, -0.02, 2.0) / std::sqrt(4.0005)).norm(), 0.0, 1e-16);
  EXPECT_EQ(robot.leg(2).lowest_reading, 301.0 - 0.125);
  EXPECT_EQ(robot.leg(2).dynamics.coulomb_friction, 2.5);
  EXPECT_EQ(robot.leg(1).bar_length, 1000.25);
  EXPECT_EQ(robot.leg(1).rail_point_W, symmetric.leg(1).rail_point_W);
  EXPECT_EQ(robot.leg(4).highest_reading, 300.0 + 1500.0 + 0.5);
  EXPECT_EQ(robot.leg(0).joint_P, symmetric.leg(0).joint_P);
  EXPECT_FALSE(robot.has_vertical_rails());
  // Six empty objects are the symmetric robot.
  EXPECT_TRUE(
      Robot(parse_robot_parameters(R"({"legs": [{}, {}, {}, {}, {}, {}]})", "robot.json")).has_symmetric_legs());
}

TEST(RobotFile, BadLegsAreNamedWithTheKeyAndTheFile) {
  EXPECT_EQ(robot_file_error_of(R"({"legs": [{}, {}, {}, {}, {}]})"),
            "robot.json: legs: expected an array of six objects, one per leg, leg 1 first; got an array of 5");
  EXPECT_EQ(robot_file_error_of(R"({"legs": {"3": {"bar_length": 1000}}})"),
            "robot.json: legs: expected an array of six objects, one per leg, leg 1 first; got object");
  EXPECT_EQ(robot_file_error_of(R"({"legs": [{}, 1000, {}, {}, {}, {}]})"),
            "robot.json: legs.2: expected an object, got number");
  EXPECT_EQ(robot_file_error_of(R"({"legs": [{}, {}, {"bar_lenght": 1000}, {}, {}, {}]})"),
            "robot.json: unknown key 'legs.3.bar_lenght' (known keys of legs.3: bar_length, bar_mass, "
            "coulomb_friction, encoder_offset, platform_joint, rail_direction, rail_point, slider_mass, "
            "viscous_friction)");
  // 30 degrees off vertical: tan 30 deg = 0.57735 over a unit z.
  EXPECT_EQ(robot_file_error_of(R"({"legs": [{}, {}, {}, {}, {"rail_direction": [0.5773502691896257, 0, 1]}, {}]})"),
            "robot.json: legs.5.rail_direction: is 0.5236 rad (30 deg) from vertical: a rail leans at most 0.2 rad "
            "(11.46 deg)");
  // Just within the limit: tan 0.2 = 0.20271.
  EXPECT_EQ(robot_file_error_of(R"({"legs": [{}, {}, {}, {}, {"rail_direction": [0, 0.2027, 1]}, {}]})"), "");
  EXPECT_EQ(robot_file_error_of(R"({"legs": [{"rail_direction": [0, 0, -1]}, {}, {}, {}, {}, {}]})"),
            "robot.json: legs.1.rail_direction: must point up (a positive z, got -1): it is the rail's upward "
            "direction");
  EXPECT_EQ(robot_file_error_of(R"({"legs": [{"rail_direction": [0.1, 0, 0]}, {}, {}, {}, {}, {}]})"),
            "robot.json: legs.1.rail_direction: must point up (a positive z, got 0): it is the rail's upward "
            "direction");
  EXPECT_EQ(robot_file_error_of(R"({"legs": [{}, {}, {}, {}, {}, {"bar_length": -1}]})"),
            "robot.json: legs.6.bar_length: must be positive");
  EXPECT_EQ(robot_file_error_of(R"({"legs": [{}, {}, {}, {"slider_mass": -0.5}, {}, {}]})"),
            "robot.json: legs.4.slider_mass: must not be negative");
  EXPECT_EQ(robot_file_error_of(R"({"legs": [{}, {}, {}, {"coulomb_friction": 1e9}, {}, {}]})"),
            "robot.json: legs.4.coulomb_friction: must be at most 1e8");
  EXPECT_EQ(robot_file_error_of(R"({"legs": [{}, {"encoder_offset": "zero"}, {}, {}, {}, {}]})"),
            "robot.json: legs.2.encoder_offset: expected a number, got string");
  EXPECT_EQ(robot_file_error_of(R"({"legs": [{}, {"rail_point": [1, 2]}, {}, {}, {}, {}]})"),
            "robot.json: legs.2.rail_point: expected an array of three numbers (mm)");
  EXPECT_EQ(robot_file_error_of(R"({"legs": [{}, {}, {}, {}, {}, {"bar_length": 100}]})")
                .rfind("robot.json: legs.6.bar_length: is too short to reach the rails from the centred platform", 0),
            0u);
}

// Values no JSON text can hold (NaN, infinity) reach find_parameter_error from the Python
// module's dict: each is named.
TEST(RobotFile, NonFiniteLegValuesAreNamed) {
  const auto error_of_json = [](const nlohmann::json& j) -> std::string {
    try {
      robot_parameters_from_json(j, "robot");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  nlohmann::json j = {{"legs", nlohmann::json::array()}};
  for (int i = 0; i < kLegs; ++i) j["legs"].push_back(nlohmann::json::object());
  j["legs"][2]["bar_length"] = nan;
  EXPECT_EQ(error_of_json(j), "robot: legs.3.bar_length: must be a finite number");
  j["legs"][2] = {{"encoder_offset", inf}};
  EXPECT_EQ(error_of_json(j), "robot: legs.3.encoder_offset: must be a finite number");
  j["legs"][2] = {{"rail_point", {0.0, nan, 300.0}}};
  EXPECT_EQ(error_of_json(j), "robot: legs.3.rail_point: must be three finite numbers (mm)");
  j["legs"][2] = {{"rail_direction", {0.0, 0.0, inf}}};
  EXPECT_EQ(error_of_json(j), "robot: legs.3.rail_direction: must be three finite numbers");
  j["legs"][2] = {{"bar_mass", -inf}};
  EXPECT_EQ(error_of_json(j), "robot: legs.3.bar_mass: must be a finite number");
}

TEST(RobotFile, BadPlatformMassKeysAreNamed) {
  // [[0.01, 0.02, 0], [0.02, 0.01, 0], [0, 0, 0.06]]: the 2 x 2 block's eigenvalues are 0.01 -+ 0.02.
  EXPECT_EQ(robot_file_error_of(R"({"platform": {"inertia": [0.01, 0.01, 0.06, 0.02, 0, 0]}})"),
            "robot.json: platform.inertia: is not positive definite (its smallest principal moment is -0.01 kg m^2)");
  EXPECT_EQ(robot_file_error_of(R"({"platform": {"inertia": [0, 0, 0, 0, 0, 0]}})"),
            "robot.json: platform.inertia: is not positive definite (its smallest principal moment is 0 kg m^2)");
  // 0.01 + 0.02 < 0.04: no mass distribution has it (a thin plate has Izz = Ixx + Iyy exactly).
  EXPECT_EQ(robot_file_error_of(R"({"platform": {"inertia": [0.01, 0.02, 0.04, 0, 0, 0]}})"),
            "robot.json: platform.inertia: has a principal moment (0.04 kg m^2) larger than the sum of the other "
            "two (0.01 + 0.02): no body has it");
  EXPECT_EQ(robot_file_error_of(R"({"platform": {"inertia": [0.01, 0.02, 0.03, 0, 0, 0]}})"), "");
  EXPECT_EQ(robot_file_error_of(R"({"platform": {"inertia": [0.01, 0.02, 0.03]}})"),
            "robot.json: platform.inertia: expected an array of six numbers [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)");
  EXPECT_EQ(robot_file_error_of(R"({"platform": {"centre_of_mass": [0, 0]}})"),
            "robot.json: platform.centre_of_mass: expected an array of three numbers (mm)");
  EXPECT_EQ(robot_file_error_of(R"({"platform": {"centre_of_mass": [0, 0, "up"]}})"),
            "robot.json: platform.centre_of_mass: expected a number, got string");
  EXPECT_EQ(robot_file_error_of(R"({"platform": {"centre_of_mass": 5}})"),
            "robot.json: platform.centre_of_mass: expected an array of three numbers (mm)");
}

TEST(RobotFile, LimitsAreReadAndNullIsNotChecked) {
  const RobotParameters p = load_robot_parameters(HEXAGLIDE_ASSETS_DIR "/robots/lab.json");
  EXPECT_EQ(p.limits.max_slider_speed, 500.0);
  EXPECT_EQ(p.limits.max_slider_acceleration, 10000.0);
  EXPECT_EQ(p.limits.max_force, 140.0);
  EXPECT_EQ(p.limits.slider_max_angle, 0.6);
  EXPECT_EQ(p.limits.platform_max_angle, 0.8);
  EXPECT_EQ(p.limits.bar_diameter, 20.0);
  EXPECT_EQ(p.limits.rail_diameter, 40.0);
  EXPECT_EQ(p.limits.max_condition_number, 100.0);
  const RobotParameters d = parse_robot_parameters(
      R"({"actuators": {"max_speed": null, "max_acceleration": null, "max_force": null},
          "joints": {"slider_max_angle": null, "platform_max_angle": null}, "bars": {"diameter": 0},
          "rails": {"diameter": 0}, "max_condition_number": 100})",
      "robot.json");
  EXPECT_FALSE(d.limits.max_slider_speed || d.limits.max_slider_acceleration || d.limits.max_force ||
               d.limits.slider_max_angle || d.limits.platform_max_angle);
  EXPECT_EQ(d.limits.max_condition_number, kNearDirectSingularityCondition);
}

TEST(RobotFile, BadLimitsAreNamed) {
  EXPECT_EQ(robot_file_error_of(R"({"actuators": {"max_speed": 0}})"),
            "robot.json: actuators.max_speed: must be positive");
  EXPECT_EQ(robot_file_error_of(R"({"actuators": {"max_acceleration": -1}})"),
            "robot.json: actuators.max_acceleration: must be positive");
  EXPECT_EQ(robot_file_error_of(R"({"actuators": {"max_force": "a lot"}})"),
            "robot.json: actuators.max_force: expected a number, got string");
  EXPECT_EQ(robot_file_error_of(R"({"joints": {"slider_max_angle": 4}})"),
            "robot.json: joints.slider_max_angle: must be at most pi (rad)");
  EXPECT_EQ(robot_file_error_of(R"({"joints": {"platform_max_angle": -0.1}})"),
            "robot.json: joints.platform_max_angle: must be positive");
  EXPECT_EQ(robot_file_error_of(R"({"bars": {"diameter": -20}})"), "robot.json: bars.diameter: must not be negative");
  EXPECT_EQ(robot_file_error_of(R"({"rails": {"diameter": -1}})"), "robot.json: rails.diameter: must not be negative");
  EXPECT_EQ(robot_file_error_of(R"({"max_condition_number": 1})"),
            "robot.json: max_condition_number: must be a finite number above 1 (a condition number is at least 1)");
  EXPECT_EQ(robot_file_error_of(R"({"max_condition_number": null})"),
            "robot.json: max_condition_number: expected a number, got null");
  EXPECT_NE(robot_file_error_of(R"({"joints": {"max_angle": 1}})").find("unknown key 'joints.max_angle'"),
            std::string::npos);
}

TEST(RobotFile, UnknownKeysAreNamed) {
  EXPECT_NE(robot_file_error_of(R"({"bar_lenght": 1000})").find("unknown key 'bar_lenght'"), std::string::npos);
  EXPECT_NE(robot_file_error_of(R"({"platform": {"weight": 3}})").find("unknown key 'platform.weight'"),
            std::string::npos);
}

TEST(RobotFile, WrongTypesAreNamed) {
  EXPECT_EQ(robot_file_error_of(R"({"bar_length": "1000"})"), "robot.json: bar_length: expected a number, got string");
  EXPECT_EQ(robot_file_error_of(R"({"gravity": true})"), "robot.json: gravity: expected a number, got boolean");
  EXPECT_EQ(robot_file_error_of(R"({"gravity": null})"), "robot.json: gravity: expected a number, got null");
  EXPECT_EQ(robot_file_error_of(R"({"base_radius": [959]})"), "robot.json: base_radius: expected a number, got array");
  EXPECT_EQ(robot_file_error_of(R"({"platform": {"mass": {}}})"),
            "robot.json: platform.mass: expected a number, got object");
  EXPECT_EQ(robot_file_error_of(R"({"platform": 3})"), "robot.json: platform: expected an object, got number");
  EXPECT_EQ(robot_file_error_of("[1, 2]"), "robot.json: the top level: expected an object, got array");
}

TEST(RobotFile, ValuesThatMakeNoRobotAreNamed) {
  EXPECT_EQ(robot_file_error_of(R"({"bar_length": -1})"), "robot.json: bar_length: must be positive");
  EXPECT_EQ(robot_file_error_of(R"({"platform": {"mass": 0}})"), "robot.json: platform.mass: must be positive");
  EXPECT_NE(robot_file_error_of(R"({"platform": {"circumradius": 900}})")
                .find("platform.circumradius: the platform is wider"),
            std::string::npos);
  // nlohmann refuses the number while parsing, before any key is looked at; the value is named.
  EXPECT_NE(robot_file_error_of(R"({"bar_length": 1e400})")
                .find("robot.json: not valid JSON: number overflow parsing '1e400'"),
            std::string::npos);
}

TEST(RobotFile, TextThatIsNotJsonGivesThePosition) {
  const std::string e = robot_file_error_of("{\n  \"bar_length\": 10x0\n}");
  EXPECT_NE(e.find("robot.json: not valid JSON"), std::string::npos) << e;
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
  EXPECT_NE(e.find("column"), std::string::npos) << e;
  EXPECT_NE(robot_file_error_of("").find("not valid JSON"), std::string::npos);
}

TEST(RobotFile, MissingFileOrDirectoryIsBadInput) {
  try {
    load_robot_parameters("/nonexistent/robot.json");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'/nonexistent/robot.json': No such file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_robot_parameters(HEXAGLIDE_TEST_DATA_DIR), InputError);
}

TEST(RobotFile, EmptyPathIsTheThesisRobot) { EXPECT_EQ(load_robot("").parameters().bar_length, 1000.0); }

}  // namespace
}  // namespace hexaglide::io
