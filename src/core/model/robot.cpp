#include "hexaglide/model/robot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>

#include <Eigen/Eigenvalues>

#include "model/message_text.hpp"

namespace hexaglide {

namespace detail {

std::string short_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string count_text(double value) {
  if (!(std::abs(value) < 1e15)) return short_text(value);
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", value);
  return text;
}

}  // namespace detail

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
/// The largest angle of a rail from vertical (docs/model.md "The machine as built").
constexpr double kMaxRailTilt = 0.2;

std::optional<ParameterError> require_positive(const char* key, double value) {
  if (!std::isfinite(value)) return ParameterError{key, "must be a finite number"};
  if (value <= 0.0) return ParameterError{key, "must be positive"};
  return std::nullopt;
}

using detail::short_text;

Vector3 planar(double radius, double angle) { return Vector3(radius * std::cos(angle), radius * std::sin(angle), 0.0); }

/// Base vertices V_i and rail feet G_i (docs/model.md "Base and rails").
void base_points(const RobotParameters& p, std::array<Vector3, kLegs>& p_WV, std::array<Vector3, kLegs>& p_WG) {
  // V_i = r_b (cos t_i, sin t_i, 0), t_i = 60 i - 90 deg (thesis eq. 3.7).
  for (int i = 1; i <= kLegs; ++i) p_WV[i - 1] = planar(p.base_radius, (60.0 * i - 90.0) * kDeg);
  // Rail i stands x_g from V_i towards V_(i-1) (odd i) or V_(i+1) (even i).
  for (int i = 1; i <= kLegs; ++i) {
    const Vector3& v = p_WV[i - 1];
    const Vector3& towards = (i % 2 == 1) ? p_WV[(i + 4) % kLegs] : p_WV[i % kLegs];
    p_WG[i - 1] = v + p.rail_offset * (towards - v).normalized();
    p_WG[i - 1].z() = p.rail_bottom;
  }
}

/// Triangle corners, short-bar roots and joints B'_i in the platform frame (docs/model.md
/// "Platform"). Legs (2j+1, 2j+2) share corner j; the odd one's short bar sits on the side
/// towards corner j-1, the even one's towards corner j+1, and sticks out perpendicular to it.
void platform_points(const PlatformParameters& pl, std::array<Vector3, 3>& p_PK, std::array<Vector3, kLegs>& p_PR,
                     std::array<Vector3, kLegs>& p_PB) {
  for (int j = 0; j < 3; ++j) p_PK[j] = planar(pl.circumradius, 120.0 * j * kDeg);
  for (int i = 1; i <= kLegs; ++i) {
    const int j = (i - 1) / 2;
    const Vector3& corner = p_PK[j];
    const Vector3& other = p_PK[(i % 2 == 1) ? (j + 2) % 3 : (j + 1) % 3];
    const Vector3 along = (other - corner).normalized();
    Vector3 outward(along.y(), -along.x(), 0.0);
    if (outward.dot(corner) < 0.0) outward = -outward;
    p_PR[i - 1] = corner + pl.short_bar_position * along;
    p_PB[i - 1] = p_PR[i - 1] + pl.short_bar_length * outward;
  }
}

/// The ball's keys (docs/ball_model.md "Parameters"). Precondition: the platform's are valid.
std::optional<ParameterError> find_ball_error(const RobotParameters& p) {
  const BallParameters& b = p.ball;
  for (const auto& [key, value] : {std::pair{"ball.radius", b.radius},
                                   {"ball.mass", b.mass},
                                   {"ball.inertia_ratio", b.inertia_ratio},
                                   {"ball.friction", b.friction}}) {
    if (auto e = require_positive(key, value)) return e;
  }
  if (!std::isfinite(b.rolling_resistance)) return ParameterError{"ball.rolling_resistance", "must be a finite number"};
  if (b.rolling_resistance < 0.0) return ParameterError{"ball.rolling_resistance", "must not be negative"};
  // I = k m r^2 with all the mass within r: k = 2/3 (a thin shell) at the most.
  if (b.inertia_ratio > 2.0 / 3.0 + 1e-12)
    return ParameterError{"ball.inertia_ratio",
                          "must be at most 2/3 (a thin shell; a solid ball has 2/5): no sphere has more"};
  // The inscribed circle of the equilateral face has half its circumradius.
  const double inradius = p.platform.circumradius / 2.0;
  if (b.radius >= inradius)
    return ParameterError{"ball.radius",
                          "the ball is larger than the plate: its radius must be less than the "
                          "face's inradius (" +
                              detail::short_text(inradius) + " mm)"};
  return std::nullopt;
}

/// The legs', the payload's and the drives' keys (docs/model.md "Dynamics with slider and bar
/// masses, and rail friction", "Motors").
std::optional<ParameterError> find_mechanism_error(const RobotParameters& p) {
  // Upper bounds far beyond any Hexaglide (10 t, a 10 m lead), which keep the dynamics' sums
  // and squares inside double's range.
  for (const auto& [key, value, most] : {std::tuple{"sliders.mass", p.legs.slider_mass, "1e4"},
                                         {"bars.mass", p.legs.bar_mass, "1e4"},
                                         {"rails.viscous_friction", p.legs.viscous_friction, "1e8"},
                                         {"rails.coulomb_friction", p.legs.coulomb_friction, "1e8"},
                                         {"payload.mass", p.payload.mass, "1e4"},
                                         {"drives.rotor_inertia", p.drives.rotor_inertia, "1e4"}}) {
    if (!std::isfinite(value)) return ParameterError{key, "must be a finite number"};
    if (value < 0.0) return ParameterError{key, "must not be negative"};
    if (value > std::stod(most)) return ParameterError{key, std::string("must be at most ") + most};
  }
  const Vector3& at = p.payload.position_P;
  if (!at.allFinite()) return ParameterError{"payload.position", "must be three finite numbers"};
  if (std::abs(at.z()) > p.bar_length)
    return ParameterError{"payload.position", "z must lie within bar_length of the joints' plane (platform frame, mm)"};
  // Inside the triangle of corners h_1 (cos a, sin a) at a = 0, 120, 240 deg: on the inner side
  // of each side, whose outward normals point at 60, 180 and 300 deg, h_1 / 2 from C.
  const double inradius = p.platform.circumradius / 2.0;
  for (const double a : {std::numbers::pi / 3.0, std::numbers::pi, 5.0 * std::numbers::pi / 3.0}) {
    if (at.x() * std::cos(a) + at.y() * std::sin(a) > inradius)
      return ParameterError{"payload.position", "(x, y) must lie on the platform's triangle (platform frame, mm)"};
  }
  if (p.drives.screw_lead) {
    if (auto e = require_positive("drives.screw_lead", *p.drives.screw_lead)) return e;
    if (*p.drives.screw_lead > 1e4) return ParameterError{"drives.screw_lead", "must be at most 1e4 (mm)"};
  }
  if (!(p.drives.efficiency > 0.0 && p.drives.efficiency <= 1.0))
    return ParameterError{"drives.efficiency", "must lie in (0, 1]"};
  if (auto e = require_positive("drives.gear_ratio", p.drives.gear_ratio)) return e;
  if (p.drives.gear_ratio > 1e4) return ParameterError{"drives.gear_ratio", "must be at most 1e4"};
  return std::nullopt;
}

/// The limits' keys (docs/interface.md "Robot parameters").
std::optional<ParameterError> find_limit_error(const LimitParameters& l) {
  for (const auto& [key, value] : {std::pair{"actuators.max_speed", l.max_slider_speed},
                                   {"actuators.max_acceleration", l.max_slider_acceleration},
                                   {"actuators.max_force", l.max_force},
                                   {"drives.max_torque", l.max_motor_torque},
                                   {"joints.slider_max_angle", l.slider_max_angle},
                                   {"joints.platform_max_angle", l.platform_max_angle}}) {
    if (!value) continue;
    if (auto e = require_positive(key, *value)) return e;
  }
  for (const auto& [key, value] : {std::pair{"joints.slider_max_angle", l.slider_max_angle},
                                   {"joints.platform_max_angle", l.platform_max_angle}}) {
    if (value && *value > std::numbers::pi) return ParameterError{key, "must be at most pi (rad)"};
  }
  for (const auto& [key, value] : {std::pair{"bars.diameter", l.bar_diameter}, {"rails.diameter", l.rail_diameter}}) {
    if (!std::isfinite(value)) return ParameterError{key, "must be a finite number"};
    if (value < 0.0) return ParameterError{key, "must not be negative"};
  }
  if (!std::isfinite(l.max_condition_number) || !(l.max_condition_number > 1.0))
    return ParameterError{"max_condition_number", "must be a finite number above 1 (a condition number is at least 1)"};
  return std::nullopt;
}

/// The key of leg i's field, e.g. "legs.3.bar_length" (i = 0..5).
std::string leg_key(int i, const char* field) { return "legs." + std::to_string(i + 1) + "." + field; }

/// The platform's own centre of mass and inertia (docs/interface.md "Robot parameters").
std::optional<ParameterError> find_platform_mass_error(const PlatformParameters& pl) {
  if (pl.centre_of_mass && !pl.centre_of_mass->allFinite())
    return ParameterError{"platform.centre_of_mass", "must be three finite numbers (platform frame, mm)"};
  if (pl.inertia) {
    const Matrix3& I = *pl.inertia;
    if (!I.allFinite()) return ParameterError{"platform.inertia", "must be six finite numbers (kg m^2)"};
    // A tensor of a body: symmetric (it is given so), positive definite, and each principal
    // moment at most the sum of the other two (the triangle inequality of any mass distribution).
    const Eigen::SelfAdjointEigenSolver<Matrix3> eig(I, Eigen::EigenvaluesOnly);
    const Vector3 m = eig.eigenvalues();
    if (!(m[0] > 0.0))
      return ParameterError{"platform.inertia", "is not positive definite (its smallest principal moment is " +
                                                    short_text(m[0]) + " kg m^2)"};
    if (m[2] > (m[0] + m[1]) * (1.0 + 1e-12))
      return ParameterError{"platform.inertia", "has a principal moment (" + short_text(m[2]) +
                                                    " kg m^2) larger than the sum of the other two (" +
                                                    short_text(m[0]) + " + " + short_text(m[1]) + "): no body has it"};
  }
  return std::nullopt;
}

/// The keys of each leg's own values (docs/model.md "The machine as built"). Precondition: the
/// symmetric robot's keys are valid.
std::optional<ParameterError> find_leg_override_error(const RobotParameters& p) {
  for (int i = 0; i < kLegs; ++i) {
    const LegOverrides& o = p.leg_overrides[static_cast<std::size_t>(i)];
    for (const auto& [field, point] : {std::pair{"rail_point", o.rail_point}, {"platform_joint", o.platform_joint}}) {
      if (point && !point->allFinite()) return ParameterError{leg_key(i, field), "must be three finite numbers (mm)"};
    }
    if (o.platform_joint && o.platform_joint->norm() >= p.base_radius * std::sqrt(3.0) / 2.0)
      return ParameterError{leg_key(i, "platform_joint"), "lies outside the base: the platform would be wider than it"};
    if (o.rail_direction) {
      const Vector3& a = *o.rail_direction;
      if (!a.allFinite()) return ParameterError{leg_key(i, "rail_direction"), "must be three finite numbers"};
      if (!(a.z() > 0.0))
        return ParameterError{leg_key(i, "rail_direction"), "must point up (a positive z, got " + short_text(a.z()) +
                                                                "): it is the rail's upward direction"};
      const double tilt = std::atan2(a.head<2>().norm(), a.z());
      if (tilt > kMaxRailTilt)
        return ParameterError{leg_key(i, "rail_direction"), "is " + short_text(tilt) + " rad (" +
                                                                short_text(tilt / kDeg) +
                                                                " deg) from vertical: a rail leans at most 0.2 rad (" +
                                                                short_text(kMaxRailTilt / kDeg) + " deg)"};
    }
    if (o.bar_length) {
      if (auto e = require_positive(leg_key(i, "bar_length").c_str(), *o.bar_length)) return e;
    }
    if (o.encoder_offset) {
      if (!std::isfinite(*o.encoder_offset))
        return ParameterError{leg_key(i, "encoder_offset"), "must be a finite number"};
      if (std::abs(*o.encoder_offset) > p.rail_length)
        return ParameterError{leg_key(i, "encoder_offset"), "must be at most rail_length in size"};
    }
    // The bounds of the group keys (find_mechanism_error).
    for (const auto& [field, value, most] : {std::tuple{"slider_mass", o.slider_mass, "1e4"},
                                             {"bar_mass", o.bar_mass, "1e4"},
                                             {"viscous_friction", o.viscous_friction, "1e8"},
                                             {"coulomb_friction", o.coulomb_friction, "1e8"}}) {
      if (!value) continue;
      if (!std::isfinite(*value)) return ParameterError{leg_key(i, field), "must be a finite number"};
      if (*value < 0.0) return ParameterError{leg_key(i, field), "must not be negative"};
      if (*value > std::stod(most)) return ParameterError{leg_key(i, field), std::string("must be at most ") + most};
    }
  }
  return std::nullopt;
}

/// Each leg resolved: its own values where `p` gives them, the symmetric ones where not.
std::array<Leg, kLegs> resolved_legs(const RobotParameters& p, const std::array<Vector3, kLegs>& feet,
                                     const std::array<Vector3, kLegs>& joints) {
  std::array<Leg, kLegs> legs;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const LegOverrides& o = p.leg_overrides[i];
    Leg& leg = legs[i];
    leg.rail_point_W = o.rail_point.value_or(feet[i]);
    leg.rail_direction_W = o.rail_direction ? o.rail_direction->normalized() : Vector3::UnitZ();
    leg.bar_length = o.bar_length.value_or(p.bar_length);
    leg.joint_P = o.platform_joint.value_or(joints[i]);
    leg.encoder_offset = o.encoder_offset.value_or(0.0);
    leg.vertical = leg.rail_direction_W == Vector3::UnitZ();
    leg.lowest_reading = leg.rail_point_W.z() + leg.encoder_offset;
    leg.highest_reading = leg.rail_point_W.z() + p.rail_length + leg.encoder_offset;
    leg.dynamics.slider_mass = o.slider_mass.value_or(p.legs.slider_mass);
    leg.dynamics.bar_mass = o.bar_mass.value_or(p.legs.bar_mass);
    leg.dynamics.viscous_friction = o.viscous_friction.value_or(p.legs.viscous_friction);
    leg.dynamics.coulomb_friction = o.coulomb_friction.value_or(p.legs.coulomb_friction);
  }
  return legs;
}

}  // namespace

