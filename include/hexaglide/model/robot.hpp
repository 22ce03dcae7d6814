#pragma once
/// The robot model of docs/model.md: parameters (one immutable value) and derived points.
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "hexaglide/model/types.hpp"

namespace hexaglide {

/// Platform dimensions (docs/model.md "Platform"), mm and kg.
struct PlatformParameters {
  /// Circumradius h_1 of the triangular plate; the thesis' (2/3) sqrt(170755.2).
  double circumradius = (2.0 / 3.0) * std::sqrt(170755.2);
  /// Distance from each corner, along a side, to the root of a short bar.
  double short_bar_position = 60.0;
  /// Length of each short bar (in the plate's plane, perpendicular to its side).
  double short_bar_length = 42.33;
  /// Mass of the plate (the thesis gives none).
  double mass = 3.0;
  /// Height of the plate's top face (where a ball rolls) above the joints' plane, in which C
  /// and the joints B'_i lie (docs/interface.md "Robot parameters": `platform.thickness`).
  double thickness = 0.0;
  /// c', the platform's centre of mass in the platform frame (mm; `platform.centre_of_mass`).
  /// Without a value, C: the thesis' plate.
  std::optional<Vector3> centre_of_mass;
  /// The platform's inertia tensor about C in the platform frame (kg m^2; `platform.inertia`,
  /// given as Ixx, Iyy, Izz, Ixy, Ixz, Iyz). Without a value, the thesis' thin plate of `mass`.
  std::optional<Matrix3> inertia;
};

/// The ball that rolls on the platform's top face (docs/ball_model.md; docs/interface.md "Robot
/// parameters": `ball`). The default is a solid steel ball of 40 mm diameter.
struct BallParameters {
  double radius = 20.0;        ///< r, mm
  double mass = 0.263;         ///< m, kg (steel, 7850 kg/m^3, 40 mm diameter)
  double inertia_ratio = 0.4;  ///< k = I / (m r^2): 2/5 a solid ball, 2/3 a thin shell
  double friction = 0.3;       ///< mu: the ball slips when |F_t| > mu N
  /// c_rr: the plate resists rolling with a couple c_rr r N about the ball's centre (the
  /// normal force's lever), so that a free ball on a level plate decelerates at
  /// c_rr g / (1 + k). 0: no rolling resistance.
  double rolling_resistance = 0.0;
};

/// The masses and the friction of the legs (docs/model.md "Dynamics with slider and bar masses,
/// and rail friction"). Every default is 0: the thesis' massless legs and frictionless rails.
struct LegParameters {
  double slider_mass = 0.0;  ///< m_s, kg: each slider, a point mass on its rail (`sliders.mass`)
  double bar_mass = 0.0;     ///< m_b, kg: each long bar, a uniform thin rod (`bars.mass`)
  /// c_v, N s/m: viscous friction of each slider on its rail (`rails.viscous_friction`).
  double viscous_friction = 0.0;
  /// F_c, N: Coulomb friction of each slider on its rail (`rails.coulomb_friction`).
  double coulomb_friction = 0.0;
};

/// One leg's own geometry and dynamics, as a robot file's `legs` gives them (docs/model.md "The
/// machine as built"; docs/interface.md "Robot parameters"). A field without a value keeps the
/// symmetric robot's.
struct LegOverrides {
  std::optional<Vector3> rail_point;       ///< P_i: a point of the rail's axis, its lower end (world, mm)
  std::optional<Vector3> rail_direction;   ///< a_i: the rail's upward direction, any length, positive z
  std::optional<double> bar_length;        ///< l_i, mm
  std::optional<Vector3> platform_joint;   ///< B'_i, platform frame, mm
  std::optional<double> encoder_offset;    ///< o_i, mm: the slider's reading minus its true position
  std::optional<double> slider_mass;       ///< kg
  std::optional<double> bar_mass;          ///< kg
  std::optional<double> viscous_friction;  ///< N s/m
  std::optional<double> coulomb_friction;  ///< N

