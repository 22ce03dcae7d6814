#pragma once
/// Every limit of the robot at one instant of a motion, as a "use": the value over its bound,
/// so that 1 is the limit (docs/model.md "Feasibility of a trajectory"). The feasibility check
/// (trajectory_check.hpp) and the retiming (retime.hpp) judge a motion by these, and each
/// figure comes from the function the other commands use: check_pose's conditions,
/// the scaled Phi_q's condition number, actuator_loads, joint_angles and clearances.
#include <array>
#include <cstdint>
#include <limits>
#include <string_view>

#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"
#include "hexaglide/workspace/joint_angles.hpp"

namespace hexaglide {

/// The limits, in the order a first violation is named when several start at once.
enum class Limit : std::uint8_t {
  reach,                 ///< a bar reaches its rail: horizontal distance B_i to rail over l
  rail,                  ///< the slider on its rail: |z_i - mid| over half the rail length
  prism,                 ///< a platform point inside the base prism (sides and top)
  floor,                 ///< a platform point above the floor
  condition,             ///< the scaled Phi_q's condition number over max_condition_number
  slider_speed,          ///< |z_i dot| over actuators.max_speed
  slider_acceleration,   ///< |z_i ddot| over actuators.max_acceleration
  force,                 ///< |tau_i| over actuators.max_force (the full dynamics)
  slider_joint_angle,    ///< over joints.slider_max_angle
  platform_joint_angle,  ///< over joints.platform_max_angle
  bar_bar_distance,      ///< bars.diameter over the distance between two bars' axes
  bar_rail_distance,     ///< the mean diameter over the distance between a bar and a rail
  motor_torque,          ///< |motor torque| (drive.hpp's motor_load) over drives.max_torque
};
inline constexpr int kLimitCount = 13;

/// The limit's name in reports, CSV headers and JSON keys (docs/interface.md), e.g. "slider_speed".
std::string_view limit_name(Limit limit);
/// The unit of the limit's value and bound ("mm/s", "N", "N m", "rad", "" for a ratio).
std::string_view limit_unit(Limit limit);
/// Limit number k (0 .. kLimitCount - 1).
inline Limit limit_at(int k) { return static_cast<Limit>(k); }

/// The legs (1..6) a limit's figure concerns, in order: the legs past it, or the one nearest;
/// for bar_bar_distance the two bars, for bar_rail_distance the bar, then the rail.
struct Legs {
  std::array<std::uint8_t, kLegs> leg{};
  std::uint8_t count = 0;
  void add(int one_based) { leg[count++] = static_cast<std::uint8_t>(one_based); }
};

/// One limit at one instant. `use` is NaN where the figure is not defined there (no forces
/// where a bar does not reach its rail): such an instant is judged by the limits that are.
struct LimitUse {
  double use = std::numeric_limits<double>::quiet_NaN();
  double value = std::numeric_limits<double>::quiet_NaN();  ///< in limit_unit
  double bound = std::numeric_limits<double>::quiet_NaN();  ///< in limit_unit
  Legs legs;
};

/// Whether a use breaks its limit: use > 1, bounds inclusive as in check_pose, except the
/// floor, where a point at z = 0 is already outside (use 1). NaN breaks nothing.
inline bool exceeds(Limit limit, double use) { return limit == Limit::floor ? use >= 1.0 : use > 1.0; }

/// Every limit at one instant, indexed by Limit.
using LimitUses = std::array<LimitUse, kLimitCount>;

/// Which of the robot's limits are checked: the four workspace conditions and the condition
/// number always; the others when the robot file sets them (docs/interface.md "Robot parameters").
using CheckedLimits = std::array<bool, kLimitCount>;
CheckedLimits checked_limits(const Robot& robot);

/// Evaluates the limits of one robot: holds what the robot's limits need at every instant
/// (the joints' mounting axes), computed once. Immutable after construction, so one can serve
/// several threads.
class LimitEvaluator {
 public:
  /// `robot` must outlive the evaluator.
  explicit LimitEvaluator(const Robot& robot);

  /// The limits at pose q moving with `twist` (v_WC mm/s, w_W rad/s) and `acceleration`
  /// (a_WC mm/s^2, alpha_W rad/s^2), platform_dynamics.hpp's conventions. The uses of
  /// unchecked limits are NaN. No allocation.
  LimitUses uses(const Pose& q, const Vector6& twist, const Vector6& acceleration) const;
  /// The same with q's rotation already computed. Precondition: R_WP is platform_rotation(q).
  LimitUses uses(const Pose& q, const Matrix3& R_WP, const Vector6& twist, const Vector6& acceleration) const;
  /// The limits that depend on the pose alone (workspace, condition, joints, distances), the
  /// others NaN: what no speed can pass. No allocation.
  LimitUses pose_uses(const Pose& q) const;

  const Robot& robot() const { return robot_; }
  const CheckedLimits& checked() const { return checked_; }

 private:
  /// pose_uses' work with q's rotation R_WP, leaving the inverse kinematics it computed in `ik`.
  LimitUses pose_uses(const Pose& q, const Matrix3& R_WP, IkResult& ik) const;

  const Robot& robot_;
  CheckedLimits checked_;
  JointAxes axes_;
};

}  // namespace hexaglide