std::optional<ParameterError> find_parameter_error(const RobotParameters& p) {
  const PlatformParameters& pl = p.platform;
  for (const auto& [key, value] : {std::pair{"base_radius", p.base_radius},
                                   {"rail_offset", p.rail_offset},
                                   {"rail_length", p.rail_length},
                                   {"bar_length", p.bar_length},
                                   {"platform.circumradius", pl.circumradius},
                                   {"platform.short_bar_position", pl.short_bar_position},
                                   {"platform.mass", pl.mass}}) {
    if (auto e = require_positive(key, value)) return e;
  }
  for (const auto& [key, value] : {std::pair{"rail_bottom", p.rail_bottom},
                                   {"platform.short_bar_length", pl.short_bar_length},
                                   {"platform.thickness", pl.thickness},
                                   {"gravity", p.gravity}}) {
    if (!std::isfinite(value)) return ParameterError{key, "must be a finite number"};
    if (value < 0.0) return ParameterError{key, "must not be negative"};
  }
  // The hexagon's side equals its circumradius; the two rails of a pair stand on one side.
  if (p.rail_offset >= p.base_radius / 2.0)
    return ParameterError{"rail_offset", "must be less than half the hexagon side (base_radius / 2)"};
  const double side = std::sqrt(3.0) * pl.circumradius;
  if (pl.short_bar_position >= side / 2.0)
    return ParameterError{"platform.short_bar_position",
                          "must be less than half the triangle side (sqrt(3) circumradius / 2)"};
  // Every platform point must fit inside the base hexagon's inscribed circle, and the bars
  // must reach the rails from the centred, level platform.
  std::array<Vector3, 3> corners;
  std::array<Vector3, kLegs> roots, joints;
  platform_points(pl, corners, roots, joints);
  double reach = 0.0;
  for (const Vector3& v : corners) reach = std::max(reach, v.norm());
  for (const Vector3& v : joints) reach = std::max(reach, v.norm());
  if (reach >= p.base_radius * std::sqrt(3.0) / 2.0)
    return ParameterError{"platform.circumradius", "the platform is wider than the base"};
  if (auto e = find_ball_error(p)) return e;
  if (auto e = find_mechanism_error(p)) return e;
  if (auto e = find_limit_error(p.limits)) return e;
  if (p.limits.max_motor_torque && !p.drives.screw_lead)
    return ParameterError{"drives.max_torque", "needs drives.screw_lead: without a lead there is no motor"};
  if (auto e = find_platform_mass_error(pl)) return e;
  if (auto e = find_leg_override_error(p)) return e;
  std::array<Vector3, kLegs> vertices, feet;
  base_points(p, vertices, feet);
  const std::array<Leg, kLegs> legs = resolved_legs(p, feet, joints);
  for (int i = 0; i < kLegs; ++i) {
    // The distance from the centred, level platform's joint to the rail's axis.
    const Leg& leg = legs[static_cast<std::size_t>(i)];
    const Vector3 d = leg.joint_P - leg.rail_point_W;
    const double gap = leg.rail_direction_W.cross(d).norm();
    if (leg.bar_length <= gap) {
      const bool own = p.leg_overrides[static_cast<std::size_t>(i)].bar_length.has_value();
      return ParameterError{
          own ? leg_key(i, "bar_length") : "bar_length",
          "is too short to reach the rails from the centred platform (needs more than " + short_text(gap) + " mm)"};
    }
  }
  return std::nullopt;
}

