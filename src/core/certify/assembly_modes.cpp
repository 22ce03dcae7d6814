// all_assembly_modes: a branch and prune over boxes of (C, Gibbs vector) in four charts of the
// rotations. Each box is excluded by the interval enclosures of the six bar equations or by the
// Krawczyk operator, or proven by it to hold exactly one zero of them, or split. A proven zero
// is a mode or the other root (a slider below its joint), told apart on its own box.
#include "hexaglide/certify/assembly_modes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "certify/box_model_detail.hpp"
#include "hexaglide/kinematics/jacobian.hpp"

namespace hexaglide {

namespace {

using detail::Dual;
using detail::Interval;
using detail::RoundingUpward;

constexpr int kDims = 6;  // C's x, y, z (mm), the Gibbs vector g1, g2, g3

/// The chart's cube of Gibbs vectors: a little more than [-1, 1]^3, so that a rotation on the
/// edge between two charts lies inside both (a solution there is found twice and merged).
constexpr double kChartHalfSide = 17.0 / 16.0;

/// D_k of chart k: the identity, or the half turn about x, y or z (diagonal, exact).
constexpr std::array<std::array<double, 3>, 4> kChartSigns{{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}};

using Vec = std::array<Interval, kDims>;

struct Box {
  std::array<double, kDims> lower, upper;
  int chart = 0;
};

using Point3 = std::array<Interval, 3>;

/// The equations' constants, each leg its own (docs/model.md "The machine as built"): joints
/// B'_i (platform frame), sliders S_i = P_i + (z_i - o_i - P_i,z) a_i (world) and l_i^2, the
/// last two enclosed (set inside a RoundingUpward: a reading puts the slider at one point, but
/// that point is rounded on a tilted rail), and the rails' directions a_i.
struct Problem {
  const Robot* robot = nullptr;
  SliderHeights z;
  std::array<Vector3, kLegs> b;
  std::array<Point3, kLegs> s;
  std::array<Point3, kLegs> a;
  std::array<Interval, kLegs> l2;
  /// Every a_i = (0, 0, 1): the side of a slider along its rail is d_z's sign, as the thesis'
  /// robot had it (and as fast).
  bool vertical = true;
  std::array<double, kDims> scale;  ///< mm of joint motion per unit of each coordinate
};

/// a_i . d, d = B_i - S_i: how far the joint lies above its slider along the rail (<= 0 for a
/// pose of the readings: the upper root of inverse kinematics puts the slider above its joint
/// along its rail). Requires a RoundingUpward.
Interval along_rail(const Problem& p, int i, const Point3& d) {
  if (p.vertical) return d[2];
  const Point3& a = p.a[i];
  return a[0] * d[0] + a[1] * d[1] + a[2] * d[2];
}

/// f_i = |C + D_k R(g) B'_i - S_i|^2 - l_i^2 over the box and its derivatives' enclosures;
/// `excluded` when some f_i surely is not 0, or some slider surely lies below its joint along
/// its rail (the other root: inverse kinematics puts each slider above its joint). Requires a
/// RoundingUpward.
struct Evaluation {
  std::array<Interval, kLegs> f;
  std::array<std::array<Interval, kDims>, kLegs> jacobian;
  bool excluded = false;
};

Evaluation evaluate(const Problem& p, const Vec& x, int chart) {
  const Dual g1 = Dual::variable(x[3], 0), g2 = Dual::variable(x[4], 1), g3 = Dual::variable(x[5], 2);
  const detail::Rotation<Dual> R = detail::rotation_from_gibbs(g1, g2, g3);
  const std::array<double, 3>& sign = kChartSigns[static_cast<std::size_t>(chart)];
  Evaluation e;
  for (int i = 0; i < kLegs; ++i) {
    std::array<Dual, 3> r;
    Point3 d;
    Interval f = -p.l2[i];
    for (int c = 0; c < 3; ++c) {
      r[c] = detail::rotate_component(R, c, p.b[i]) * Interval(sign[c]);
      d[c] = x[c] + r[c].v - p.s[i][c];
      f += detail::square(d[c]);
    }
    if (along_rail(p, i, d).lower() > 0.0 || f.lower() > 0.0 || f.upper() < 0.0) e.excluded = true;
    e.f[i] = f;
    for (int c = 0; c < 3; ++c) e.jacobian[i][c] = Interval(2.0) * d[c];
    for (int k = 0; k < 3; ++k) {
      Interval s(0.0);
      for (int c = 0; c < 3; ++c) s += d[c] * r[c].d[k];
      e.jacobian[i][3 + k] = Interval(2.0) * s;
    }
  }
  return e;
}

/// D_k R(g) B'_i over a box's Gibbs vectors, enclosed: each joint's offset from C. It depends on
/// the box's orientation alone, which `contracted` leaves as it is. Requires a RoundingUpward.
using Arms = std::array<std::array<Interval, 3>, kLegs>;

Arms arms_of(const Problem& p, const Box& box) {
  const Interval g1(box.lower[3], box.upper[3]), g2(box.lower[4], box.upper[4]), g3(box.lower[5], box.upper[5]);
  const detail::Rotation<Interval> R = detail::rotation_from_gibbs(g1, g2, g3);
  const std::array<double, 3>& sign = kChartSigns[static_cast<std::size_t>(box.chart)];
  Arms r;
  for (int i = 0; i < kLegs; ++i)
    for (int c = 0; c < 3; ++c) r[i][c] = detail::rotate_component(R, c, p.b[i]) * Interval(sign[c]);
  return r;
}

/// evaluate without the derivatives: the same enclosures of the f_i (the rotation over
/// intervals, not duals; `arms` the box's) and the same `excluded`, at a fraction of the cost:
/// what the wide boxes, which never get the Krawczyk test, need, and the Krawczyk operator at
/// the box's middle. Requires a RoundingUpward.
Evaluation values_over(const Problem& p, const Box& box, const Arms& arms) {
  Evaluation e;
  for (int i = 0; i < kLegs; ++i) {
    Point3 d;
    Interval f = -p.l2[i];
    for (int c = 0; c < 3; ++c) {
      d[c] = Interval(box.lower[c], box.upper[c]) + arms[i][c] - p.s[i][c];
      f += detail::square(d[c]);
    }
    if (along_rail(p, i, d).lower() > 0.0 || f.lower() > 0.0 || f.upper() < 0.0) e.excluded = true;
    e.f[i] = f;
  }
  return e;
}

/// The box shrunk to the poses that may satisfy every bar equation: for leg i and axis c,
/// d_c^2 = l_i^2 - (the other two components squared), so |d_c| is at most the square root of
/// l_i^2 less their smallest squares, and a_i . d <= 0 (the slider above its joint along its
/// rail: d_z <= 0 on a vertical one, d_z <= -(a_x d_x + a_y d_y) / a_z on a tilted one); C's
/// coordinate c moves with d_c (d = C + r_i - S_i, r_i = arms[i], the box's). False when that
/// leaves nothing. Requires a RoundingUpward.
bool contracted(const Problem& p, Box& box, const Arms& arms) {
  for (int i = 0; i < kLegs; ++i) {
    const Point3& r = arms[i];
    Point3 d;
    for (int c = 0; c < 3; ++c) d[c] = Interval(box.lower[c], box.upper[c]) + r[c] - p.s[i][c];
    for (int c = 0; c < 3; ++c) {
      Interval rest = p.l2[i];
      for (int o = 0; o < 3; ++o) {
        if (o == c) continue;
        rest -= detail::square(Interval(detail::mig(d[o])));
      }
      if (rest.upper() < 0.0) return false;
      const double reach = detail::sqrt_upward(rest.upper());
      // C_c = d_c - r_c + S_ic with d_c in [-reach, reach] (and below the joint's side for z).
      double top = reach;
      if (c == 2) {
        const Point3& a = p.a[i];
        top = p.vertical ? 0.0 : std::min(reach, (-(a[0] * d[0] + a[1] * d[1]) / a[2]).upper());
        if (top < -reach) return false;
      }
      const Interval allowed = Interval(-reach, top) - r[c] + p.s[i][c];
      box.lower[c] = std::max(box.lower[c], allowed.lower());
      box.upper[c] = std::min(box.upper[c], allowed.upper());
      if (!(box.lower[c] <= box.upper[c])) return false;
      d[c] = Interval(box.lower[c], box.upper[c]) + r[c] - p.s[i][c];
    }
  }
  return true;
}

Vec intervals_of(const Box& b) {
  Vec x;
  for (int c = 0; c < kDims; ++c) x[c] = Interval(b.lower[c], b.upper[c]);
  return x;
}

std::array<double, kDims> middle_of(const Box& b) {
  std::array<double, kDims> m;
  for (int c = 0; c < kDims; ++c) m[c] = std::clamp(0.5 * (b.lower[c] + b.upper[c]), b.lower[c], b.upper[c]);
  return m;
}

enum class Verdict { excluded, unique, undecided };

/// The Krawczyk test on the box, repeated on X intersected with K(X) while that shrinks it:
/// K(X) = m - Y f(m) + (I - Y J(X)) (X - m), m the box's middle, J(X) the enclosure of the
/// Jacobian over the box, Y the inverse of its midpoint matrix. No zero in X when K misses X;
/// exactly one when K lies inside X's interior (and then `box` is contracted around it).
/// Requires a RoundingUpward.
Verdict krawczyk(const Problem& p, Box& box) {
  for (int round = 0; round < 4; ++round) {
    const Evaluation over = evaluate(p, intervals_of(box), box.chart);
    if (over.excluded) return Verdict::excluded;
    const std::array<double, kDims> m = middle_of(box);
    const Box middle{m, m, box.chart};
    const Evaluation at = values_over(p, middle, arms_of(p, middle));
    Matrix6 j_mid;
    for (int i = 0; i < kDims; ++i)
      for (int c = 0; c < kDims; ++c) j_mid(i, c) = 0.5 * (over.jacobian[i][c].lower() + over.jacobian[i][c].upper());
    const Matrix6 Y = Eigen::PartialPivLU<Matrix6>(j_mid).inverse();
    if (!Y.allFinite()) return Verdict::undecided;
    bool inside = true, shrunk = false;
    Box next = box;
    for (int r = 0; r < kDims; ++r) {
      Interval k = detail::point(m[r]);
      for (int j = 0; j < kDims; ++j) k -= Interval(Y(r, j)) * at.f[j];
      for (int c = 0; c < kDims; ++c) {
        Interval a(r == c ? 1.0 : 0.0);
        for (int j = 0; j < kDims; ++j) a -= Interval(Y(r, j)) * over.jacobian[j][c];
        k += a * (Interval(box.lower[c], box.upper[c]) - Interval(m[c]));
      }
      if (k.upper() < box.lower[r] || k.lower() > box.upper[r]) return Verdict::excluded;
      inside = inside && k.lower() > box.lower[r] && k.upper() < box.upper[r];
      const double lo = std::max(box.lower[r], k.lower()), hi = std::min(box.upper[r], k.upper());
      if ((hi - lo) < 0.9 * (box.upper[r] - box.lower[r])) shrunk = true;
      next.lower[r] = lo;
      next.upper[r] = hi;
    }
    if (inside) {
      box = next;  // K(X) holds the zero too
      return Verdict::unique;
    }
    if (!shrunk) return Verdict::undecided;
    box = next;
  }
  return Verdict::undecided;
}

/// The box proven to hold exactly one zero, contracted around it: Krawczyk steps until the box
/// stops shrinking (each step's X intersected with K(X) still holds the zero), its middle then
/// within rounding of the zero. Requires a RoundingUpward.
Box contracted_to_zero(const Problem& p, Box box) {
  for (int it = 0; it < 60; ++it) {
    const Box before = box;
    if (krawczyk(p, box) != Verdict::unique) break;
    if (box.lower == before.lower && box.upper == before.upper) break;
  }
  return box;
}

/// What a zero of the bar equations is. The equations |B_i - S_i|^2 = l_i^2 do not say on which
/// side of its joint a slider is; inverse kinematics puts each slider above (or level with) its
/// joint along its rail (docs/model.md "Inverse kinematics", "The machine as built": the upper
/// root u_i), so a zero is a pose of the readings exactly when a_i . (B_i - S_i) <= 0 for every
/// leg (d_z = B_i,z - S_i,z <= 0 on vertical rails).
enum class Root : std::uint8_t {
  mode,       ///< a_i . d_i <= 0 for every leg over the zero's box: a pose of these readings
  other,      ///< a_i . d_i > 0 for some leg over the box: a slider below its joint
  undecided,  ///< some a_i . d_i's enclosure holds 0 (a bar perpendicular to its rail to within rounding)
};

/// The root of the one zero in `box` (a box that holds it), by the interval signs of the six
/// a_i . d_i over the box: never by a round trip through angles and inverse kinematics, which
/// loses up to the square root of the rounding where a bar is nearly horizontal or the pitch is
/// near +-pi/2. Requires a RoundingUpward.
Root root_in(const Problem& p, const Box& box) {
  const Arms arms = arms_of(p, box);
  bool all_below = true;
  for (int i = 0; i < kLegs; ++i) {
    Point3 d;
    for (int c = 0; c < 3; ++c) d[c] = Interval(box.lower[c], box.upper[c]) + arms[i][c] - p.s[i][c];
    const Interval along = along_rail(p, i, d);
    if (along.lower() > 0.0) return Root::other;
    all_below = all_below && along.upper() <= 0.0;
  }
  return all_below ? Root::mode : Root::undecided;
}

double motion_width(const Problem& p, const Box& b, int& widest) {
  double largest = -1.0;
  for (int c = 0; c < kDims; ++c) {
    const double w = (b.upper[c] - b.lower[c]) * p.scale[c];
    if (w > largest) {
      largest = w;
      widest = c;
    }
  }
  return largest;
}

Matrix3 rotation_of(const std::array<double, kDims>& x, int chart) {
  const std::array<double, 3>& s = kChartSigns[static_cast<std::size_t>(chart)];
  return Eigen::DiagonalMatrix<double, 3>(s[0], s[1], s[2]) * rotation_from_gibbs(Vector3(x[3], x[4], x[5]));
}

/// The largest | |B_i - S_i| - l_i | at the pose (c, R) (mm).
double bar_residual(const Robot& robot, const SliderHeights& z, const Vector3& c, const Matrix3& R) {
  double worst = 0.0;
  for (int i = 0; i < kLegs; ++i) {
    const Leg& leg = robot.leg(i);
    const Vector3 b = c + R * leg.joint_P;
    worst = std::max(worst, std::abs((b - leg.slider_point_W(z[i])).norm() - leg.bar_length));
  }
  return worst;
}

/// The pose (C, roll-pitch-yaw) of a mode, with angles whose rotation is R to rounding at every
/// pitch. pose_from's asin and its atan2 of two entries that vanish at ry = +-pi/2 lose digits
/// there, up to all of them at pi/2 itself (0.35 mm of bar length at the pose (-23.83, -1.55,
/// 500, -0.0194, pi/2, 0)).
/// Here ry = atan2(R02, hypot(R00, R01)) and rz = atan2(-R01, R00) as there, and rx is read off
/// R (Ry(ry) Rz(rz))^T, which is Rx(rx) up to the rounding of ry and rz: at ry = +-pi/2 it
/// takes up whatever rz made of rx + rz (or rx - rz), so that the three angles give R back.
Pose mode_pose(const Vector3& c, const Matrix3& R) {
  const double ry = std::atan2(R(0, 2), std::hypot(R(0, 0), R(0, 1)));
  const double rz = std::atan2(-R(0, 1), R(0, 0));
  const Matrix3 Rx = R * rotation_from_rpy(0.0, ry, rz).transpose();
  const double rx = std::atan2(Rx(2, 1) - Rx(1, 2), Rx(1, 1) + Rx(2, 2));
  Pose q;
  q << c, rx, ry, rz;
  return q;
}

/// Two proven zeros (of two charts, or two neighbouring boxes) are one when their positions and
/// rotation matrices agree (each is within rounding of its zero); never compared by angles.
bool same_zero(const Vector3& p, const Matrix3& R, const Vector3& q, const Matrix3& S) {
  return (p - q).cwiseAbs().maxCoeff() < 1e-7 && (R - S).cwiseAbs().maxCoeff() < 1e-7;
}

bool same_pose(const AssemblyMode& a, const Vector3& p, const Matrix3& R) {
  return same_zero(a.pose.position(), a.R_WP, p, R);
}

using Clock = std::chrono::steady_clock;

/// Boxes wider than this (mm of joint motion) are not given the Krawczyk test (on the thesis'
/// heights 50 takes two thirds of the time of none and of 10).
constexpr double kKrawczykBelow = 50.0;

/// Boxes narrower than this (mm of joint motion) that stay undecided are tried widened.
constexpr double kInflateBelow = 1.0;

/// Where a box is cut along its widest side (a fraction of it, not 1/2).
constexpr double kCut = 0.4921875;  // 63/128

/// A zero proven unique in a box of a chart: its point, the box's width (mm of joint motion)
/// and what the zero is.
struct Found {
  std::array<double, kDims> x;
  int chart;
  double width;
  Root root;
};

/// The zero in `proven` (a box that the Krawczyk test proved to hold exactly one), found from
/// a box of `width`. Requires a RoundingUpward.
Found found_in(const Problem& p, const Box& proven, double width) {
  const Box zero = contracted_to_zero(p, proven);
  return {middle_of(zero), zero.chart, width, root_in(p, zero)};
}

/// What one box of the search is: excluded, holding one proven zero (`solution`), too small
/// to split, or to be split in two (`children`). Deterministic, so that a replay of the search
/// meets the same boxes. Requires a RoundingUpward.
struct Decision {
  enum class Kind : std::uint8_t { excluded, solution, undecided, split } kind = Kind::excluded;
  Found solution{};
  std::array<Box, 2> children;
};

Decision decide(const Problem& p, Box box, const AssemblyModeOptions& options) {
  Decision d;
  const Arms arms = arms_of(p, box);
  if (!contracted(p, box, arms)) return d;
  int widest = 0;
  const double width = motion_width(p, box, widest);
  // The values' enclosures first: they exclude most boxes, at a fraction of the Krawczyk
  // test's cost (derivatives, an inverse). On wide boxes the Krawczyk operator is wider still:
  // only the enclosures can exclude them.
  const Verdict v = values_over(p, box, arms).excluded ? Verdict::excluded
                    : width > kKrawczykBelow           ? Verdict::undecided
                                                       : krawczyk(p, box);
  if (v == Verdict::excluded) return d;
  if (v == Verdict::unique) {
    d.kind = Decision::Kind::solution;
    d.solution = found_in(p, box, width);
    return d;
  }
  // A zero on or near the box's boundary (a symmetric pose at g = 0 or x = 0, where
  // bisections cut) is never inside a box's interior: the box widened by a quarter on each
  // side may prove it unique there, and then the box holds that zero or none.
  if (width < kInflateBelow) {
    Box wider = box;
    for (int c = 0; c < kDims; ++c) {
      const double q = 0.25 * (box.upper[c] - box.lower[c]);
      wider.lower[c] -= q;
      wider.upper[c] += q;
    }
    if (krawczyk(p, wider) == Verdict::unique) {
      d.kind = Decision::Kind::solution;
      d.solution = found_in(p, wider, width);
      return d;
    }
  }
  if (width < options.min_box_width) {
    d.kind = Decision::Kind::undecided;
    return d;
  }
  // Cut a little off the middle, so that the cuts do not fall on the symmetric poses; a side
  // down to an ulp cannot be cut.
  const double mid = box.lower[widest] + kCut * (box.upper[widest] - box.lower[widest]);
  if (!(mid > box.lower[widest] && mid < box.upper[widest])) {
    d.kind = Decision::Kind::undecided;
    return d;
  }
  d.kind = Decision::Kind::split;
  d.children = {box, box};
  d.children[0].upper[widest] = d.children[1].lower[widest] = mid;
  return d;
}

AssemblyLeaf leaf_of(const Box& b, AssemblyLeaf::Kind kind) { return {b.lower, b.upper, b.chart, kind}; }

/// The branch and prune (depth first, so that memory stays small) from the boxes on `stack`.
std::vector<Found> search(const Problem& p, std::vector<Box> stack, const AssemblyModeOptions& options,
                          const ProgressSink& progress, Clock::time_point start, AssemblyModes& out) {
  std::vector<Found> found;
  const RoundingUpward guard;
  // No proof from a floating-point unit that does not compute as the intervals assume (a
  // library that set flush-to-zero or denormals-are-zero, a rounding mode that did not take):
  // nothing is searched, and the answer says why (as the certifier refuses).
  if (!detail::interval_rounding_is_sound()) {
    out.unsound_arithmetic = true;
    out.unexamined_boxes = static_cast<std::int64_t>(stack.size());
    return found;
  }
  while (!stack.empty()) {
    if (out.boxes >= options.max_boxes ||
        std::chrono::duration<double>(Clock::now() - start).count() > options.time_limit) {
      out.out_of_budget = true;
      break;
    }
    if (progress && out.boxes % 1024 == 0) progress({"assembly modes: boxes", out.boxes, 0});
    const Box box = stack.back();
    stack.pop_back();
    ++out.boxes;
    const Decision d = decide(p, box, options);
    switch (d.kind) {
      case Decision::Kind::excluded:
        if (options.record_leaves) out.leaves.push_back(leaf_of(box, AssemblyLeaf::Kind::excluded));
        break;
      case Decision::Kind::solution:
        if (options.record_leaves) out.leaves.push_back(leaf_of(box, AssemblyLeaf::Kind::solution));
        found.push_back(d.solution);
        break;
      case Decision::Kind::undecided:
        if (options.record_leaves) out.leaves.push_back(leaf_of(box, AssemblyLeaf::Kind::undecided));
        ++out.undecided_boxes;
        break;
      case Decision::Kind::split:
        stack.push_back(d.children[0]);
        stack.push_back(d.children[1]);
        break;
    }
  }
  out.unexamined_boxes = static_cast<std::int64_t>(stack.size());
  return found;
}

/// The equations of `z` and the root boxes of the domain (none when it is empty).
std::pair<Problem, std::vector<Box>> problem_of(const Robot& robot, const SliderHeights& z) {
  Problem p;
  p.robot = &robot;
  p.z = z;
  p.vertical = robot.has_vertical_rails();
  {
    const RoundingUpward guard;
    for (int i = 0; i < kLegs; ++i) {
      const Leg& leg = robot.leg(i);
      p.b[i] = leg.joint_P;
      p.l2[i] = detail::square(Interval(leg.bar_length));
      // S_i as Leg::slider_point_W writes it, enclosed: (P_x, P_y, z_i - o_i) exactly on a
      // vertical rail.
      const Vector3& P = leg.rail_point_W;
      const Vector3& a = leg.rail_direction_W;
      const Interval along = Interval(z[i]) - Interval(leg.encoder_offset);
      const Interval travel = along - Interval(P.z());
      p.s[i] = {Interval(P.x()) + travel * Interval(a.x()), Interval(P.y()) + travel * Interval(a.y()),
                along + travel * (Interval(a.z()) - Interval(1.0))};
      p.a[i] = {Interval(a.x()), Interval(a.y()), Interval(a.z())};
    }
  }
  // The domain of C: within l_i + |B'_i| of every slider (|C - S_i| <= |B_i - S_i| + |B_i - C|),
  // and no higher than |B'_i| above it along a vertical rail (the slider is above its joint:
  // a_i . (C - S_i) <= |B'_i|, which on a rail tilted by theta_i allows at most
  // |B'_i| + sin(theta_i) (l_i + |B'_i|) above it); 1 mm wider for the rounding of these bounds.
  std::array<double, 3> lo{-1e300, -1e300, -1e300}, hi{1e300, 1e300, 1e300};
  for (int i = 0; i < kLegs; ++i) {
    const Leg& leg = robot.leg(i);
    const double reach = leg.bar_length + p.b[i].norm() + 1.0;
    const double tilt = std::hypot(leg.rail_direction_W.x(), leg.rail_direction_W.y());
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::max(lo[c], p.s[i][c].lower() - reach);
      hi[c] = std::min(hi[c], p.s[i][c].upper() + (c == 2 ? p.b[i].norm() + tilt * reach + 1.0 : reach));
    }
  }
  const double s2 = 2.0 * robot.joint_radius();
  p.scale = {1.0, 1.0, 1.0, s2, s2, s2};
  std::vector<Box> roots;
  if (lo[0] <= hi[0] && lo[1] <= hi[1] && lo[2] <= hi[2]) {
    for (int chart = 3; chart >= 0; --chart) {
      Box b;
      b.chart = chart;
      for (int c = 0; c < 3; ++c) {
        b.lower[c] = lo[c];
        b.upper[c] = hi[c];
        b.lower[3 + c] = -kChartHalfSide;
        b.upper[3 + c] = kChartHalfSide;
      }
      roots.push_back(b);
    }
  }
  return {p, roots};
}

bool contains(const Box& outer, const AssemblyLeaf& leaf) {
  if (outer.chart != leaf.chart) return false;
  for (int c = 0; c < kDims; ++c)
    if (leaf.lower[c] < outer.lower[c] || leaf.upper[c] > outer.upper[c]) return false;
  return true;
}

/// The replay of the search below `box`, given the recorded leaves inside it: the first gap.
std::optional<std::string> replay(const Problem& p, const Box& box, std::vector<const AssemblyLeaf*> leaves,
                                  const AssemblyModes& modes, const AssemblyModeOptions& options) {
  const Decision d = decide(p, box, options);
  const auto recorded = [&](AssemblyLeaf::Kind kind) {
    return leaves.size() == 1 && leaves[0]->kind == kind && leaves[0]->lower == box.lower &&
           leaves[0]->upper == box.upper;
  };
  switch (d.kind) {
    case Decision::Kind::excluded:
      if (recorded(AssemblyLeaf::Kind::excluded)) return std::nullopt;
      break;
    case Decision::Kind::undecided:
      if (recorded(AssemblyLeaf::Kind::undecided)) return std::nullopt;
      break;
    case Decision::Kind::solution: {
      if (!recorded(AssemblyLeaf::Kind::solution)) break;
      // Its zero is proven again to be the other root (a slider below its joint), or it is a
      // reported mode, or a reported zero whose root is undecided.
      if (d.solution.root == Root::other) return std::nullopt;
      const Vector3 c(d.solution.x[0], d.solution.x[1], d.solution.x[2]);
      const Matrix3 R = rotation_of(d.solution.x, d.solution.chart);
      const auto same = [&](const AssemblyMode& m) { return same_pose(m, c, R); };
      if (std::any_of(modes.solutions.begin(), modes.solutions.end(), same)) return std::nullopt;
      if (d.solution.root == Root::undecided &&
          std::any_of(modes.undecided_zeros.begin(), modes.undecided_zeros.end(), same))
        return std::nullopt;
      return "the zero proven in a box, at " + std::to_string(c.x()) + ", " + std::to_string(c.y()) + ", " +
             std::to_string(c.z()) + " mm, is not among the modes reported";
    }
    case Decision::Kind::split: {
      if (leaves.empty()) break;
      std::array<std::vector<const AssemblyLeaf*>, 2> part;
      for (const AssemblyLeaf* l : leaves) {
        if (contains(d.children[0], *l))
          part[0].push_back(l);
        else if (contains(d.children[1], *l))
          part[1].push_back(l);
        else
          return "a recorded box lies in neither half of the box it was split from";
      }
      leaves.clear();
      leaves.shrink_to_fit();
      // In the search's order (its stack takes the second half first).
      for (int k = 1; k >= 0; --k)
        if (std::optional<std::string> gap = replay(p, d.children[k], std::move(part[k]), modes, options)) return gap;
      return std::nullopt;
    }
  }
  std::string where = "chart " + std::to_string(box.chart) + ", C in [" + std::to_string(box.lower[0]) + ", " +
                      std::to_string(box.upper[0]) + "] x [" + std::to_string(box.lower[1]) + ", " +
                      std::to_string(box.upper[1]) + "] x [" + std::to_string(box.lower[2]) + ", " +
                      std::to_string(box.upper[2]) + "] mm";
  return "the box at " + where + " is not decided as the record says (" + std::to_string(leaves.size()) +
         " recorded boxes in it)";
}

}  // namespace

