#pragma once
/// The kinematics of docs/model.md over a box of (x, y, g): Phi_q's rows and the workspace
/// conditions that do not depend on the height, evaluated in interval arithmetic
/// (internal to the certifier). g is the Gibbs vector: R = ((1 - g.g) I + 2 g g^T + 2 [g]x) /
/// (1 + g.g), rotation angle 2 atan |g|, so that only + - * / and sqrt are needed.
#include <array>
#include <type_traits>

#include "certify/interval.hpp"
#include "hexaglide/certify/pose_box.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide::detail {

using Row = std::array<Interval, 6>;
using IntervalMatrix = std::array<Row, 6>;

/// The robot's constants as the box computations use them (computed once per robot), each leg
/// its own (docs/model.md "The machine as built"). The boxes leave C's height out, which only
/// vertical rails allow (Phi_q then does not depend on it): the robot must have them
/// (find_certify_robot_error).
struct BoxModel {
  /// `max_angle`: the rotation-angle limit (rad, in (0, pi)); `min_bar_angle` (rad, >= 0).
  /// Throws std::invalid_argument with find_certify_robot_error's message for a robot whose
  /// rails are not all vertical.
  BoxModel(const Robot& robot, double max_angle, double min_bar_angle);

  const Robot* robot;
  double max_angle;
  double min_bar_angle;
  std::array<Vector3, kLegs> b_P;    ///< joints B'_i, platform frame
  std::array<double, kLegs> gx, gy;  ///< the rails' axes (x, y): P_i's
  std::array<Vector3, 15> p_P;       ///< the fifteen platform points (platform_points_P)
  std::array<Interval, kLegs> l2;    ///< l_i^2, enclosed
  /// (l_i sin(min_bar_angle))^2 enclosed from below (0 when no limit), and an upper bound on it
  /// (the inside test's side).
  std::array<Interval, kLegs> min_bar_rise2;
  std::array<double, kLegs> min_bar_rise2_upper;
  /// l_1 l_2 ... l_6, enclosed: det(Phi_q) is the determinant of the rows [d_i, r_i x d_i]
  /// (d_i = l_i n_i) divided by it.
  Interval bar_length_product;
  double gibbs_max2;    ///< an upper bound on tan(max_angle / 2)^2
  double gibbs_inner2;  ///< a lower bound on tan(max_angle / 2)^2 (witnesses stay inside)
  Interval apothem;     ///< r_b sqrt(3) / 2, enclosed
  Interval sqrt3_2;     ///< sqrt(3) / 2, enclosed
  /// The base's floor height z_g, the prism's top (z_g + h_g, rounded up: pruning's side) and h_g.
  double rail_bottom, rail_top, rail_length;
  Interval rail_top_i;  ///< z_g + h_g, enclosed
  /// Each rail's ends: P_i,z and P_i,z + h_g (enclosed, and the latter rounded up), and
  /// P_i,z - z_g (enclosed: exactly 0 on the thesis' robot) for the pairs of the height
  /// conditions.
  std::array<Interval, kLegs> slider_bottom, slider_top_i, bottom_offset;
  std::array<double, kLegs> slider_top;
  /// Differences of platform points, enclosed: joint j minus joint i, point k minus joint i,
  /// point k' minus point k (for the height conditions' pairs).
  using Vec = std::array<Interval, 3>;
  std::array<std::array<Vec, kLegs>, kLegs> b_minus_b;
  std::array<std::array<Vec, kLegs>, 15> p_minus_b;
  std::array<std::array<Vec, 15>, 15> p_minus_p;
  // Which pairs of the height conditions can ever conflict (a cheap static filter: a pair
  // that can never prune is skipped; skipping is always sound).
  bool slider_vs_top = false, floor_vs_slider = false, floor_vs_top = false;
};

/// R(g) over intervals (or duals): the rotation's 3 x 3 entries.
template <class S>
using Rotation = std::array<std::array<S, 3>, 3>;

template <class S>
Rotation<S> rotation_from_gibbs(const S& g1, const S& g2, const S& g3) {
  const S a = square(g1), b = square(g2), c = square(g3);
  const S den = Interval(1.0) + a + b + c;
  const Interval two(2.0);
  Rotation<S> R;
  R[0][0] = (Interval(1.0) + a - b - c) / den;
  R[1][1] = (Interval(1.0) - a + b - c) / den;
  R[2][2] = (Interval(1.0) - a - b + c) / den;
  R[0][1] = two * (g1 * g2 - g3) / den;
  R[1][0] = two * (g1 * g2 + g3) / den;
  R[0][2] = two * (g1 * g3 + g2) / den;
  R[2][0] = two * (g1 * g3 - g2) / den;
  R[1][2] = two * (g2 * g3 - g1) / den;
  R[2][1] = two * (g2 * g3 + g1) / den;
  return R;
}

