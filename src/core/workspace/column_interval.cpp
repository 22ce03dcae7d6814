// The closed form of the workspace on one vertical line (docs/model.md "Workspace for a fixed
// orientation"), and the conditioning of the scaled Phi_q on it.
#include "hexaglide/workspace/column_interval.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

namespace {

/// A closed interval of z (mm) and the bounds that set its ends (ColumnInterval's labels).
struct Piece {
  double low = 0.0, high = -1.0;
  int low_bound = ColumnInterval::kPlatformBound, high_bound = ColumnInterval::kPlatformBound;
  bool low_open = false;
};

/// At most this many pieces: a tilted leg gives at most two (its travel is concave in z, see
/// tilted_leg), and n pieces cut by two give at most n + 1: one interval cut by six legs, 7.
constexpr int kMaxPieces = 8;

struct Pieces {
  std::array<Piece, kMaxPieces> at;
  int count = 0;
  void add(const Piece& p) {
    if (count < kMaxPieces) at[static_cast<std::size_t>(count++)] = p;
  }
};

/// Leg i on a tilted rail along the vertical line (x, y) (docs/model.md "Workspace for a fixed
/// orientation", the machine as built): with d(z) = d0 + z e_z the joint's offset from P_i,
/// the radicand rho(z) = l^2 - |a x d(z)|^2 is a concave quadratic in z (its leading
/// coefficient -|a x e_z|^2 < 0), so the leg reaches its rail's line on one interval [z_a, z_b]
/// around its top z*; there the travel u(z) = a.d(z) + sqrt(rho(z)) is concave (a linear term
/// plus the square root of a concave, non-negative one), so 0 <= u(z) is one interval and
/// u(z) <= h_g one or two. u(z) = t exactly where the joint is l from the rail's point
/// S_t = P + t a with the slider above the joint along a: on the vertical line, at the two
/// heights S_t,z - b_z -+ sqrt(l^2 - horizontal distance^2), the closed form of vertical rails.
/// Those heights (both, whether or not they are on the upper root: an extra break is harmless)
/// for t = 0 and t = h_g, with z_a and z_b, cut [z_a, z_b] into pieces on each of which both
/// conditions keep their truth value: one evaluation of u in each decides it.
void tilted_leg(const Leg& leg, int i, double rail_length, const Vector3& b, double x, double y, Pieces& out,
                double& reach) {
  const Vector3& a = leg.rail_direction_W;
  const Vector3& p = leg.rail_point_W;
  const double l2 = leg.bar_length * leg.bar_length;
  const Vector3 d0(x + b.x() - p.x(), y + b.y() - p.y(), b.z() - p.z());
  const Vector3 c0 = a.cross(d0);
  const Vector3 c1(a.y(), -a.x(), 0.0);  // a x e_z
  const double s2 = c1.squaredNorm();
  const double top = -c0.dot(c1) / s2;
  const double rho_max = l2 - (c0 + top * c1).squaredNorm();
  // As radicand / (2 l) for a vertical rail: the largest radicand on the line.
  reach = rho_max / (2.0 * leg.bar_length);
  if (!(rho_max >= 0.0)) return;
  const double half = std::sqrt(rho_max / s2);
  const double z_a = top - half, z_b = top + half;
  std::array<double, 6> breaks{z_a, z_b};
  int m = 2;
  for (const double t : {0.0, rail_length}) {
    const Vector3 s = p + t * a;
    const double wx = x + b.x() - s.x(), wy = y + b.y() - s.y();
    const double q = l2 - wx * wx - wy * wy;
    if (!(q >= 0.0)) continue;
    const double r = std::sqrt(q);
    for (const double z : {s.z() - b.z() - r, s.z() - b.z() + r}) breaks[m++] = std::clamp(z, z_a, z_b);
  }
  std::sort(breaks.begin(), breaks.begin() + m);
  const auto travel = [&](double z) {
    const Vector3 d(d0.x(), d0.y(), d0.z() + z);
    return a.dot(d) + std::sqrt(std::max(0.0, l2 - a.cross(d).squaredNorm()));
  };
  bool open = false;  // the last piece may still grow
  for (int k = 0; k + 1 < m; ++k) {
    if (!(breaks[k + 1] > breaks[k])) continue;
    const double u = travel(0.5 * (breaks[k] + breaks[k + 1]));
    if (!(u >= 0.0 && u <= rail_length)) {
      open = false;
      continue;
    }
    if (open) {
      out.at[static_cast<std::size_t>(out.count - 1)].high = breaks[k + 1];
    } else {
      out.add(Piece{breaks[k], breaks[k + 1], i, i, false});
      open = true;
    }
  }
}

/// The pieces of `set` within `cut` (both sorted, disjoint).
Pieces intersect(const Pieces& set, const Pieces& cut) {
  Pieces out;
  for (int s = 0; s < set.count; ++s)
    for (int c = 0; c < cut.count; ++c) {
      const Piece& p = set.at[static_cast<std::size_t>(s)];
      const Piece& q = cut.at[static_cast<std::size_t>(c)];
      Piece r = p;
      if (q.low > p.low) {
        r.low = q.low;
        r.low_bound = q.low_bound;
        r.low_open = q.low_open;
      }
      if (q.high < p.high) {
        r.high = q.high;
        r.high_bound = q.high_bound;
      }
      if (r.low_open ? r.high > r.low : r.high >= r.low) out.add(r);
    }
  return out;
}

/// Cuts `c` (the interval of the vertical rails and the platform's bounds) by the pieces of
/// each tilted leg, and adds their reach to its xy_margin.
void cut_by_tilted_legs(const FixedOrientation& o, double x, double y, ColumnInterval& c) {
  const Robot& robot = o.robot();
  Pieces set;
  set.add(Piece{c.z_low, c.z_high, c.low_bound, c.high_bound, c.low_open});
  Piece hull = set.at[0];
  for (int i = 0; i < kLegs; ++i) {
    const Leg& leg = robot.leg(i);
    if (leg.rail_direction_W.x() == 0.0 && leg.rail_direction_W.y() == 0.0) continue;
    Pieces pieces;
    double reach = 0.0;
    tilted_leg(leg, i, robot.parameters().rail_length, o.joint_offsets_W()[i], x, y, pieces, reach);
    c.xy_margin = std::min(c.xy_margin, reach);
    if (pieces.count == 0) {
      // Not on its rail anywhere on this line (or not reaching it): nothing is inside.
      hull.high = std::min(hull.high, hull.low - 1.0);
      set.count = 0;
      continue;
    }
    const Piece& first = pieces.at[0];
    const Piece& last = pieces.at[static_cast<std::size_t>(pieces.count - 1)];
    if (first.low > hull.low) {
      hull.low = first.low;
      hull.low_bound = i;
      hull.low_open = false;
    }
    if (last.high < hull.high) {
      hull.high = last.high;
      hull.high_bound = i;
    }
    set = intersect(set, pieces);
  }
  // One piece is the interval; none or several: the hull of the pieces (ColumnInterval::split).
  const Piece& p = set.count == 1 ? set.at[0] : hull;
  c.z_low = p.low;
  c.z_high = p.high;
  c.low_bound = p.low_bound;
  c.high_bound = p.high_bound;
  c.low_open = p.low_open;
  // No piece left within a hull that is not empty: the column is empty all the same.
  if (set.count == 0 && c.z_high >= c.z_low) c.z_high = std::nextafter(c.z_low, -1e300);
  c.split = set.count > 1 && c.xy_margin >= 0.0;
}

}  // namespace