std::optional<std::string> find_assembly_mode_error(const SliderHeights& z, const AssemblyModeOptions& o) {
  for (int i = 0; i < kLegs; ++i) {
    if (!std::isfinite(z[i])) return "the height of slider " + std::to_string(i + 1) + " is not a finite number";
    // Far beyond that, a millimetre is below the doubles' spacing and no box could be split.
    if (!(std::abs(z[i]) <= kMaxAssemblyModeHeight)) {
      char value[32];
      std::snprintf(value, sizeof value, "%g", z[i]);
      return "the height of slider " + std::to_string(i + 1) + " is " + value +
             " mm: heights must be within 1e6 mm of the floor, either side";
    }
  }
  if (o.max_boxes <= 0) return "the box budget must be at least 1, got " + std::to_string(o.max_boxes);
  if (!(o.time_limit > 0.0) || !std::isfinite(o.time_limit))
    return "the time limit must be a positive number of seconds";
  if (!(o.min_box_width > 0.0) || !std::isfinite(o.min_box_width)) return "the smallest box width must be positive";
  return std::nullopt;
}

AssemblyModes all_assembly_modes(const Robot& robot, const SliderHeights& z, const AssemblyModeOptions& options,
                                 const ProgressSink& progress) {
  if (std::optional<std::string> e = find_assembly_mode_error(z, options)) throw std::invalid_argument(*e);
  const Clock::time_point start = Clock::now();
  AssemblyModes out;
  auto [p, roots] = problem_of(robot, z);
  const std::vector<Found> found = search(p, std::move(roots), options, progress, start, out);
  // In round-to-nearest again: the zeros, merged across charts (the same zero found in two
  // charts, or from two neighbouring boxes, is one), their checks and figures. The modes and
  // the other roots first: a zero whose root one box leaves undecided and another proves is
  // proven.
  std::vector<std::pair<Vector3, Matrix3>> other_roots;
  for (const Root kind : {Root::mode, Root::other, Root::undecided}) {
    for (const Found& f : found) {
      if (f.root != kind) continue;
      const Vector3 c(f.x[0], f.x[1], f.x[2]);
      const Matrix3 R = rotation_of(f.x, f.chart);
      const auto same = [&](const AssemblyMode& m) { return same_pose(m, c, R); };
      if (std::any_of(out.solutions.begin(), out.solutions.end(), same) ||
          std::any_of(out.undecided_zeros.begin(), out.undecided_zeros.end(), same))
        continue;
      if (kind == Root::other) {
        other_roots.emplace_back(c, R);
        continue;
      }
      if (kind == Root::undecided && std::any_of(other_roots.begin(), other_roots.end(),
                                                 [&](const auto& o) { return same_zero(o.first, o.second, c, R); }))
        continue;
      AssemblyMode m;
      m.pose = mode_pose(c, R);
      m.R_WP = R;
      m.box_width = f.width;
      const IkResult ik = inverse_kinematics(robot, c, R);
      m.residual = bar_residual(robot, z, c, R);
      m.check = check_pose(robot, m.pose, ik);
      m.condition_number = ik.intersects() ? phi_q_condition_number(robot, ik) : 0.0;
      (kind == Root::mode ? out.solutions : out.undecided_zeros).push_back(m);
    }
  }
  out.complete =
      !out.unsound_arithmetic && !out.out_of_budget && out.undecided_boxes == 0 && out.undecided_zeros.empty();
  if (out.unsound_arithmetic)
    out.note =
        "refused: this processor's floating-point unit does not round upward as asked, or flushes subnormal "
        "numbers to zero (FTZ/DAZ), so no enclosure could be trusted and nothing was searched";
  else if (out.out_of_budget)
    out.note = "the budget ran out with " + std::to_string(out.unexamined_boxes) + " boxes not examined";
  else if (out.undecided_boxes > 0)
    out.note = std::to_string(out.undecided_boxes) + " boxes stayed undecided at the smallest width";
  if (!out.unsound_arithmetic && !out.undecided_zeros.empty()) {
    std::string where;
    for (const AssemblyMode& m : out.undecided_zeros) {
      char pose[160];
      std::snprintf(pose, sizeof pose, "%s[%.4f, %.4f, %.4f, %.4f, %.4f, %.4f]", where.empty() ? "" : ", ", m.pose[0],
                    m.pose[1], m.pose[2], m.pose[3], m.pose[4], m.pose[5]);
      where += pose;
    }
    out.note += std::string(out.note.empty() ? "" : "; ") + std::to_string(out.undecided_zeros.size()) +
                (out.undecided_zeros.size() == 1 ? " proven zero" : " proven zeros") +
                " of the bar equations with a bar horizontal to within rounding, whose slider cannot be told above "
                "its joint (a mode) or below it (the other root): " +
                where;
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

std::optional<std::string> find_completeness_gap(const Robot& robot, const SliderHeights& z, const AssemblyModes& modes,
                                                 const AssemblyModeOptions& options) {
  if (!options.record_leaves) return "the search did not record its boxes (AssemblyModeOptions::record_leaves)";
  if (modes.unsound_arithmetic) return "the search refused: the floating-point unit failed the rounding probe";
  if (modes.out_of_budget) return "the search stopped before every box was examined";
  const auto [p, roots] = problem_of(robot, z);
  std::vector<const AssemblyLeaf*> all;
  all.reserve(modes.leaves.size());
  for (const AssemblyLeaf& l : modes.leaves) all.push_back(&l);
  const RoundingUpward guard;
  if (!detail::interval_rounding_is_sound()) return "the floating-point unit fails the rounding probe: no replay";
  for (const Box& root : roots) {
    std::vector<const AssemblyLeaf*> mine;
    for (const AssemblyLeaf* l : all)
      if (l->chart == root.chart) mine.push_back(l);
    if (std::optional<std::string> gap = replay(p, root, std::move(mine), modes, options)) return gap;
  }
  if (modes.undecided_boxes > 0) return std::to_string(modes.undecided_boxes) + " boxes are undecided";
  if (!modes.undecided_zeros.empty()) return std::to_string(modes.undecided_zeros.size()) + " zeros are undecided";
  return std::nullopt;
}

std::optional<std::size_t> solution_at(const AssemblyModes& modes, const Pose& pose) {
  const Matrix3 R = platform_rotation(pose);
  for (std::size_t k = 0; k < modes.solutions.size(); ++k) {
    const AssemblyMode& m = modes.solutions[k];
    if ((m.pose.position() - pose.position()).norm() < 1e-6 && Eigen::AngleAxisd(m.R_WP.transpose() * R).angle() < 1e-6)
      return k;
  }
  return std::nullopt;
}

}  // namespace hexaglide
