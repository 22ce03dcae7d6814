#pragma once
/// Inverse kinematics (thesis eq. 4.4, docs/model.md "Inverse kinematics").
#include <array>
#include <cstdint>
#include <string_view>

#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide {

/// Why a leg cannot reach a pose.
enum class LegFault : std::uint8_t {
  none,             ///< the slider height is real and on the rail
  no_intersection,  ///< the bar cannot reach the rail: l^2 - horizontal distance^2 < 0
  below_rail,       ///< the upper intersection lies below the rail's lower end
  above_rail,       ///< the upper intersection lies above the rail's upper end
  non_finite_pose,  ///< the pose has a NaN or infinite coordinate (every leg gets this fault)
};

/// A short English phrase for a fault, e.g. "no real intersection of bar and rail".
std::string_view describe(LegFault fault);

/// The slider heights of one pose and the points they come from.
struct IkResult {
  /// Slider readings z_i (mm: the heights of the sliders of a symmetric robot; docs/model.md "The
  /// machine as built"). For a leg with no_intersection the radicand is clamped to 0, so z_i is
  /// the reading of the nearest point of the rail: finite, but not a solution (see `faults`). For a
  /// non-finite pose every z_i is NaN and every fault non_finite_pose.
  SliderHeights z;
  /// Radicand l_i^2 - |a_i x (B_i - P_i)|^2 per leg (mm^2; l^2 - (G_x - B_x)^2 - (G_y - B_y)^2
  /// for a vertical rail): < 0 means no intersection, 0 a bar perpendicular to its rail (an
  /// inverse singularity, docs/model.md).
  Vector6 radicand;
  /// Platform joints B_i in the world (mm).
  std::array<Vector3, kLegs> p_WB;
  /// Platform centre C in the world (mm).
  Vector3 p_WC;
  /// The platform's orientation the joints were placed with (NaN for a non-finite pose), kept
  /// so that check_pose places the other platform points without the trigonometry again.
  Matrix3 R_WP;
  std::array<LegFault, kLegs> faults{};

  /// True when the pose is finite and every leg has a real intersection (rails' limits aside).
  bool intersects() const;
  /// True when every leg has a real intersection on its rail (no fault).
  bool reachable() const;
};

/// Slider heights for pose q, with each leg's fault (thesis eq. 4.4: the upper intersection
/// of the sphere of radius l about B_i with rail i). Any q is accepted: a NaN or infinite
/// coordinate is the fault non_finite_pose, never a reachable pose. No allocation; 1 kHz safe.
IkResult inverse_kinematics(const Robot& robot, const Pose& q);

/// The same for the platform centre p_WC (mm) and orientation R_WP (a rotation matrix), for
/// callers that hold the rotation rather than the angles (the dynamics' quaternion): no
/// angles computed and no trigonometry. A NaN or infinite entry is the fault non_finite_pose.
IkResult inverse_kinematics(const Robot& robot, const Vector3& p_WC, const Matrix3& R_WP);

/// Slider point S_i of leg i (0..5) at the readings of `ik`: the spherical joint of bar i on
/// rail i, world frame (mm); (G_i.x, G_i.y, z_i) for the symmetric robot (Leg::slider_point_W).
inline Vector3 slider_point_W(const Robot& robot, const IkResult& ik, int i) {
  return robot.leg(i).slider_point_W(ik.z[i]);
}

}  // namespace hexaglide
