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

  /// True when anything but the platform has mass: the dynamics then need the whole
  /// mechanism's mass matrix (mechanism_dynamics.hpp), not the platform's Newton-Euler alone.
  bool has_leg_or_payload_mass() const {
    return legs.slider_mass != 0.0 || legs.bar_mass != 0.0 || payload.mass != 0.0;
  }
  /// True when the rails have friction.
  bool has_rail_friction() const { return legs.viscous_friction != 0.0 || legs.coulomb_friction != 0.0; }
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

  /// Base hexagon vertices V_i at floor level (docs/model.md), i = 1..6 stored at [i-1].
  const std::array<Vector3, kLegs>& base_vertices_W() const { return p_WV_; }
  /// Foot G_i of rail i at z = rail_bottom; the rail is the vertical segment above it.
  const std::array<Vector3, kLegs>& rail_feet_W() const { return p_WG_; }
  /// Platform joints B'_i (ends of the short bars), platform frame.
  const std::array<Vector3, kLegs>& joints_P() const { return p_PB_; }
  /// Roots of the short bars on the triangle's sides, platform frame.
  const std::array<Vector3, kLegs>& short_bar_roots_P() const { return p_PR_; }
  /// Triangle corners at 0, 120, 240 deg, platform frame.
  const std::array<Vector3, 3>& corners_P() const { return p_PK_; }

  double rail_bottom() const { return parameters_.rail_bottom; }
  double rail_top() const { return parameters_.rail_bottom + parameters_.rail_length; }
  /// True when a slider height z (mm) lies on the rail: rail_bottom <= z <= rail_top
  /// (docs/model.md "Workspace for a fixed orientation", bound 2, inclusive).
  bool on_rail(double z) const { return z >= rail_bottom() && z <= rail_top(); }
  double bar_length() const { return parameters_.bar_length; }
  /// Side b = sqrt(3) h_1 of the triangular plate.
  double platform_side() const;
  /// Radius s_2 of the platform joints about C: the length used to make rotations unit-free.
  double joint_radius() const { return joint_radius_; }

 private:
  RobotParameters parameters_;
  std::array<Vector3, kLegs> p_WV_;
  std::array<Vector3, kLegs> p_WG_;
  std::array<Vector3, kLegs> p_PB_;
  std::array<Vector3, kLegs> p_PR_;
  std::array<Vector3, 3> p_PK_;
  double joint_radius_ = 0.0;
};

}  // namespace hexaglide
