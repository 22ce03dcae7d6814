#include "hexaglide/certify/examine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/LU>

#include "certify/examine_detail.hpp"

namespace hexaglide::detail {

namespace {

/// The middle of a coordinate's range, inside it whatever the rounding.
double middle_of(const Range& r) { return std::clamp(0.5 * (r.lower + r.upper), r.lower, r.upper); }

std::array<double, kBoxDims> middle_of(const PoseBox& box) {
  std::array<double, kBoxDims> p{};
  for (int k = 0; k < kBoxDims; ++k) p[k] = middle_of(coordinate(box, k));
  return p;
}

/// Phi_q's rows (row i times l_i) over the thin box at point p.
Matrix6Of<Interval> rows_at(const BoxModel& m, const std::array<double, kBoxDims>& p) {
  const Rotation<Interval> R = rotation_from_gibbs(point(p[2]), point(p[3]), point(p[4]));
  return evaluate_legs(m, point(p[0]), point(p[1]), R, true).rows;
}

/// The rows over the box as duals: natural enclosures and the derivatives' enclosures.
Legs<Dual> dual_legs(const BoxModel& m, const BoxIntervals& b) {
  const Dual g1 = Dual::variable(b.g1, 2), g2 = Dual::variable(b.g2, 3), g3 = Dual::variable(b.g3, 4);
  const Rotation<Dual> R = rotation_from_gibbs(g1, g2, g3);
  return evaluate_legs(m, Dual::variable(b.x, 0), Dual::variable(b.y, 1), R, true);
}

/// Box coordinate k minus the middle: the range the mean-value form multiplies by.
Interval offset(const PoseBox& box, int k, double middle) {
  const Range& r = coordinate(box, k);
  return Interval(r.lower, r.upper) - Interval(middle);
}

/// w_i over the box minus w_i at the middle, for a decoupled leg.
Interval w_offset(const Legs<Dual>& legs, const Matrix6Of<Interval>& mid_rows, int i) {
  return legs.w[i].v + mid_rows[i][2];  // mid_rows[i][2] = -w_i(middle)
}

/// Row i's coefficients of w_i, [0, 0, -1, -r_y, r_x, 0], over the box.
std::array<Interval, 6> w_coefficients(const Legs<Dual>& legs, int i) {
  return {Interval(0.0), Interval(0.0), Interval(-1.0), -legs.r[i][1].v, legs.r[i][0].v, Interval(0.0)};
}

/// Width in mm of joint motion: a change dg of the Gibbs vector turns the platform by about
/// 2 dg rad, which moves a joint by 2 s_2 dg.
std::array<double, kBoxDims> motion_widths(const BoxModel& m, const PoseBox& box) {
  std::array<double, kBoxDims> w{};
  for (int k = 0; k < kBoxDims; ++k) w[k] = coordinate(box, k).width() * (k < 2 ? 1.0 : 2.0 * m.robot->joint_radius());
  return w;
}

double up(double a, double b) { return (Interval(a) + Interval(b)).upper(); }
double up_times(double a, double b) { return (Interval(a) * Interval(b)).upper(); }

/// The regularity test. True when every matrix Phi_q(p), p in the box, is regular: with C the
/// inverse of Phi_q at the middle, |I - C Phi_q(p)| <= e entrywise and rho(e) < 1. e is the
/// smaller of the natural bound |I - C A(box)| and the preconditioned mean-value bound
/// |I - C A(mid)| + sum_k |C dA/dp_k(box)| r_k (+ |C[:, i]| |c_i| r_wi for a decoupled leg).
/// Fills `weight` (each coordinate's term of the mean-value bound, the decoupled legs' terms
/// shared out by how much each coordinate moves their radicand) and `relative`, the
/// first-order relative change of det over the box, sum_k |tr(C dA/dp_k)| r_k.
bool preconditioned_regular(const Matrix6Of<Interval>& mid_rows, const Legs<Dual>& legs, const PoseBox& box,
                            const std::array<double, kBoxDims>& mid, std::array<double, kBoxDims>& weight,
                            double& relative) {
  Matrix6 a_mid;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a_mid(i, j) = mid_rows[i][j].lower();
  const Matrix6 C = Eigen::PartialPivLU<Matrix6>(a_mid).inverse();
  relative = std::numeric_limits<double>::infinity();
  weight.fill(0.0);
  if (!C.allFinite()) return false;

  std::array<double, kBoxDims> radius{};
  for (int k = 0; k < kBoxDims; ++k) radius[k] = mag(offset(box, k, mid[k]));
  std::array<double, kLegs> w_radius{};
  std::array<std::array<double, kBoxDims>, kLegs> w_share{};  // leg i's w term shared out
  for (int i = 0; i < kLegs; ++i) {
    if (!legs.decoupled[i]) continue;
    w_radius[i] = mag(w_offset(legs, mid_rows, i));
    double total = 0.0;
    for (int k = 0; k < kBoxDims; ++k) total += w_share[i][k] = mag(legs.rad[i].d[k]) * radius[k];
    for (int k = 0; k < kBoxDims; ++k) w_share[i][k] = total > 0.0 ? w_share[i][k] / total : 0.2;
  }

  std::array<std::array<double, 6>, 6> e{};
  std::array<double, kBoxDims> trace{};
  for (int i = 0; i < 6; ++i) {
    std::array<double, kBoxDims> row_weight{};
    for (int l = 0; l < 6; ++l) {
      Interval at_mid(i == l ? 1.0 : 0.0), natural(i == l ? 1.0 : 0.0);
      for (int j = 0; j < 6; ++j) {
        at_mid -= C(i, j) * mid_rows[j][l];
        natural -= C(i, j) * legs.rows[j][l].v;
      }
      double mv = mag(at_mid);
      for (int k = 0; k < kBoxDims; ++k) {
        Interval cd(0.0);
        for (int j = 0; j < 6; ++j) cd += C(i, j) * legs.rows[j][l].d[k];
        const double term = up_times(mag(cd), radius[k]);
        mv = up(mv, term);
        row_weight[k] += term;
        if (i == l) trace[k] += 0.5 * (cd.lower() + cd.upper());
      }
      for (int j = 0; j < kLegs; ++j) {
        if (!legs.decoupled[j]) continue;
        const double term = up_times(up_times(std::abs(C(i, j)), mag(w_coefficients(legs, j)[l])), w_radius[j]);
        mv = up(mv, term);
        for (int k = 0; k < kBoxDims; ++k) row_weight[k] += term * w_share[j][k];
      }
      e[i][l] = std::min(mag(natural), mv);
    }
    for (int k = 0; k < kBoxDims; ++k) weight[k] = std::max(weight[k], row_weight[k]);
  }
  relative = 0.0;
  for (int k = 0; k < kBoxDims; ++k) relative += std::abs(trace[k]) * radius[k];

  // rho(e) < 1 when e v < v for some positive v (Collatz-Wielandt); v from a few power steps.
  std::array<double, 6> v;
  v.fill(1.0);
  for (int step = 0; step < 4; ++step) {
    std::array<double, 6> u{};
    double largest = 0.0;
    bool below = true;
    for (int i = 0; i < 6; ++i) {
      Interval s(0.0);
      for (int l = 0; l < 6; ++l) s += Interval(e[i][l]) * Interval(v[l]);
      u[i] = s.upper();
      below = below && u[i] < v[i];  // false for NaN
      largest = std::max(largest, u[i]);
    }
    if (below) return true;
    if (!(largest > 0.0) || !std::isfinite(largest)) return false;
    for (int i = 0; i < 6; ++i) v[i] = std::max(u[i] / largest, 1e-6);
  }
  return false;
}

/// det over the box: the natural enclosure (Laplace's expansion over the box's rows)
/// intersected, when `mean_value`, with the mean-value form det(mid) + grad(box) . (box - mid)
/// + sum over decoupled legs of det(rows with row i := c_i)(box) (w_i - w_i(mid)).
Interval box_determinant(const Legs<Dual>& legs, const Matrix6Of<Interval>& mid_rows,
                         const std::optional<Interval>& det_mid, const PoseBox& box,
                         const std::array<double, kBoxDims>& mid, bool mean_value) {
  Matrix6Of<Interval> rows;
  for (int i = 0; i < 6; ++i)
    for (int l = 0; l < 6; ++l) rows[i][l] = legs.rows[i][l].v;
  const Interval natural = determinant_by_laplace(rows);
  if (!mean_value || !det_mid) return natural;
  const Dual det = determinant_by_laplace(legs.rows);
  Interval mv = *det_mid;
  for (int k = 0; k < kBoxDims; ++k) mv += det.d[k] * offset(box, k, mid[k]);
  for (int i = 0; i < kLegs; ++i) {
    if (!legs.decoupled[i]) continue;
    Matrix6Of<Interval> replaced = rows;
    replaced[i] = w_coefficients(legs, i);
    mv += determinant_by_laplace(replaced) * w_offset(legs, mid_rows, i);
  }
  const double lo = std::max(mv.lower(), natural.lower()), hi = std::min(mv.upper(), natural.upper());
  return lo <= hi ? Interval(lo, hi) : natural;  // disjoint only through NaN
}

int sign_of(const std::optional<Interval>& det) { return det ? certain_sign(*det) : 0; }

/// Above this first-order relative change of det over the box the mean-value form of the
/// determinant cannot tell its sign (it needs |grad . (box - mid)| < |det(mid)|); 2, not 1,
/// leaves room for the estimate being taken at the middle.
constexpr double kMeanValueReach = 2.0;

}  // namespace

PointDerivatives derivatives_at(const BoxModel& m, const std::array<double, kBoxDims>& p) {
  const PoseBox box{{p[0], p[0]}, {p[1], p[1]}, {{{p[2], p[2]}, {p[3], p[3]}, {p[4], p[4]}}}};
  const Legs<Dual> legs = dual_legs(m, intervals_of(box));
  return {determinant_by_laplace(legs.rows), legs.rad};
}

std::optional<Interval> determinant_at(const BoxModel& m, const std::array<double, kBoxDims>& p) {
  return determinant_by_elimination(rows_at(m, p));
}

int sign_at(const BoxModel& m, const std::array<double, kBoxDims>& p) { return sign_of(determinant_at(m, p)); }

Examination examine_box(const BoxModel& m, const PoseBox& box, bool mean_value) {
  Examination out;
  const BoxIntervals b = intervals_of(box);
  {
    const Rotation<Interval> R = rotation_from_gibbs(b.g1, b.g2, b.g3);
    const Legs<Interval> legs = evaluate_legs(m, b.x, b.y, R, false);
    if (surely_outside(m, b, R, legs)) {
      out.finding = Finding::outside;
      return out;
    }
  }
  out.middle = middle_of(box);
  const Matrix6Of<Interval> mid_rows = rows_at(m, out.middle);
  const std::optional<Interval> det_mid = determinant_by_elimination(mid_rows);
  out.middle_sign = sign_of(det_mid);
  const Legs<Dual> legs = dual_legs(m, b);

  double relative = 0.0;
  const bool regular = preconditioned_regular(mid_rows, legs, box, out.middle, out.weight, relative);
  if (regular && out.middle_sign != 0) {
    out.finding = Finding::sign_known;
    out.sign = out.middle_sign;
    out.decider = Decider::regularity;
    return out;
  }
  if (!(relative < std::numeric_limits<double>::infinity())) out.weight = motion_widths(m, box);
  const int s =
      certain_sign(box_determinant(legs, mid_rows, det_mid, box, out.middle, mean_value && relative < kMeanValueReach));
  if (s != 0) {
    out.finding = Finding::sign_known;
    out.sign = s;
    out.decider = Decider::mean_value;
  }
  return out;
}

Interval scaled_determinant_enclosure(const BoxModel& m, const PoseBox& box) {
  const std::array<double, kBoxDims> mid = middle_of(box);
  const Matrix6Of<Interval> mid_rows = rows_at(m, mid);
  return box_determinant(dual_legs(m, intervals_of(box)), mid_rows,
                         std::optional<Interval>(determinant_by_laplace(mid_rows)), box, mid, true);
}

}  // namespace hexaglide::detail

namespace hexaglide {

Range det_phi_q_enclosure(const Robot& robot, const PoseBox& box) {
  const detail::BoxModel model(robot, std::numbers::pi / 2.0, 0.0);
  const detail::RoundingUpward guard;
  const detail::Interval det = detail::scaled_determinant_enclosure(model, box) / model.bar_length_product;
  return {det.lower(), det.upper()};
}

}  // namespace hexaglide
