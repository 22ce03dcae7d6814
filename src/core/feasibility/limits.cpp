#include "hexaglide/feasibility/limits.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hexaglide/dynamics/drive.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/clearances.hpp"
#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide {
namespace {

/// A lower bound (a distance) as a use: bound over value, so that 1 is the limit as for the
/// upper bounds; capped where the axes touch (value 0), so that the figure stays finite.
double lower_bound_use(double value, double bound) {
  constexpr double kTouching = 1e6;
  return value * kTouching > bound ? bound / value : kTouching;
}

/// Per-leg figures against one bound: the largest use, and the legs past it (or the one
/// nearest when none is).
LimitUse per_leg_use(Limit limit, const Vector6& value, double bound) {
  LimitUse u;
  u.bound = bound;
  int nearest = 0;
  for (int i = 1; i < kLegs; ++i)
    if (value[i] > value[nearest]) nearest = i;
  u.value = value[nearest];
  u.use = u.value / bound;
  for (int i = 0; i < kLegs; ++i)
    if (exceeds(limit, value[i] / bound)) u.legs.add(i + 1);
  if (u.legs.count == 0) u.legs.add(nearest + 1);
  return u;
}

/// The same with each leg its own bound (docs/model.md "The machine as built"); the one bound of
/// a symmetric robot is judged as above, to the last bit.
LimitUse per_leg_use(Limit limit, const Vector6& value, const Vector6& bound) {
  if ((bound.array() == bound[0]).all()) return per_leg_use(limit, value, bound[0]);
  LimitUse u;
  int nearest = 0;
  for (int i = 1; i < kLegs; ++i)
    if (value[i] / bound[i] > value[nearest] / bound[nearest]) nearest = i;
  u.value = value[nearest];
  u.bound = bound[nearest];
  u.use = u.value / u.bound;
  for (int i = 0; i < kLegs; ++i)
    if (exceeds(limit, value[i] / bound[i])) u.legs.add(i + 1);
  if (u.legs.count == 0) u.legs.add(nearest + 1);
  return u;
}

/// The legs of platform point k (platform_point): its own leg, or the two of a corner.
Legs point_legs(int k) {
  const PlatformPoint p = platform_point(k);
  Legs legs;
  if (p.kind == PlatformPointKind::corner) {
    legs.add(2 * p.index + 1);
    legs.add(2 * p.index + 2);
  } else {
    legs.add(p.index + 1);
  }
  return legs;
}

}  // namespace

std::string_view limit_name(Limit limit) {
  switch (limit) {
    case Limit::reach: return "reach";
    case Limit::rail: return "rail";
    case Limit::prism: return "prism";
    case Limit::floor: return "floor";
    case Limit::condition: return "condition";
    case Limit::slider_speed: return "slider_speed";
    case Limit::slider_acceleration: return "slider_acceleration";
    case Limit::force: return "force";
    case Limit::slider_joint_angle: return "slider_joint_angle";
    case Limit::platform_joint_angle: return "platform_joint_angle";
    case Limit::bar_bar_distance: return "bar_bar_distance";
    case Limit::bar_rail_distance: return "bar_rail_distance";
    case Limit::motor_torque: return "motor_torque";
  }
  return "unknown";
}

std::string_view limit_unit(Limit limit) {
  switch (limit) {
    case Limit::condition: return "";
    case Limit::slider_speed: return "mm/s";
    case Limit::slider_acceleration: return "mm/s^2";
    case Limit::force: return "N";
    case Limit::motor_torque: return "N m";
    case Limit::slider_joint_angle:
    case Limit::platform_joint_angle: return "rad";
    default: return "mm";
  }
}

CheckedLimits checked_limits(const Robot& robot) {
  const LimitParameters& l = robot.parameters().limits;
  CheckedLimits c{};
  for (Limit always : {Limit::reach, Limit::rail, Limit::prism, Limit::floor, Limit::condition})
    c[static_cast<std::size_t>(always)] = true;
  c[static_cast<std::size_t>(Limit::slider_speed)] = l.max_slider_speed.has_value();
  c[static_cast<std::size_t>(Limit::slider_acceleration)] = l.max_slider_acceleration.has_value();
  c[static_cast<std::size_t>(Limit::force)] = l.max_force.has_value();
  c[static_cast<std::size_t>(Limit::motor_torque)] = l.max_motor_torque.has_value();
  c[static_cast<std::size_t>(Limit::slider_joint_angle)] = l.slider_max_angle.has_value();
  c[static_cast<std::size_t>(Limit::platform_joint_angle)] = l.platform_max_angle.has_value();
  c[static_cast<std::size_t>(Limit::bar_bar_distance)] = l.bar_diameter > 0.0;
  c[static_cast<std::size_t>(Limit::bar_rail_distance)] = l.bar_diameter > 0.0 && l.rail_diameter > 0.0;
  return c;
}

LimitEvaluator::LimitEvaluator(const Robot& robot)
    : robot_(robot), checked_(checked_limits(robot)), axes_(joint_axes(robot)) {}

LimitUses LimitEvaluator::pose_uses(const Pose& q) const {
  IkResult ik;
  return pose_uses(q, q.allFinite() ? platform_rotation(q) : Matrix3::Identity(), ik);
}