  bool operator==(const LegOverrides&) const = default;
};

/// A point mass carried by the platform (`payload`): a tool, a camera, the ball at rest.
struct PayloadParameters {
  double mass = 0.0;                     ///< kg
  Vector3 position_P = Vector3::Zero();  ///< platform frame, mm; (x, y) inside the triangle
};

/// The drive of each actuator (`drives`): a motor turning a screw through a gear (docs/model.md
/// "Motors"). Without a lead there is no drive, and `id` reports no motor figures.
struct DriveParameters {
  std::optional<double> screw_lead;  ///< mm of slider travel per revolution of the screw (2 pi r: a belt or rack)
  double efficiency = 1.0;           ///< eta in (0, 1]: of the screw and gear, both ways
  double rotor_inertia = 0.0;        ///< J_r, kg m^2: the motor's rotor (and anything on its shaft)
  double gear_ratio = 1.0;           ///< motor revolutions per screw revolution
};

/// What the machine allows (docs/interface.md "Robot parameters": `actuators`, `joints`,
/// `bars.diameter`, `rails.diameter`, `max_condition_number`; docs/model.md "Joints and
/// collisions"). A limit without a value, or a diameter of 0, is not checked.
struct LimitParameters {
  std::optional<double> max_slider_speed;         ///< mm/s (`actuators.max_speed`)
  std::optional<double> max_slider_acceleration;  ///< mm/s^2 (`actuators.max_acceleration`)
  std::optional<double> max_force;                ///< N, of |tau_i| (`actuators.max_force`)
  /// N m, of each motor's torque with its rotor's inertia (`drives.max_torque`; needs a drive:
  /// drives.screw_lead).
  std::optional<double> max_motor_torque;
  std::optional<double> slider_max_angle;    ///< rad, the spherical joint on the slider
  std::optional<double> platform_max_angle;  ///< rad, the cardan joint on the platform
  double bar_diameter = 0.0;                 ///< mm (`bars.diameter`)
  double rail_diameter = 0.0;                ///< mm (`rails.diameter`)
  /// Above this condition number of the scaled Phi_q a pose is too near a direct singularity:
  /// `jacobian` warns, `workspace` counts it (jacobian.hpp's kNearDirectSingularityCondition is
  /// this default; why 100: there).
  double max_condition_number = 100.0;

  /// Whether a limit of the motion is set (slider speed, acceleration, force or motor torque):
  /// those the inverse dynamics gives and the retiming retimes within.
  bool limits_motion() const { return max_slider_speed || max_slider_acceleration || max_force || max_motor_torque; }
};

/// Robot parameters with the thesis' defaults (docs/interface.md "Robot parameters"), mm, kg, m/s^2.
struct RobotParameters {
  double base_radius = 959.0;   ///< circumradius r_b of the base hexagon
  double rail_offset = 354.7;   ///< x_g: rail distance from its hexagon vertex along the side
  double rail_bottom = 300.0;   ///< z_g: height of the rails' lower end
  double rail_length = 1500.0;  ///< h_g: rail length (an assumption: the thesis gives none)
  double bar_length = 1000.0;   ///< l: length of the six long bars
  PlatformParameters platform;
  BallParameters ball;
  double gravity = 9.81;  ///< magnitude of g, m/s^2, pointing down (-z)
  LegParameters legs;
  PayloadParameters payload;
  DriveParameters drives;
  LimitParameters limits;
  /// Each leg's own values (`legs`, leg 1 first); by default none: the symmetric robot.
  std::array<LegOverrides, kLegs> leg_overrides{};
};

/// What is wrong with a parameter set: the JSON key (dotted, e.g. "platform.mass") and why.
struct ParameterError {
  std::string key;
  std::string message;
};

/// The first reason why `p` makes no robot (a non-finite or non-positive length, rails off
/// their hexagon side, short bars off the triangle, a platform wider than the base; a ball
/// with a non-positive radius or mass, an impossible inertia ratio, or larger than the plate:
/// its radius must be less than the triangle's inradius; a negative mass or friction, a
/// payload whose (x, y) lies outside the triangle, a lead that is not positive, an efficiency
/// outside (0, 1], a negative rotor inertia or a gear ratio that is not positive; a limit that
/// is not positive, a joint angle above pi, a negative diameter, a condition-number limit not
/// above 1), or nothing when it makes one.
std::optional<ParameterError> find_parameter_error(const RobotParameters& p);

/// One leg of the machine as built, resolved: the robot file's `legs` where they give a value,
/// the symmetric robot's where not (docs/model.md "The machine as built").
struct Leg {
  Vector3 rail_point_W;         ///< P_i: the rail axis' lower end (world, mm)
  Vector3 rail_direction_W;     ///< a_i: the rail's upward unit direction
  double bar_length = 0.0;      ///< l_i, mm
  Vector3 joint_P;              ///< B'_i: the platform joint (platform frame, mm)
  double encoder_offset = 0.0;  ///< o_i, mm: the slider's reading minus its true position
  /// The readings of a slider at the rail's ends: P_i,z + o_i and P_i,z + o_i + h_g (mm).
  double lowest_reading = 0.0;
  double highest_reading = 0.0;
  /// True when the rail is exactly vertical, a_i = (0, 0, 1): IK and the Jacobian then take the
  /// thesis' shorter formulas.
  bool vertical = true;
  LegParameters dynamics;  ///< this leg's slider and bar masses and its rail's friction

