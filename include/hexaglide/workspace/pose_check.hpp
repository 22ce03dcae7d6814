#pragma once
/// The one test of whether a pose is in the workspace (docs/model.md "Workspace for a fixed
/// orientation", its four conditions), used by every command, the workspace, the dynamics and
/// the controllers alike.
#include <array>
#include <cstdint>
#include <string_view>

#include "hexaglide/kinematics/inverse_kinematics.hpp"

namespace hexaglide {

/// The points of the platform that must stay inside the base prism and above the floor
/// (docs/model.md "Workspace for a fixed orientation", conditions 3 and 4): the three corners of the triangle, the six
/// roots of the short bars and the six joints B_i at their ends. The platform is the triangle
/// plus six short segments; the prism is convex, so a triangle or segment is inside it as soon
/// as its end points are, and these fifteen points decide.
enum class PlatformPointKind : std::uint8_t { corner, short_bar_root, joint };

/// One of the fifteen platform points: its kind and its number (corner 0..2, leg 0..5).
struct PlatformPoint {
  PlatformPointKind kind = PlatformPointKind::corner;
  int index = 0;
};

/// The fifteen platform points in platform coordinates, in a fixed order: corners 0..2, roots
/// of legs 0..5, joints of legs 0..5.
inline constexpr int kPlatformPoints = 15;
std::array<Vector3, kPlatformPoints> platform_points_P(const Robot& robot);
/// Which point entry k of platform_points_P is.
PlatformPoint platform_point(int k);

/// How far world point p_W lies outside the base hexagon, horizontally (mm): the largest
/// distance past one of its six sides; <= 0 inside (the bound is inclusive: 0 is inside).
/// What check_pose applies to each platform point (condition 3); the workspace's closed form
/// applies the same function. No allocation.
double outside_base_hexagon(const Robot& robot, const Vector3& p_W);

/// The first condition a pose fails, in the order they are checked.
enum class PoseFault : std::uint8_t {
  none,                ///< in the workspace
  non_finite,          ///< a coordinate of the pose is NaN or infinite
  leg,                 ///< conditions 1-2: a leg has no real intersection or its slider is off
                       ///< its rail (IkResult::faults says which and why)
  outside_base,        ///< condition 3: a platform point is outside the base hexagon (horizontally)
  above_base,          ///< condition 3: a platform point is above the base prism's top, z_g + h_g
  below_floor,         ///< condition 4: a platform point is at or below the floor, z <= 0
  bar_too_flat,        ///< PoseCheckOptions::min_bar_angle: a bar is flatter than that
  direct_singularity,  ///< PoseCheckOptions::reject_singular: the scaled Phi_q's reciprocal
                       ///< condition number is below kDirectSingularityReciprocalCondition
};

/// A short English phrase for a fault, e.g. "a platform point is below the floor".
std::string_view describe(PoseFault fault);

/// What, beyond the four conditions of docs/model.md, counts as leaving the workspace.
struct PoseCheckOptions {
  /// Also reject poses at (or numerically at) a direct singularity: the dynamics and the ball
  /// controller stop there, since the actuators cannot hold the platform.
  bool reject_singular = false;
  /// Also reject poses where a bar is within this angle (rad) of horizontal, where the
  /// actuator forces grow without bound (`certify --min-bar-angle`). 0: no such limit.
  double min_bar_angle = 0.0;
};

/// The outcome of check_pose: the fault, where it is, and the inverse kinematics it computed.
struct PoseCheck {
  PoseFault fault = PoseFault::none;
  /// For outside_base, above_base and below_floor: the offending point with the largest
  /// violation (an index into platform_points_P), and that point in the world (mm).
  int point = -1;
  Vector3 p_W = Vector3::Zero();
  /// For leg faults, bar_too_flat: the first leg concerned (0-based); IkResult::faults has all.
  int leg = -1;
  /// The inverse kinematics of the pose (always computed; for non_finite all NaN).
  IkResult ik;

  bool inside() const { return fault == PoseFault::none; }
};

/// Whether pose q is in the workspace of `robot` (docs/model.md "Workspace for a fixed orientation": every leg reaches
/// its rail with the slider on it, bounds inclusive; every platform point inside the base
/// prism, bounds inclusive, and strictly above the floor), and if not, the first condition it
/// fails and where. Any q is accepted. No allocation, so 1 kHz safe (its cost: tests/bench/README.md).
PoseCheck check_pose(const Robot& robot, const Pose& q, const PoseCheckOptions& options = {});
/// The same with the inverse kinematics of q already computed (a converged FkResult's `ik`).
/// Precondition: ik is inverse_kinematics(robot, q).
PoseCheck check_pose(const Robot& robot, const Pose& q, const IkResult& ik, const PoseCheckOptions& options = {});

}  // namespace hexaglide
