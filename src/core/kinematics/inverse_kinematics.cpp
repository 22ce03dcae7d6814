#include "hexaglide/kinematics/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexaglide {

std::string_view describe(LegFault fault) {
  switch (fault) {
    case LegFault::none: return "reachable";
    case LegFault::no_intersection:
      return "no real intersection of bar and rail (the joint is farther than the bar length from the rail)";
    case LegFault::below_rail: return "slider below its rail";
    case LegFault::above_rail: return "slider above its rail";
    case LegFault::non_finite_pose: return "the pose is not finite (NaN or infinite)";
  }
  return "unknown fault";
}

bool IkResult::intersects() const {
  return std::none_of(faults.begin(), faults.end(),
                      [](LegFault f) { return f == LegFault::no_intersection || f == LegFault::non_finite_pose; });
}

bool IkResult::reachable() const {
  return std::all_of(faults.begin(), faults.end(), [](LegFault f) { return f == LegFault::none; });
}

IkResult inverse_kinematics(const Robot& robot, const Pose& q) {
  // Angles that are not finite give no rotation: the other overload reports the fault.
  if (!q.allFinite())
    return inverse_kinematics(robot, q.position(), Matrix3::Constant(std::numeric_limits<double>::quiet_NaN()));
  return inverse_kinematics(robot, q.position(), platform_rotation(q));
}

IkResult inverse_kinematics(const Robot& robot, const Vector3& p_WC, const Matrix3& R_WP) {
  IkResult out;
  out.p_WC = p_WC;
  out.R_WP = R_WP;
  if (!p_WC.allFinite() || !R_WP.allFinite()) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    out.z.setConstant(nan);
    out.radicand.setConstant(nan);
    out.p_WB.fill(Vector3::Constant(nan));
    out.faults.fill(LegFault::non_finite_pose);
    return out;
  }
  const double l2 = robot.bar_length() * robot.bar_length();
  for (int i = 0; i < kLegs; ++i) {
    const Vector3 p_WB = out.p_WC + R_WP * robot.joints_P()[i];
    const Vector3& p_WG = robot.rail_feet_W()[i];
    const double dx = p_WG.x() - p_WB.x();
    const double dy = p_WG.y() - p_WB.y();
    const double radicand = l2 - dx * dx - dy * dy;  // thesis eq. 4.4
    const double z = p_WB.z() + std::sqrt(std::max(radicand, 0.0));
    out.p_WB[i] = p_WB;
    out.radicand[i] = radicand;
    out.z[i] = z;
    // Written so that a NaN (a coordinate near the largest double overflowing) fails.
    out.faults[i] = !(radicand >= 0.0)        ? LegFault::no_intersection
                    : robot.on_rail(z)        ? LegFault::none
                    : z < robot.rail_bottom() ? LegFault::below_rail
                                              : LegFault::above_rail;
  }
  return out;
}

}  // namespace hexaglide
