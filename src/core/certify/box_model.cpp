#include "hexaglide/certify/box_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "certify/box_model_detail.hpp"
#include "hexaglide/certify/certify.hpp"
#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide {

namespace detail {

namespace {

/// v moved `steps` ulps towards `to`: a bound that survives a libm result off by an ulp.
double nudged(double v, double to, int steps) {
  for (int k = 0; k < steps; ++k) v = std::nextafter(v, to);
  return v;
}

BoxModel::Vec enclosed_difference(const Vector3& a, const Vector3& b) {
  return {Interval(a.x()) - Interval(b.x()), Interval(a.y()) - Interval(b.y()), Interval(a.z()) - Interval(b.z())};
}

double largest_norm(const BoxModel::Vec& v) {
  return std::sqrt(mag(v[0]) * mag(v[0]) + mag(v[1]) * mag(v[1]) + mag(v[2]) * mag(v[2]));
}

/// The base hexagon's sides' outward unit normals, at 0, 60, ..., 300 deg (each side at the
/// apothem from the centre), enclosed.
std::array<std::array<Interval, 2>, 6> hexagon_normals(const BoxModel& m) {
  const Interval half(0.5), zero(0.0), one(1.0);
  return {{{one, zero}, {half, m.sqrt3_2}, {-half, m.sqrt3_2}, {-one, zero}, {-half, -m.sqrt3_2}, {half, -m.sqrt3_2}}};
}

}  // namespace

BoxModel::BoxModel(const Robot& r, double max_angle_, double min_bar_angle_)
    : robot(&r), max_angle(max_angle_), min_bar_angle(min_bar_angle_) {
  // Transcendental functions in round-to-nearest (before the guard), then widened by a few
  // ulps: glibc's tan and sin are within an ulp.
  const double inf = std::numeric_limits<double>::infinity();
  const double t = std::tan(0.5 * max_angle);
  const double t_up = nudged(t, inf, 4), t_lo = nudged(t, 0.0, 4);
  const double s_lo = min_bar_angle > 0.0 ? std::max(0.0, nudged(std::sin(min_bar_angle), 0.0, 4)) : 0.0;
  const double s_up = min_bar_angle > 0.0 ? nudged(std::sin(min_bar_angle), inf, 4) : 0.0;
  if (std::optional<std::string> e = find_certify_robot_error(r)) throw std::invalid_argument(*e);
  RoundingUpward guard;
  rail_bottom = r.rail_bottom();
  rail_length = r.parameters().rail_length;
  rail_top_i = Interval(rail_bottom) + Interval(rail_length);
  rail_top = rail_top_i.upper();
  bool equal_bars = true;
  bar_length_product = Interval(1.0);
  double largest_offset = 0.0, lowest_slider_top = inf;
  for (int i = 0; i < kLegs; ++i) {
    const Leg& leg = r.leg(i);
    b_P[i] = leg.joint_P;
    gx[i] = leg.rail_point_W.x();
    gy[i] = leg.rail_point_W.y();
    const Interval l(leg.bar_length);
    l2[i] = square(l);
    min_bar_rise2[i] = Interval(square(Interval(s_lo) * l).lower());
    min_bar_rise2_upper[i] = square(Interval(s_up) * l).upper();
    bar_length_product *= l;
    equal_bars = equal_bars && leg.bar_length == r.bar_length(0);
    slider_bottom[i] = Interval(leg.rail_point_W.z());
    slider_top_i[i] = slider_bottom[i] + Interval(rail_length);
    slider_top[i] = slider_top_i[i].upper();
    bottom_offset[i] = slider_bottom[i] - Interval(rail_bottom);
    largest_offset = std::max(largest_offset, mag(bottom_offset[i]));
    lowest_slider_top = std::min(lowest_slider_top, slider_top[i]);
  }
  // Equal bars: l^6 as the thesis' robot has always had it (its figures to the last bit).
  if (equal_bars) bar_length_product = boost::numeric::pow(Interval(r.bar_length(0)), 6);
  p_P = platform_points_P(r);
  gibbs_max2 = square(Interval(t_up)).upper();
  gibbs_inner2 = square(Interval(t_lo)).lower();
  sqrt3_2 = sqrt(Interval(3.0)) / Interval(2.0);
  apothem = Interval(r.parameters().base_radius) * sqrt3_2;
  double bb = 0.0, pb = 0.0, pp = 0.0;
  for (int j = 0; j < kLegs; ++j)
    for (int i = 0; i < kLegs; ++i) {
      b_minus_b[j][i] = enclosed_difference(b_P[j], b_P[i]);
      bb = std::max(bb, largest_norm(b_minus_b[j][i]));
    }
  for (int k = 0; k < 15; ++k) {
    for (int i = 0; i < kLegs; ++i) {
      p_minus_b[k][i] = enclosed_difference(p_P[k], b_P[i]);
      pb = std::max(pb, largest_norm(p_minus_b[k][i]));
    }
    for (int k2 = 0; k2 < 15; ++k2) {
      p_minus_p[k][k2] = enclosed_difference(p_P[k], p_P[k2]);
      pp = std::max(pp, largest_norm(p_minus_p[k][k2]));
    }
  }
  // |(R v)_z| <= |v| and 0 <= w <= l_i: a pair whose terms can never conflict is skipped.
  const double z_top = rail_bottom + rail_length;
  slider_vs_top = pb + largest_offset > 0.999 * rail_length;
  floor_vs_slider = pb + r.longest_bar_length() > 0.999 * lowest_slider_top;
  floor_vs_top = pp > 0.999 * z_top;
}

BoxIntervals intervals_of(const PoseBox& box) {
  return {Interval(box.x.lower, box.x.upper), Interval(box.y.lower, box.y.upper),
          Interval(box.g[0].lower, box.g[0].upper), Interval(box.g[1].lower, box.g[1].upper),
          Interval(box.g[2].lower, box.g[2].upper)};
}

bool surely_outside(const BoxModel& m, const BoxIntervals& b, const Rotation<Interval>& R, const Legs<Interval>& legs) {
  // The rotation angle: every g of the box has |g| > tan(max_angle / 2).
  if ((square(b.g1) + square(b.g2) + square(b.g3)).lower() > m.gibbs_max2) return true;
  // Condition 1: every bar reaches its rail (radicand >= 0); and the bar-angle limit.
  for (int i = 0; i < kLegs; ++i) {
    if (legs.rad[i].upper() < 0.0) return true;
    if (m.min_bar_angle > 0.0 && legs.rad[i].upper() < m.min_bar_rise2[i].lower()) return true;
  }
  // Condition 3, horizontally: every platform point inside the base hexagon.
  const std::array<std::array<Interval, 2>, 6> normals = hexagon_normals(m);
  for (int k = 0; k < 15; ++k) {
    const Interval px = b.x + rotate_component(R, 0, m.p_P[k]);
    const Interval py = b.y + rotate_component(R, 1, m.p_P[k]);
    for (const auto& n : normals)
      if ((px * n[0] + py * n[1]).lower() > m.apothem.upper()) return true;
  }
  // The conditions linear in the height z of C leave no z: some lower bound on z (a slider
  // at the bottom of its rail, z + r_iz + w_i >= P_i,z; a platform point above the floor,
  // z + (R p)_z > 0) exceeds some upper bound (a slider at the top, z + r_jz + w_j <= P_j,z +
  // h_g; a point below the prism's top, z + (R p)_z <= z_g + h_g) at every point of the box.
  // Each pair is one expression, so that the rotation enters once; the rails' own bottoms enter
  // as their offsets from z_g (0 on the thesis' robot).
  const Interval h_g(m.rail_length), top(m.rail_top);
  for (int i = 0; i < kLegs; ++i)
    for (int j = 0; j < kLegs; ++j)
      if (i != j && (rotate_component(R, 2, m.b_minus_b[j][i]) + legs.w[j] - legs.w[i] - h_g +
                     (m.bottom_offset[i] - m.bottom_offset[j]))
                            .lower() > 0.0)
        return true;
  if (m.slider_vs_top)
    for (int i = 0; i < kLegs; ++i)
      for (int k = 0; k < 15; ++k)
        if ((rotate_component(R, 2, m.p_minus_b[k][i]) - legs.w[i] - h_g + m.bottom_offset[i]).lower() > 0.0)
          return true;
  if (m.floor_vs_slider)
    for (int k = 0; k < 15; ++k)
      for (int j = 0; j < kLegs; ++j)
        if ((legs.w[j] - rotate_component(R, 2, m.p_minus_b[k][j]) - Interval(m.slider_top[j])).lower() > 0.0)
          return true;
  if (m.floor_vs_top)
    for (int k = 0; k < 15; ++k)
      for (int k2 = 0; k2 < 15; ++k2)
        if ((rotate_component(R, 2, m.p_minus_p[k2][k]) - top).lower() > 0.0) return true;
  return false;
}

bool surely_inside(const BoxModel& m, const BoxIntervals& b, const Rotation<Interval>& R, const Legs<Interval>& legs) {
  // Condition 1 with room: the radicand above 0 (above the bar-angle limit's) everywhere.
  for (int i = 0; i < kLegs; ++i) {
    if (!(legs.rad[i].lower() > 0.0)) return false;
    if (m.min_bar_angle > 0.0 && !(legs.rad[i].lower() > m.min_bar_rise2_upper[i])) return false;
  }
  const std::array<std::array<Interval, 2>, 6> normals = hexagon_normals(m);
  for (int k = 0; k < 15; ++k) {
    const Interval px = b.x + rotate_component(R, 0, m.p_P[k]);
    const Interval py = b.y + rotate_component(R, 1, m.p_P[k]);
    for (const auto& n : normals)
      if (!((px * n[0] + py * n[1]).upper() < m.apothem.lower())) return false;
  }
  return true;
}

bool contracted_to_workspace(const BoxModel& m, PoseBox& box) {
  // The ball |g|^2 <= tan(max_angle / 2)^2: each g_k^2 at most that less the others' smallest.
  for (int k = 0; k < 3; ++k) {
    Interval rest(m.gibbs_max2);
    for (int o = 0; o < 3; ++o)
      if (o != k) rest -= square(Interval(mig(Interval(box.g[o].lower, box.g[o].upper))));
    if (rest.upper() < 0.0) return false;
    const double reach = sqrt_upward(rest.upper());
    box.g[k].lower = std::max(box.g[k].lower, -reach);
    box.g[k].upper = std::min(box.g[k].upper, reach);
    if (!(box.g[k].lower <= box.g[k].upper)) return false;
  }
  // Every bar reaches its rail: dx^2 <= l^2 - (the bar-angle limit's rise)^2 - dy^2, and so on.
  const BoxIntervals b = intervals_of(box);
  const Rotation<Interval> R = rotation_from_gibbs(b.g1, b.g2, b.g3);
  for (int i = 0; i < kLegs; ++i) {
    const Interval rx = rotate_component(R, 0, m.b_P[i]), ry = rotate_component(R, 1, m.b_P[i]);
    for (int c = 0; c < 2; ++c) {
      Range& own = c == 0 ? box.x : box.y;
      const Range& other = c == 0 ? box.y : box.x;
      const Interval d_other =
          Interval(other.lower, other.upper) + (c == 0 ? ry : rx) - Interval(c == 0 ? m.gy[i] : m.gx[i]);
      const Interval rest = m.l2[i] - m.min_bar_rise2[i] - square(Interval(mig(d_other)));
      if (rest.upper() < 0.0) return false;
      const double reach = sqrt_upward(rest.upper());
      const Interval allowed = Interval(-reach, reach) - (c == 0 ? rx : ry) + Interval(c == 0 ? m.gx[i] : m.gy[i]);
      own.lower = std::max(own.lower, allowed.lower());
      own.upper = std::min(own.upper, allowed.upper());
      if (!(own.lower <= own.upper)) return false;
    }
  }
  return true;
}

HeightRange height_range(const BoxModel& m, const Rotation<Interval>& R, const Legs<Interval>& legs) {
  // The tightest bounds, each taken on its inner side.
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
  const Interval top = m.rail_top_i;
  for (int i = 0; i < kLegs; ++i) {
    const Interval rise = legs.r[i][2] + legs.w[i];
    lower = std::max(lower, (m.slider_bottom[i] - rise).upper());
    upper = std::min(upper, (m.slider_top_i[i] - rise).lower());
  }
  for (int k = 0; k < 15; ++k) {
    const Interval pz = rotate_component(R, 2, m.p_P[k]);
    lower = std::max(lower, (-pz).upper());
    upper = std::min(upper, (top - pz).lower());
  }
  return {lower, upper};
}

}  // namespace detail

bool box_may_hold_workspace_pose(const Robot& robot, const PoseBox& box, double max_angle, double min_bar_angle) {
  const detail::BoxModel model(robot, max_angle, min_bar_angle);
  detail::RoundingUpward guard;
  const detail::BoxIntervals b = detail::intervals_of(box);
  const detail::Rotation<detail::Interval> R = detail::rotation_from_gibbs(b.g1, b.g2, b.g3);
  const detail::Legs<detail::Interval> legs = detail::evaluate_legs(model, b.x, b.y, R, false);
  return !detail::surely_outside(model, b, R, legs);
}

}  // namespace hexaglide