LimitUses LimitEvaluator::pose_uses(const Pose& q, const Matrix3& R_WP, IkResult& ik) const {
  const Robot& robot = robot_;
  const LimitParameters& limits = robot.parameters().limits;
  const auto at = [](LimitUses& u, Limit l) -> LimitUse& { return u[static_cast<std::size_t>(l)]; };
  LimitUses u;
  if (!q.allFinite()) {
    ik = inverse_kinematics(robot, q);  // every leg's fault non_finite_pose
    return u;
  }
  ik = inverse_kinematics(robot, q.head<3>(), R_WP);

  // docs/model.md "Workspace for a fixed orientation", conditions 1-4, as check_pose applies them.
  // The joint's distance from the rail's axis against the bar's length, and the reading's from
  // the rail's middle against half the rail (each leg its own, docs/model.md "The machine as built").
  Vector6 reach, length, from_middle;
  for (int i = 0; i < kLegs; ++i) {
    const Leg& leg = robot.leg(i);
    const double l = leg.bar_length;
    length[i] = l;
    reach[i] = std::sqrt(std::max(0.0, l * l - ik.radicand[i]));
    from_middle[i] = std::abs(ik.z[i] - 0.5 * (leg.lowest_reading + leg.highest_reading));
  }
  at(u, Limit::reach) = per_leg_use(Limit::reach, reach, length);
  if (!ik.intersects()) return u;

  LimitUse& rail = at(u, Limit::rail);
  rail = per_leg_use(Limit::rail, from_middle, 0.5 * robot.parameters().rail_length);

  const std::array<Vector3, kPlatformPoints> points_P = platform_points_P(robot);
  const double apothem = robot.parameters().base_radius * std::cos(std::numbers::pi / 6.0), top = robot.rail_top();
  LimitUse& prism = at(u, Limit::prism);
  LimitUse& floor = at(u, Limit::floor);
  prism.use = floor.use = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < kPlatformPoints; ++k) {
    const Vector3 p = ik.p_WC + R_WP * points_P[static_cast<std::size_t>(k)];
    const double sides = 1.0 + outside_base_hexagon(robot, p) / apothem, height = p.z() / top;
    if (sides > prism.use) prism = {sides, apothem * sides, apothem, point_legs(k)};
    if (height > prism.use) prism = {height, p.z(), top, point_legs(k)};
    // The floor is a lower bound at 0: its use is the share of the prism's height below the point.
    const double below = 1.0 - p.z() / top;
    if (below > floor.use) floor = {below, p.z(), 0.0, point_legs(k)};
  }

  LimitUse& condition = at(u, Limit::condition);
  condition.bound = limits.max_condition_number;
  condition.value = phi_q_condition_number(robot, ik);
  condition.use = condition.value / condition.bound;

  if (checked_[static_cast<std::size_t>(Limit::slider_joint_angle)] ||
      checked_[static_cast<std::size_t>(Limit::platform_joint_angle)]) {
    const JointAngles angles = joint_angles(robot, ik, R_WP, axes_);
    if (limits.slider_max_angle)
      at(u, Limit::slider_joint_angle) =
          per_leg_use(Limit::slider_joint_angle, angles.slider, *limits.slider_max_angle);
    if (limits.platform_max_angle)
      at(u, Limit::platform_joint_angle) =
          per_leg_use(Limit::platform_joint_angle, angles.platform, *limits.platform_max_angle);
  }

  if (checked_[static_cast<std::size_t>(Limit::bar_bar_distance)]) {
    const Clearances c = clearances(robot, ik);
    const auto pair_use = [](const ClosestPair& pair, double bound) {
      LimitUse p{lower_bound_use(pair.distance, bound), pair.distance, bound, {}};
      p.legs.add(pair.first);
      p.legs.add(pair.second);
      return p;
    };
    at(u, Limit::bar_bar_distance) = pair_use(c.bar_bar, limits.bar_diameter);
    if (checked_[static_cast<std::size_t>(Limit::bar_rail_distance)])
      at(u, Limit::bar_rail_distance) = pair_use(c.bar_rail, 0.5 * (limits.bar_diameter + limits.rail_diameter));
  }
  return u;
}

LimitUses LimitEvaluator::uses(const Pose& q, const Vector6& twist, const Vector6& acceleration) const {
  return uses(q, q.allFinite() ? platform_rotation(q) : Matrix3::Identity(), twist, acceleration);
}

LimitUses LimitEvaluator::uses(const Pose& q, const Matrix3& R_WP, const Vector6& twist,
                               const Vector6& acceleration) const {
  IkResult ik;
  LimitUses u = pose_uses(q, R_WP, ik);
  const LimitParameters& limits = robot_.parameters().limits;
  if (!ik.intersects() || !limits.limits_motion()) return u;
  // The one inverse dynamics (id's): where it has no answer (a horizontal bar, a direct
  // singularity) these stay NaN and the condition number says why.
  const std::optional<ActuatorLoads> loads = actuator_loads(robot_, q.position(), R_WP, twist, acceleration);
  if (!loads) return u;
  const auto at = [&u](Limit l) -> LimitUse& { return u[static_cast<std::size_t>(l)]; };
  if (limits.max_slider_speed)
    at(Limit::slider_speed) =
        per_leg_use(Limit::slider_speed, loads->slider_velocity.cwiseAbs(), *limits.max_slider_speed);
  if (limits.max_slider_acceleration)
    at(Limit::slider_acceleration) =
        per_leg_use(Limit::slider_acceleration, loads->slider_acceleration.cwiseAbs(), *limits.max_slider_acceleration);
  if (limits.max_force) at(Limit::force) = per_leg_use(Limit::force, loads->forces.cwiseAbs(), *limits.max_force);
  if (limits.max_motor_torque) {
    Vector6 torque;
    for (int i = 0; i < kLegs; ++i)
      torque[i] = std::abs(motor_load(robot_.parameters().drives, loads->forces[i], loads->slider_velocity[i],
                                      loads->slider_acceleration[i])
                               .torque);
    at(Limit::motor_torque) = per_leg_use(Limit::motor_torque, torque, *limits.max_motor_torque);
  }
  return u;
}

}  // namespace hexaglide
