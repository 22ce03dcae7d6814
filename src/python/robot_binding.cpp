// hexaglide.Robot: the robot's parameters (docs/interface.md "Robot parameters") and its points.
#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "io/errors.hpp"
#include "io/report_format.hpp"
#include "io/robot_file.hpp"

namespace hexaglide::python {
namespace {

/// A dict of robot-file keys as the JSON value the robot file would hold, so that the program's
/// reader checks it and words its messages (an unknown key, a value that is not a number).
nlohmann::json json_of(const py::handle& value, const std::string& key) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw py::type_error("robot dict: " + (key.empty() ? std::string("the top level") : key) +
                             ": keys must be strings, got " + py::repr(k).cast<std::string>());
      const std::string name = k.cast<std::string>();
      object[name] = json_of(v, key.empty() ? name : key + "." + name);
    }
    return object;
  }
  if (py::isinstance<py::int_>(value) || py::isinstance(value, py::module_::import("numpy").attr("integer")))
    return value.cast<double>();
  if (py::isinstance<py::float_>(value) || py::isinstance(value, py::module_::import("numpy").attr("floating")))
    return value.cast<double>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) || py::isinstance<py::array>(value)) {
    nlohmann::json array = nlohmann::json::array();
    for (const py::handle item : py::iter(py::isinstance<py::array>(value) ? value.attr("tolist")() : value))
      array.push_back(json_of(item, key));
    return array;
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  throw py::type_error("robot dict: " + key + ": cannot use a value of type " +
                       py::str(value.get_type().attr("__name__")).cast<std::string>());
}

Robot robot_from(const RobotParameters& p) { return Robot(p); }

py::array_t<double> points(const std::array<Vector3, kLegs>& p) {
  py::array_t<double> a({kLegs, 3});
  auto r = a.mutable_unchecked<2>();
  for (int i = 0; i < kLegs; ++i)
    for (int c = 0; c < 3; ++c) r(i, c) = p[static_cast<std::size_t>(i)][c];
  return a;
}

}  // namespace

