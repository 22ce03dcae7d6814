#include "hexaglide/workspace/pose_check.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hexaglide/kinematics/jacobian.hpp"

namespace hexaglide {

std::string_view describe(PoseFault fault) {
  switch (fault) {
    case PoseFault::none: return "in the workspace";
    case PoseFault::non_finite: return "the pose is not finite (NaN or infinite)";
    case PoseFault::leg: return "a leg cannot reach it";
    case PoseFault::outside_base: return "a platform point is outside the base hexagon";
    case PoseFault::above_base: return "a platform point is above the top of the base structure";
    case PoseFault::below_floor: return "a platform point is at or below the floor";
    case PoseFault::bar_too_flat: return "a bar is flatter than the minimum bar angle";
    case PoseFault::direct_singularity: return "the pose is at a direct singularity";
  }
  return "unknown fault";
}

std::array<Vector3, kPlatformPoints> platform_points_P(const Robot& robot) {
  std::array<Vector3, kPlatformPoints> points;
  for (int k = 0; k < 3; ++k) points[k] = robot.corners_P()[k];
  for (int i = 0; i < kLegs; ++i) {
    points[3 + i] = robot.short_bar_roots_P()[i];
    points[3 + kLegs + i] = robot.joints_P()[i];
  }
  return points;
}

PlatformPoint platform_point(int k) {
  if (k < 3) return {PlatformPointKind::corner, k};
  if (k < 3 + kLegs) return {PlatformPointKind::short_bar_root, k - 3};
  return {PlatformPointKind::joint, k - 3 - kLegs};
}

double outside_base_hexagon(const Robot& robot, const Vector3& p_W) {
  // The vertices stand at 60 i - 90 deg (docs/model.md), so the sides' outward normals point at
  // 0, 60, ..., 300 deg, at the apothem r_b cos 30 deg from the centre.
  const double apothem = robot.parameters().base_radius * std::cos(std::numbers::pi / 6.0);
  // The normals, computed once (the same values as computing them at each call: the check of
  // a trajectory asks this fifteen times a millisecond).
  static const std::array<std::array<double, 2>, 6> normals = [] {
    std::array<std::array<double, 2>, 6> n;
    for (int k = 0; k < 6; ++k) {
      const double a = k * std::numbers::pi / 3.0;
      n[static_cast<std::size_t>(k)] = {std::cos(a), std::sin(a)};
    }
    return n;
  }();
  double worst = -apothem;
  for (const auto& n : normals) worst = std::max(worst, p_W.x() * n[0] + p_W.y() * n[1] - apothem);
  return worst;
}

PoseCheck check_pose(const Robot& robot, const Pose& q, const PoseCheckOptions& options) {
  return check_pose(robot, q, inverse_kinematics(robot, q), options);
}

PoseCheck check_pose(const Robot& robot, const Pose& q, const IkResult& ik, const PoseCheckOptions& options) {
  PoseCheck c;
  c.ik = ik;
  if (!q.allFinite()) {
    c.fault = PoseFault::non_finite;
    return c;
  }
  for (int i = 0; i < kLegs; ++i) {
    if (c.ik.faults[i] != LegFault::none) {
      c.fault = PoseFault::leg;
      c.leg = i;
      return c;
    }
  }
  // Conditions 3 and 4 on the fifteen points; the worst offender of the first failing one.
  const std::array<Vector3, kPlatformPoints> points_P = platform_points_P(robot);
  const Matrix3& R_WP = c.ik.R_WP;
  std::array<Vector3, kPlatformPoints> points_W;
  for (int k = 0; k < kPlatformPoints; ++k) points_W[k] = c.ik.p_WC + R_WP * points_P[k];
  // The point furthest past a bound (excess in mm), when one is past it. The base's bounds
  // are inclusive (excess 0 is inside); the floor's is strict (a point at z = 0 is outside).
  const auto fails = [&](PoseFault fault, bool boundary_is_outside, auto&& excess) {
    double largest = 0.0;
    for (int k = 0; k < kPlatformPoints; ++k) {
      const double e = excess(points_W[k]);
      const bool out = boundary_is_outside ? e >= 0.0 : e > 0.0;
      if (out && (c.point < 0 || e > largest)) {
        c.point = k;
        largest = e;
      }
    }
    if (c.point < 0) return false;
    c.fault = fault;
    c.p_W = points_W[c.point];
    return true;
  };
  // A point within the hexagon's inscribed circle (less a margin far above rounding) is inside:
  // most are, and they skip the six sides (only the excess of a point outside is used).
  const double inscribed = robot.parameters().base_radius * std::cos(std::numbers::pi / 6.0) * (1.0 - 1e-9);
  const auto outside_base = [&](const Vector3& p) {
    return p.x() * p.x() + p.y() * p.y() < inscribed * inscribed ? -1.0 : outside_base_hexagon(robot, p);
  };
  if (fails(PoseFault::outside_base, false, outside_base)) return c;
  if (fails(PoseFault::above_base, false, [&](const Vector3& p) { return p.z() - robot.rail_top(); })) return c;
  if (fails(PoseFault::below_floor, true, [](const Vector3& p) { return -p.z(); })) return c;
  if (options.min_bar_angle > 0.0) {
    // The bar's angle from perpendicular to its rail (above horizontal for a vertical one): its
    // extent along the rail, sqrt(radicand) (jacobian.cpp), over its length.
    const double min_sin = std::sin(options.min_bar_angle);
    for (int i = 0; i < kLegs; ++i) {
      if (std::sqrt(std::max(c.ik.radicand[i], 0.0)) < min_sin * robot.bar_length(i)) {
        c.fault = PoseFault::bar_too_flat;
        c.leg = i;
        return c;
      }
    }
  }
  if (options.reject_singular && !(phi_q_reciprocal_condition(robot, c.ik) >= kDirectSingularityReciprocalCondition)) {
    c.fault = PoseFault::direct_singularity;
  }
  return c;
}

}  // namespace hexaglide
