// The closed form of the workspace on one vertical line (docs/model.md "Workspace for a fixed
// orientation"), and the conditioning of the scaled Phi_q, which is constant along that line.
#include "hexaglide/workspace/column_interval.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "hexaglide/kinematics/jacobian.hpp"

namespace hexaglide {

FixedOrientation::FixedOrientation(const Robot& robot, const Vector3& rpy)
    : robot_(robot), rpy_(rpy), R_WP_(rotation_from_rpy(rpy[0], rpy[1], rpy[2])) {
  for (int i = 0; i < kLegs; ++i) p_CB_W_[i] = R_WP_ * robot.joints_P()[i];
  const std::array<Vector3, kPlatformPoints> points_P = platform_points_P(robot);
  lowest_z_ = std::numeric_limits<double>::infinity();
  highest_z_ = -lowest_z_;
  for (int k = 0; k < kPlatformPoints; ++k) {
    p_CP_W_[k] = R_WP_ * points_P[k];
    lowest_z_ = std::min(lowest_z_, p_CP_W_[k].z());
    highest_z_ = std::max(highest_z_, p_CP_W_[k].z());
  }
}

double ColumnInterval::margin(double z) const { return std::min({xy_margin, z - z_low, z_high - z}); }

double ColumnInterval::footprint_margin() const { return std::min(xy_margin, z_high - z_low); }

ColumnInterval column_interval(const FixedOrientation& o, double x, double y) {
  const Robot& robot = o.robot();
  ColumnInterval c;
  double xy = std::numeric_limits<double>::infinity();
  double low = -xy, high = xy;
  int low_leg = 0, high_leg = 0;
  for (int i = 0; i < kLegs; ++i) {
    // The same arithmetic as inverse_kinematics (thesis eq. 4.4): B_i = C + R B'_i and the
    // radicand of the upper intersection of bar and rail. Slider i is then at
    // z + (R B'_i)_z + sqrt(radicand): linear in z, on its rail (condition 2) for z between
    // the rail's ends minus that offset. Precondition: vertical rails (workspace.hpp).
    const Leg& leg = robot.leg(i);
    const double l = leg.bar_length;
    const double l2 = l * l;
    const Vector3& b = o.joint_offsets_W()[i];
    const Vector3& g = leg.rail_point_W;
    const double dx = g.x() - (x + b.x());
    const double dy = g.y() - (y + b.y());
    const double radicand = l2 - dx * dx - dy * dy;
    xy = std::min(xy, radicand / (2.0 * l));  // condition 1
    const double slider_above_C = b.z() + std::sqrt(std::max(radicand, 0.0));
    const double bottom = g.z(), top = g.z() + robot.parameters().rail_length;
    if (bottom - slider_above_C > low) {
      low = bottom - slider_above_C;
      low_leg = i;
    }
    if (top - slider_above_C < high) {
      high = top - slider_above_C;
      high_leg = i;
    }
  }
  // Condition 3: every platform point inside the hexagon (horizontally, (x, y) only) and not
  // above the prism's top, z + p_z <= rail_top.
  for (const Vector3& p : o.point_offsets_W())
    xy = std::min(xy, -outside_base_hexagon(robot, Vector3(x + p.x(), y + p.y(), 0.0)));
  const double prism_high = robot.rail_top() - o.highest_point_z();
  c.high_bound = prism_high < high ? ColumnInterval::kPlatformBound : high_leg;
  // Condition 4, strict: z + p_z > 0 for the lowest point.
  const double floor_low = -o.lowest_point_z();
  c.low_open = floor_low >= low;
  c.low_bound = c.low_open ? ColumnInterval::kPlatformBound : low_leg;
  c.xy_margin = xy;
  c.z_low = std::max(low, floor_low);
  c.z_high = std::min(high, prism_high);
  return c;
}

PhiQConditioning phi_q_conditioning(const Robot& robot, const IkResult& ik) {
  const Matrix6 a = scaled_phi_q(robot, ik);
  PhiQConditioning out;
  out.det = Eigen::PartialPivLU<Matrix6>(a).determinant();
  // Every column of a workspace asks, so the eigenvalues of a^T a (a third of the SVD's time)
  // answer where they can: their ratio's relative error is about 1e-16 times the condition
  // number squared, 1e-10 below kGramConditionLimit. Above it, and for a NaN, the SVD does.
  const Matrix6 gram = a.transpose() * a;
  const Vector6 lambda = Eigen::SelfAdjointEigenSolver<Matrix6>(gram, Eigen::EigenvaluesOnly).eigenvalues();
  const double estimate = std::sqrt(lambda[5] / lambda[0]);
  out.condition = estimate >= 1.0 && estimate < kGramConditionLimit ? estimate : condition_number(a);
  return out;
}

PhiQConditioning column_conditioning(const FixedOrientation& o, double x, double y) {
  // Any height will do: pick one on the rails' middle, where the IK is well defined.
  const double z = 0.5 * (o.robot().rail_bottom() + o.robot().rail_top());
  return phi_q_conditioning(o.robot(), inverse_kinematics(o.robot(), o.pose(x, y, z)));
}

}  // namespace hexaglide