void bind_robot(py::module_& m) {
  py::register_exception_translator([](std::exception_ptr e) {
    try {
      if (e) std::rethrow_exception(e);
    } catch (const io::InputError& error) {
      PyErr_SetString(PyExc_ValueError, error.what());
    }
  });

  py::class_<PlatformParameters>(m, "PlatformParameters", "The platform (mm, kg): robot-file keys platform.*.")
      .def_readonly("circumradius", &PlatformParameters::circumradius,
                    "R_p, the platform triangle's circumradius (mm; platform.circumradius).")
      .def_readonly("short_bar_position", &PlatformParameters::short_bar_position,
                    "Where each short bar sits along its side, from the vertex (mm; platform.short_bar_position).")
      .def_readonly("short_bar_length", &PlatformParameters::short_bar_length,
                    "The short bars' length (mm; platform.short_bar_length).")
      .def_readonly("mass", &PlatformParameters::mass, "The platform's mass (kg; platform.mass).")
      .def_readonly("thickness", &PlatformParameters::thickness,
                    "The plate's thickness as drawn, and the ball's face height (mm; platform.thickness).")
      .def_readonly("centre_of_mass", &PlatformParameters::centre_of_mass,
                    "c', the platform's centre of mass (platform frame, mm; platform.centre_of_mass), or None: C.")
      .def_readonly("inertia", &PlatformParameters::inertia,
                    "(3, 3): the inertia tensor about C (platform frame, kg m^2; platform.inertia), or None: "
                    "the thesis' thin plate of mass.");
  py::class_<BallParameters>(m, "BallParameters", "The ball (mm, kg): robot-file keys ball.*.")
      .def_readonly("radius", &BallParameters::radius, "The ball's radius (mm; ball.radius).")
      .def_readonly("mass", &BallParameters::mass, "The ball's mass (kg; ball.mass).")
      .def_readonly("inertia_ratio", &BallParameters::inertia_ratio,
                    "I / (m r^2), unitless: 2/5 a solid ball, 2/3 a thin shell (ball.inertia_ratio).")
      .def_readonly("friction", &BallParameters::friction,
                    "mu, the coefficient of friction on the plate, unitless (ball.friction).")
      .def_readonly("rolling_resistance", &BallParameters::rolling_resistance,
                    "The rolling-resistance coefficient, unitless (ball.rolling_resistance).");
  py::class_<LegParameters>(m, "LegParameters",
                            "Slider and bar masses (kg), rail friction (N s/m, N): sliders.mass, bars.mass, "
                            "rails.viscous_friction, rails.coulomb_friction.")
      .def_readonly("slider_mass", &LegParameters::slider_mass, "The slider's mass (kg; sliders.mass).")
      .def_readonly("bar_mass", &LegParameters::bar_mass, "The bar's mass, a uniform thin rod (kg; bars.mass).")
      .def_readonly("viscous_friction", &LegParameters::viscous_friction,
                    "The slider's viscous friction on its rail (N s/m; rails.viscous_friction).")
      .def_readonly("coulomb_friction", &LegParameters::coulomb_friction,
                    "The slider's Coulomb friction on its rail (N; rails.coulomb_friction).");
  py::class_<PayloadParameters>(m, "PayloadParameters", "A point mass on the platform (kg; mm, platform frame).")
      .def_readonly("mass", &PayloadParameters::mass, "The payload's mass (kg; payload.mass).")
      .def_readonly("position", &PayloadParameters::position_P,
                    "Where it is on the platform (platform frame, mm; payload.position).");
  py::class_<DriveParameters>(m, "DriveParameters", "The motors' drives: drives.* (screw_lead None: no drive).")
      .def_readonly("screw_lead", &DriveParameters::screw_lead,
                    "The ball screw's lead (mm per turn; drives.screw_lead), or None: no drive.")
      .def_readonly("efficiency", &DriveParameters::efficiency,
                    "The screw's efficiency, unitless in (0, 1] (drives.efficiency).")
      .def_readonly("rotor_inertia", &DriveParameters::rotor_inertia,
                    "The motor rotor's inertia (kg m^2; drives.rotor_inertia).")
      .def_readonly("gear_ratio", &DriveParameters::gear_ratio,
                    "Motor turns per screw turn, unitless (drives.gear_ratio).");
  py::class_<LimitParameters>(m, "LimitParameters",
                              "What the machine allows (None: not checked): actuators.*, joints.*, bars.diameter, "
                              "rails.diameter, max_condition_number.")
      .def_readonly("max_slider_speed", &LimitParameters::max_slider_speed,
                    "The sliders' top speed (mm/s; actuators.max_speed), or None.")
      .def_readonly("max_slider_acceleration", &LimitParameters::max_slider_acceleration,
                    "The sliders' top acceleration (mm/s^2; actuators.max_acceleration), or None.")
      .def_readonly("max_force", &LimitParameters::max_force,
                    "The largest actuator force (N; actuators.max_force), or None.")
      .def_readonly("slider_max_angle", &LimitParameters::slider_max_angle,
                    "The slider joints' largest bar angle (rad; joints.slider_max_angle), or None.")
      .def_readonly("platform_max_angle", &LimitParameters::platform_max_angle,
                    "The platform joints' largest bar angle (rad; joints.platform_max_angle), or None.")
      .def_readonly("bar_diameter", &LimitParameters::bar_diameter,
                    "The bars' diameter for collisions (mm; bars.diameter), or None.")
      .def_readonly("rail_diameter", &LimitParameters::rail_diameter,
                    "The rails' diameter for collisions (mm; rails.diameter), or None.")
      .def_readonly("max_condition_number", &LimitParameters::max_condition_number,
                    "The largest scaled condition number allowed, unitless (max_condition_number), or None.");
  py::class_<RobotParameters>(m, "RobotParameters", "The robot's parameters (mm, kg, m/s^2), read-only.")
      .def_readonly("base_radius", &RobotParameters::base_radius,
                    "R_b, the base hexagon's circumradius (mm; base_radius).")
      .def_readonly("rail_offset", &RobotParameters::rail_offset,
                    "d, each rail's offset from its hexagon vertex (mm; rail_offset).")
      .def_readonly("rail_bottom", &RobotParameters::rail_bottom,
                    "The rails' lower end above the floor (mm; rail_bottom).")
      .def_readonly("rail_length", &RobotParameters::rail_length, "The rails' length (mm; rail_length).")
      .def_readonly("bar_length", &RobotParameters::bar_length, "l, the bars' length (mm; bar_length).")
      .def_readonly("gravity", &RobotParameters::gravity, "g (m/s^2; gravity).")
      .def_readonly("platform", &RobotParameters::platform, "The platform: a PlatformParameters (mm, kg).")
      .def_readonly("ball", &RobotParameters::ball, "The ball: a BallParameters (mm, kg).")
      .def_readonly("legs", &RobotParameters::legs,
                    "The six legs' masses and friction: LegParameters (kg, N s/m, N), leg 1 first.")
      .def_readonly("payload", &RobotParameters::payload, "A PayloadParameters (kg, mm), or None: no payload.")
      .def_readonly("drives", &RobotParameters::drives, "The motors' drives: a DriveParameters (mm, kg m^2).")
      .def_readonly("limits", &RobotParameters::limits,
                    "What the machine allows: a LimitParameters (mm/s, mm/s^2, N, rad, mm).");

  py::class_<Leg>(m, "Leg", R"(One leg of the machine as built (docs/model.md "The machine as built"), read-only:
the robot file's legs where they give a value, the symmetric robot's where not.)")
      .def_readonly("rail_point", &Leg::rail_point_W, "P_i, the rail axis' lower end (world frame, mm).")
      .def_readonly("rail_direction", &Leg::rail_direction_W, "a_i, the rail's upward unit direction.")
      .def_readonly("bar_length", &Leg::bar_length, "l_i, the bar's length (mm).")
      .def_readonly("platform_joint", &Leg::joint_P, "B'_i, the platform joint (platform frame, mm).")
      .def_readonly("encoder_offset", &Leg::encoder_offset, "o_i, the slider's reading minus its true position (mm).")
      .def_property_readonly(
          "slider_mass", [](const Leg& l) { return l.dynamics.slider_mass; }, "The slider's mass (kg).")
      .def_property_readonly(
          "bar_mass", [](const Leg& l) { return l.dynamics.bar_mass; }, "The bar's mass, a uniform thin rod (kg).")
      .def_property_readonly(
          "viscous_friction", [](const Leg& l) { return l.dynamics.viscous_friction; },
          "The slider's viscous friction on its rail (N s/m).")
      .def_property_readonly(
          "coulomb_friction", [](const Leg& l) { return l.dynamics.coulomb_friction; },
          "The slider's Coulomb friction on its rail (N).")
      .def_readonly("lowest_reading", &Leg::lowest_reading,
                    "The slider's reading at the rail's lower end, P_i,z + o_i (mm).")
      .def_readonly("highest_reading", &Leg::highest_reading,
                    "The slider's reading at the rail's upper end, P_i,z + o_i + rail_length (mm).")
      .def("__repr__", [](const Leg& l) {
        const auto vector = [](const Vector3& v) {
          return "[" + io::shortest(v.x()) + ", " + io::shortest(v.y()) + ", " + io::shortest(v.z()) + "]";
        };
        return "hexaglide.Leg(rail_point=" + vector(l.rail_point_W) + ", rail_direction=" + vector(l.rail_direction_W) +
               ", bar_length=" + io::shortest(l.bar_length) + ", platform_joint=" + vector(l.joint_P) +
               ", encoder_offset=" + io::shortest(l.encoder_offset) +
               ", slider_mass=" + io::shortest(l.dynamics.slider_mass) +
               ", bar_mass=" + io::shortest(l.dynamics.bar_mass) +
               ", viscous_friction=" + io::shortest(l.dynamics.viscous_friction) +
               ", coulomb_friction=" + io::shortest(l.dynamics.coulomb_friction) + ")";
      });

  py::class_<Robot>(m, "Robot", R"(The Hexaglide: its parameters, one immutable value, and the points derived from them.

Robot() is the thesis' robot; Robot(bar_length=1100, platform={'mass': 4}) the thesis' robot
with the robot file's keys given (docs/interface.md "Robot parameters"), as Robot.from_dict
takes them; Robot.from_file(path) reads a robot file. Every key is optional and defaults to the
thesis' value. Lengths are mm, masses kg, gravity m/s^2.)")
      .def(py::init([](const py::kwargs& keys) {
             return keys.empty() ? Robot() : robot_from(io::robot_parameters_from_json(json_of(keys, ""), "Robot()"));
           }),
           "The thesis' robot, with any robot-file key given as a keyword: Robot(bar_length=1100).\n"
           "ValueError names the key that is wrong (unknown, not a number, or making no robot).")
      .def_static(
          "from_file", [](const std::string& path) { return Robot(io::load_robot_parameters(path)); }, py::arg("path"),
          "The robot of a robot file (JSON). ValueError names the file and the key that is wrong.")
      .def_static(
          "from_dict",
          [](const py::dict& d) { return robot_from(io::robot_parameters_from_json(json_of(d, ""), "robot dict")); },
          py::arg("parameters"),
          "The robot of a dict with the robot file's keys, e.g. {'bar_length': 1100, 'platform': {'mass': 4}}\n"
          "or {'legs': [{}, {}, {'bar_length': 1000.2}, {}, {}, {}]} (each leg's own values).\n"
          "ValueError names the key that is wrong (unknown, not a number, or making no robot).")
      .def_property_readonly("parameters", &Robot::parameters,
                             "The parameters, read-only: a RobotParameters (mm, kg, m/s^2).")
      .def_property_readonly(
          "legs", [](const Robot& r) { return r.legs(); },
          "The six legs as built (Leg: each one's rail, bar, platform joint, encoder offset, masses and "
          "friction), leg 1 first.")
      .def_property_readonly(
          "bar_length", [](const Robot& r) { return r.parameters().bar_length; },
          "l, mm: the symmetric robot's bar, the robot file's key bar_length. A leg with its own "
          "(legs[i].bar_length) does not change it: read robot.legs[i].bar_length for the bar as built.")
      .def_property_readonly("rail_bottom", &Robot::rail_bottom,
                             "Height of the symmetric rails' lower end, the key rail_bottom (mm); a leg's own "
                             "rail starts at robot.legs[i].rail_point.")
      .def_property_readonly("rail_top", &Robot::rail_top,
                             "Height of the symmetric rails' upper end, rail_bottom + rail_length (mm).")
      .def_property_readonly(
          "joint_radius", &Robot::joint_radius,
          "s_2, the platform joints' radius about C (mm): the length that makes rotations unit-free.")
      .def_property_readonly("platform_side", &Robot::platform_side, "Side of the triangular plate, mm.")
      .def_property_readonly(
          "rail_feet", [](const Robot& r) { return points(r.rail_feet_W()); },
          "(6, 3): each leg's rail point P_i, the rail axis' lower end (world frame, mm): the symmetric "
          "feet at z = rail_bottom unless the robot's legs give their own (robot.legs[i].rail_point).")
      .def_property_readonly(
          "joints", [](const Robot& r) { return points(r.joints_P()); },
          "(6, 3): each leg's platform joint B'_i, platform frame (mm): the symmetric ones unless the "
          "robot's legs give their own (robot.legs[i].platform_joint).")
      .def_property_readonly(
          "base_vertices", [](const Robot& r) { return points(r.base_vertices_W()); },
          "(6, 3): the base hexagon's vertices at floor level (mm).")
      .def("__repr__", [](const Robot& r) {
        return "hexaglide.Robot(bar_length=" + io::shortest(r.parameters().bar_length) +
               ", base_radius=" + io::shortest(r.parameters().base_radius) + ", ...)";
      });
}

}  // namespace hexaglide::python