/// Component `row` of R v for a constant vector v (zero components cost nothing).
template <class S>
S rotate_component(const Rotation<S>& R, int row, const Vector3& v) {
  S s(Interval(0.0));
  for (int c = 0; c < 3; ++c)
    if (v[c] != 0.0) s = s + R[row][c] * Interval(v[c]);
  return s;
}

/// Component `row` of R v for an enclosed vector v.
template <class S>
S rotate_component(const Rotation<S>& R, int row, const std::array<Interval, 3>& v) {
  S s(Interval(0.0));
  for (int c = 0; c < 3; ++c)
    if (v[c].lower() != 0.0 || v[c].upper() != 0.0) s = s + R[row][c] * v[c];
  return s;
}

/// Per leg: r = R B'_i (joint about C), the horizontal offset (dx, dy) of the joint from its
/// rail, the radicand l_i^2 - dx^2 - dy^2, its square root w (the bar's rise), and row i of
/// Phi_q times l_i: [dx, dy, -w, (r x d)^T] with d = (dx, dy, -w) = l_i n_i (docs/model.md).
template <class S>
struct Legs {
  std::array<std::array<S, 3>, kLegs> r;
  std::array<S, kLegs> rad, w;
  std::array<std::array<S, 6>, kLegs> rows;
  /// On duals: legs whose w is treated as a variable of its own, over its natural enclosure
  /// (its derivative 1 / (2 w) is unbounded where the bar may be horizontal): their rows'
  /// derivatives are taken with w fixed, and row i depends on w_i through
  /// w_coefficients(i) = [0, 0, -1, -r_y, r_x, 0] (the rows are affine in w).
  std::array<bool, kLegs> decoupled{};
};

template <class S>
Legs<S> evaluate_legs(const BoxModel& m, const S& x, const S& y, const Rotation<S>& R, bool with_rows) {
  Legs<S> out;
  for (int i = 0; i < kLegs; ++i) {
    auto& r = out.r[i];
    for (int k = 0; k < 3; ++k) r[k] = rotate_component(R, k, m.b_P[i]);
    const S ex = x - Interval(m.gx[i]);  // C minus the rail, horizontally
    const S ey = y - Interval(m.gy[i]);
    const S dx = ex + r[0];
    const S dy = ey + r[1];
    out.rad[i] = m.l2[i] - square(dx) - square(dy);  // thesis eq. 4.4
    out.w[i] = sqrt(out.rad[i]);
    if constexpr (std::is_same_v<S, Dual>) {
      if (!out.w[i].bounded) {
        out.w[i] = Dual(out.w[i].v);
        out.decoupled[i] = true;
      }
    }
    if (!with_rows) continue;
    const S& w = out.w[i];
    // r x d with d = (dx, dy, -w); in the third component r_x r_y cancels: r_x ey - r_y ex.
    out.rows[i] = {dx, dy, -w, -(r[1] * w) - r[2] * dy, r[2] * dx + r[0] * w, r[0] * ey - r[1] * ex};
  }
  return out;
}

/// The box's coordinates as intervals.
struct BoxIntervals {
  Interval x, y, g1, g2, g3;
};
BoxIntervals intervals_of(const PoseBox& box);

/// True when no pose of the box can be in the workspace (docs/model.md "Workspace for a fixed orientation", the
/// conditions that only depend on x, y and the orientation) with a rotation angle within the
/// limit: every test is an interval test and prunes only what is surely outside.
/// `legs` and `R` are the box's natural enclosures.
bool surely_outside(const BoxModel& m, const BoxIntervals& b, const Rotation<Interval>& R, const Legs<Interval>& legs);

/// True when every pose of the box, at a height that height_range allows over the whole box,
/// is in the workspace (the opposite of surely_outside, each test on its inner side): every
/// bar reaches its rail with room (and keeps min_bar_angle), every platform point is strictly
/// inside the base hexagon. The rotation-angle limit is not tested.
bool surely_inside(const BoxModel& m, const BoxIntervals& b, const Rotation<Interval>& R, const Legs<Interval>& legs);

/// The box shrunk to the part that may hold a pose of the workspace within the angle limit
/// (the ball of Gibbs vectors; every bar reaching its rail, with min_bar_angle's rise): only
/// points surely outside are removed. False when nothing is left. Requires a RoundingUpward.
bool contracted_to_workspace(const BoxModel& m, PoseBox& box);

/// The range of heights of C allowed, at every pose of the box, by the conditions linear in
/// z: sliders on their rails, platform below the prism's top and above the floor, each bound
/// taken on its inner side. At one point (x, y, g as thin intervals) it is that point's range.
/// Empty (lower > upper) when none.
struct HeightRange {
  double lower, upper;
};
HeightRange height_range(const BoxModel& m, const Rotation<Interval>& R, const Legs<Interval>& legs);

}  // namespace hexaglide::detail