ColumnInterval column_interval(const FixedOrientation& o, double x, double y) {
  const Robot& robot = o.robot();
  ColumnInterval c;
  double xy = std::numeric_limits<double>::infinity();
  double low = -xy, high = xy;
  int low_leg = 0, high_leg = 0;
  for (int i = 0; i < kLegs; ++i) {
    // A vertical rail: the same arithmetic as inverse_kinematics (thesis eq. 4.4): B_i = C +
    // R B'_i and the radicand of the upper intersection of bar and rail, independent of z.
    // Slider i's travel is then z + (R B'_i)_z + sqrt(radicand) - P_z: linear in z, on its
    // rail (condition 2) for z between the rail's ends minus that offset (the encoder's
    // offset is in the reading and in the rail's ends alike: it cancels). A tilted rail is
    // cut_by_tilted_legs'.
    const Leg& leg = robot.leg(i);
    if (leg.rail_direction_W.x() != 0.0 || leg.rail_direction_W.y() != 0.0) continue;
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
  if (!robot.has_vertical_rails()) cut_by_tilted_legs(o, x, y, c);
  return c;
}

std::string split_column_message(const FixedOrientation& o, double x, double y) {
  char text[512];
  std::snprintf(text, sizeof text,
                "at orientation (%.6g, %.6g, %.6g) rad the workspace is not one interval on the vertical line "
                "x = %.6g, y = %.6g mm: a slider on a tilted rail leaves its rail's end and comes back onto it as "
                "the platform rises, and the workspace is computed column by column as one interval each "
                "(docs/model.md \"Workspace for a fixed orientation\"); it cannot treat this robot at this orientation",
                o.rpy()[0], o.rpy()[1], o.rpy()[2], x, y);
  return text;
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

PhiQConditioning conditioning_at(const FixedOrientation& o, double x, double y, double z) {
  if (o.robot().has_vertical_rails()) return column_conditioning(o, x, y);
  return phi_q_conditioning(o.robot(), inverse_kinematics(o.robot(), o.pose(x, y, z)));
}

}  // namespace hexaglide