  /// True when a reading z (mm) puts the slider on its rail (inclusive, docs/model.md
  /// "Workspace for a fixed orientation", bound 2).
  bool on_rail(double z) const { return z >= lowest_reading && z <= highest_reading; }
  /// The slider's joint centre S_i = P_i + (z - o_i - P_i,z) a_i at reading z (world, mm),
  /// written so that a vertical rail gives (P_x, P_y, z - o_i) to the last bit.
  Vector3 slider_point_W(double z) const {
    const double travel = z - encoder_offset - rail_point_W.z();
    return Vector3(rail_point_W.x() + travel * rail_direction_W.x(), rail_point_W.y() + travel * rail_direction_W.y(),
                   (z - encoder_offset) + travel * (rail_direction_W.z() - 1.0));
  }
};

/// The robot: its parameters and the points derived from them, computed once.
/// Immutable and cheap to copy; every kinematic and dynamic function takes it by const&.
/// Frames: W is the world (origin at floor level in the base centre, z up), P the platform
/// (origin at the centroid C, z normal to the plate).
class Robot {
 public:
  /// The thesis' robot.
  Robot();
  /// Throws std::invalid_argument with the message of find_parameter_error when `p` makes no robot.
  explicit Robot(const RobotParameters& p);

  const RobotParameters& parameters() const { return parameters_; }

  /// Each leg as built (its own geometry, masses and friction), leg 1 at [0].
  const std::array<Leg, kLegs>& legs() const { return legs_; }
  const Leg& leg(int i) const { return legs_[static_cast<std::size_t>(i)]; }

  /// Base hexagon vertices V_i at floor level (docs/model.md), i = 1..6 stored at [i-1].
  const std::array<Vector3, kLegs>& base_vertices_W() const { return p_WV_; }
  /// The rails' lower ends P_i (by default the symmetric feet G_i at z = rail_bottom).
  const std::array<Vector3, kLegs>& rail_feet_W() const { return p_WG_; }
  /// Platform joints B'_i (by default the ends of the short bars), platform frame.
  const std::array<Vector3, kLegs>& joints_P() const { return p_PB_; }
  /// Roots of the short bars on the triangle's sides, platform frame.
  const std::array<Vector3, kLegs>& short_bar_roots_P() const { return p_PR_; }
  /// Triangle corners at 0, 120, 240 deg, platform frame.
  const std::array<Vector3, 3>& corners_P() const { return p_PK_; }

  /// The base structure's floor and the symmetric rails' ends (`rail_bottom`, `rail_bottom +
  /// rail_length`): the base prism's top is rail_top. A leg's own rail ends are its Leg's.
  double rail_bottom() const { return parameters_.rail_bottom; }
  double rail_top() const { return parameters_.rail_bottom + parameters_.rail_length; }
  /// l_i of leg i (0..5), mm.
  double bar_length(int i) const { return legs_[static_cast<std::size_t>(i)].bar_length; }
  /// The longest of the six bars, mm: for bounds that hold for every leg.
  double longest_bar_length() const { return longest_bar_; }
  /// Side b = sqrt(3) h_1 of the triangular plate.
  double platform_side() const;
  /// Radius s_2 of the platform joints about C: the length used to make rotations unit-free.
  double joint_radius() const { return joint_radius_; }

  /// True when every rail is exactly vertical, a_i = (0, 0, 1).
  bool has_vertical_rails() const { return vertical_rails_; }
  /// True when every leg's geometry (rail point and direction, bar length, platform joint,
  /// encoder offset) is exactly the symmetric robot's, whether or not the file spells it out.
  bool has_symmetric_legs() const { return symmetric_legs_; }
  /// True when anything but the platform has mass: the dynamics then need the whole
  /// mechanism's mass matrix (mechanism_dynamics.hpp), not the platform's Newton-Euler alone.
  bool has_leg_or_payload_mass() const;
  /// True when a rail has friction.
  bool has_rail_friction() const;

 private:
  RobotParameters parameters_;
  std::array<Leg, kLegs> legs_;
  std::array<Vector3, kLegs> p_WV_;
  std::array<Vector3, kLegs> p_WG_;
  std::array<Vector3, kLegs> p_PB_;
  std::array<Vector3, kLegs> p_PR_;
  std::array<Vector3, 3> p_PK_;
  double joint_radius_ = 0.0;
  double longest_bar_ = 0.0;
  bool vertical_rails_ = true;
  bool symmetric_legs_ = true;
};

}  // namespace hexaglide
