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
  for (int i = 0; i < kLegs; ++i) {
    const Leg& leg = robot.leg(i);
    const Vector3 p_WB = out.p_WC + R_WP * leg.joint_P;
    // docs/model.md "The machine as built": with d = B - P, the travel along a is
    // u = a.d + sqrt(l^2 - |a x d|^2), the reading z = P_z + u + o, i.e.
    // B_z + sqrt(...) + (a.d - d_z) + o. A vertical rail (a x d = (-d_y, d_x, 0), a.d = d_z)
    // takes the thesis' eq. 4.4, the same to the last bit and a third faster.
    const Vector3 d = p_WB - leg.rail_point_W;
    const double l = leg.bar_length;
    double radicand = 0.0, along_minus_dz = 0.0;
    if (leg.vertical) {
      radicand = l * l - d.x() * d.x() - d.y() * d.y();
    } else {
      const Vector3& a = leg.rail_direction_W;
      const Vector3 across = a.cross(d);
      radicand = l * l - across.squaredNorm();
      along_minus_dz = a.x() * d.x() + a.y() * d.y() + (a.z() - 1.0) * d.z();
    }
    const double z = p_WB.z() + std::sqrt(std::max(radicand, 0.0)) + along_minus_dz + leg.encoder_offset;
    out.p_WB[i] = p_WB;
    out.radicand[i] = radicand;
    out.z[i] = z;
    // Written so that a NaN (a coordinate near the largest double overflowing) fails.
    out.faults[i] = !(radicand >= 0.0)       ? LegFault::no_intersection
                    : leg.on_rail(z)         ? LegFault::none
                    : z < leg.lowest_reading ? LegFault::below_rail
                                             : LegFault::above_rail;
  }
  return out;
}

}  // namespace hexaglide