Robot::Robot() : Robot(RobotParameters{}) {}

Robot::Robot(const RobotParameters& p) : parameters_(p) {
  if (auto e = find_parameter_error(p)) throw std::invalid_argument(e->key + ": " + e->message);

  std::array<Vector3, kLegs> feet, joints;
  base_points(p, p_WV_, feet);
  platform_points(p.platform, p_PK_, p_PR_, joints);
  // s_2 stays the symmetric joints' radius: a length that makes rotations unit-free, the same
  // for a machine as built as for its drawing.
  joint_radius_ = joints[0].norm();
  legs_ = resolved_legs(p, feet, joints);
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    const Leg& leg = legs_[i];
    p_WG_[i] = leg.rail_point_W;
    p_PB_[i] = leg.joint_P;
    longest_bar_ = std::max(longest_bar_, leg.bar_length);
    vertical_rails_ = vertical_rails_ && leg.vertical;
    symmetric_legs_ = symmetric_legs_ && leg.rail_point_W == feet[i] && leg.rail_direction_W == Vector3::UnitZ() &&
                      leg.bar_length == p.bar_length && leg.joint_P == joints[i] && leg.encoder_offset == 0.0;
  }
}

bool Robot::has_leg_or_payload_mass() const {
  return parameters_.payload.mass != 0.0 || std::any_of(legs_.begin(), legs_.end(), [](const Leg& leg) {
           return leg.dynamics.slider_mass != 0.0 || leg.dynamics.bar_mass != 0.0;
         });
}

bool Robot::has_rail_friction() const {
  return std::any_of(legs_.begin(), legs_.end(), [](const Leg& leg) {
    return leg.dynamics.viscous_friction != 0.0 || leg.dynamics.coulomb_friction != 0.0;
  });
}

double Robot::platform_side() const { return std::sqrt(3.0) * parameters_.platform.circumradius; }

}  // namespace hexaglide
