#include "certify/singular_segment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Cholesky>

#include "certify/examine_detail.hpp"
#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide::detail {

namespace {

/// The segments proven are about this long (mm of joint motion): short enough that one box
/// proves most of them inside, long enough that det at the ends is far above rounding.
constexpr double kSegmentLength = 1e-5;

/// A bar is kept at least this high (mm) above horizontal by the descent: the workspace's edge
/// where the first singularities lie is w = 0, where det's gradient is unbounded.
constexpr double kMinRise = 5e-2;

/// Coordinates scaled to mm of joint motion: a change dg of the Gibbs vector turns the
/// platform by about 2 dg rad, which moves a joint by 2 s_2 dg.
using Scaled = Eigen::Matrix<double, kBoxDims, 1>;

Scaled scales(const BoxModel& m) {
  const double s = 2.0 * m.robot->joint_radius();
  return Scaled(1.0, 1.0, s, s, s);
}

Point lerp(const Point& a, const Point& b, double t) {
  Point p{};
  for (int k = 0; k < kBoxDims; ++k) p[k] = a[k] + t * (b[k] - a[k]);
  return p;
}

double motion_length(const BoxModel& m, const Point& a, const Point& b) {
  const Scaled s = scales(m);
  double sum = 0.0;
  for (int k = 0; k < kBoxDims; ++k) sum += std::pow((b[k] - a[k]) * s[k], 2);
  return std::sqrt(sum);
}

Vector3 gibbs_of(const Point& p) { return Vector3(p[2], p[3], p[4]); }

double middle(const Interval& v) { return 0.5 * (v.lower() + v.upper()); }

double widened(double v, double to) {
  for (int k = 0; k < 4; ++k) v = std::nextafter(v, to);
  return v;
}

/// The box around the piece [k / n, (k + 1) / n] of the segment from a to b: the bounding box
/// of its computed ends, widened by four ulps for their rounding (a segment lies in the
/// bounding box of its ends).
PoseBox piece_box(const Point& a, const Point& b, int k, int n) {
  const double inf = std::numeric_limits<double>::infinity();
  const Point p = lerp(a, b, static_cast<double>(k) / n), q = lerp(a, b, static_cast<double>(k + 1) / n);
  PoseBox box;
  for (int c = 0; c < kBoxDims; ++c)
    coordinate(box, c) = {widened(std::min(p[c], q[c]), -inf), widened(std::max(p[c], q[c]), inf)};
  return box;
}

/// The height at which every pose of the segment from a to b is inside the workspace, proven
/// over `pieces` boxes; nothing when the boxes do not prove it.
std::optional<double> common_height(const BoxModel& m, const Point& a, const Point& b, int pieces) {
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
  {
    const RoundingUpward guard;
    for (int k = 0; k < pieces; ++k) {
      const BoxIntervals bi = intervals_of(piece_box(a, b, k, pieces));
      const Rotation<Interval> R = rotation_from_gibbs(bi.g1, bi.g2, bi.g3);
      const Legs<Interval> legs = evaluate_legs(m, bi.x, bi.y, R, false);
      if (!surely_inside(m, bi, R, legs)) return std::nullopt;
      const HeightRange h = height_range(m, R, legs);
      lower = std::max(lower, h.lower);
      upper = std::min(upper, h.upper);
    }
  }
  // The floor is outside (a point at z = 0 is below it): z strictly between the bounds.
  const double z = 0.5 * (lower + upper);
  if (!(lower < z && z < upper)) return std::nullopt;
  return z;
}

/// det(Phi_q) (raw, mm^3) at p, enclosed as its sign was proven. Precondition: it was.
Range det_at(const BoxModel& m, const Point& p) {
  const RoundingUpward guard;
  const Interval det = *determinant_at(m, p) / m.bar_length_product;
  return {det.lower(), det.upper()};
}

double angle_rounded_up(const Point& p) {
  return widened(rotation_angle_of_gibbs(gibbs_of(p)), std::numeric_limits<double>::infinity());
}

bool in_region(const CertifyRegion& region, const Point& p) {
  return region.x.contains(p[0]) && region.y.contains(p[1]);
}

/// A segment is useful when it is proven, within the angle limit and the region.
bool acceptable(const BoxModel& m, const CertifyRegion& region, const std::optional<CertifySegment>& s) {
  return s && s->angle <= m.max_angle && region.x.contains(s->from[0]) && region.x.contains(s->to[0]) &&
         region.y.contains(s->from[1]) && region.y.contains(s->to[1]);
}

/// The constraints the descent keeps: det = 0, and rad_j = target_j for each active leg j (a
/// bar held near horizontal, at least kMinRise high); values and gradients in scaled
/// coordinates.
struct Constraints {
  int count = 0;
  std::array<double, 1 + kLegs> value{};
  std::array<Scaled, 1 + kLegs> gradient{};
};

/// Which legs are held, and at which radicand (mm^2).
using Held = std::array<double, kLegs>;  // 0: free

Constraints constraints_at(const BoxModel& m, const Point& p, const Held& target) {
  PointDerivatives d;
  {
    const RoundingUpward guard;
    d = derivatives_at(m, p);
  }
  const Scaled s = scales(m);
  Constraints c;
  const auto add = [&](const Dual& f, double target) {
    c.value[c.count] = middle(f.v) - target;
    for (int k = 0; k < kBoxDims; ++k) c.gradient[c.count][k] = middle(f.d[k]) / s[k];
    ++c.count;
  };
  add(d.det, 0.0);
  for (int j = 0; j < kLegs; ++j)
    if (target[j] > 0.0) add(d.rad[j], target[j]);
  return c;
}

using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 1 + kLegs, 1 + kLegs>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 1 + kLegs, 1>;

/// The Gram matrix of the constraints' gradients.
Small gram(const Constraints& c) {
  Small G(c.count, c.count);
  for (int i = 0; i < c.count; ++i)
    for (int j = 0; j < c.count; ++j) G(i, j) = c.gradient[i].dot(c.gradient[j]);
  return G;
}

/// The point moved back onto the constraints by Gauss-Newton steps of least norm; nothing when
/// it does not get there.
std::optional<Point> restored(const BoxModel& m, Point p, const Held& target) {
  const Scaled s = scales(m);
  for (int it = 0; it < 8; ++it) {
    const Constraints c = constraints_at(m, p, target);
    const double norm = c.gradient[0].norm();
    if (!(norm > 0.0)) return std::nullopt;
    bool close = std::abs(c.value[0]) / norm < 1e-7;
    for (int i = 1; i < c.count; ++i) close = close && std::abs(c.value[i]) < 1e-3 * kMinRise * kMinRise;
    if (close) return p;
    SmallVector v(c.count);
    for (int i = 0; i < c.count; ++i) v[i] = c.value[i];
    const SmallVector lambda = gram(c).ldlt().solve(v);
    Scaled step = Scaled::Zero();
    for (int i = 0; i < c.count; ++i) step -= lambda[i] * c.gradient[i];
    if (!step.allFinite() || step.norm() > 10.0) return std::nullopt;
    for (int k = 0; k < kBoxDims; ++k) p[k] += step[k] / s[k];
  }
  return std::nullopt;
}

/// A point of the workspace in the region whose every bar rises at least kMinRise.
bool usable(const BoxModel& m, const CertifyRegion& region, const Point& p) {
  if (!in_region(region, p) || !workspace_pose_at(m, p)) return false;
  const RoundingUpward guard;
  const PointDerivatives d = derivatives_at(m, p);
  for (int j = 0; j < kLegs; ++j)
    if (!(d.rad[j].v.lower() >= kMinRise * kMinRise)) return false;
  return true;
}

/// From p on det = 0, the point of det = 0 of smallest |g| a projected descent reaches: the
/// direction -grad |g|^2 projected on the tangent space of the constraints, a step, the point
/// restored onto them; a leg whose bar gets within kMinRise of horizontal becomes a constraint,
/// and leaves when its multiplier says the descent moves away from that edge.
Point descended(const BoxModel& m, const CertifyRegion& region, Point p) {
  const Scaled s = scales(m);
  Held target{};
  double alpha = 1.0;  // mm of joint motion
  // h's coefficients on the constraints' gradients (least squares: its part in their span).
  const auto multipliers = [](const Constraints& c, const Scaled& h) {
    SmallVector ch(c.count);
    for (int i = 0; i < c.count; ++i) ch[i] = c.gradient[i].dot(h);
    return SmallVector(gram(c).ldlt().solve(ch));
  };
  for (int it = 0; it < 600 && alpha > 1e-6; ++it) {
    Scaled h = Scaled::Zero();  // grad |g|^2, scaled
    for (int k = 2; k < kBoxDims; ++k) h[k] = 2.0 * p[k] / s[k];
    Constraints c = constraints_at(m, p, target);
    SmallVector lambda = multipliers(c, h);
    // An active edge rad_j >= target whose multiplier is negative holds the descent back no
    // more: release it (the one most negative) and project again.
    int release = -1, row = 1;
    double most_negative = 0.0;
    for (int j = 0; j < kLegs; ++j) {
      if (!(target[j] > 0.0)) continue;
      if (lambda[row] < most_negative) {
        most_negative = lambda[row];
        release = j;
      }
      ++row;
    }
    if (release >= 0) {
      target[release] = 0.0;
      c = constraints_at(m, p, target);
      lambda = multipliers(c, h);
    }
    Scaled d = -h;
    for (int i = 0; i < c.count; ++i) d += lambda[i] * c.gradient[i];
    if (!(d.norm() > 1e-12) || !d.allFinite()) break;
    d.normalize();
    Point q = p;
    for (int k = 0; k < kBoxDims; ++k) q[k] += alpha * d[k] / s[k];
    const std::optional<Point> r = restored(m, q, target);
    const bool fit = r && usable(m, region, *r);
    // A bar that got too flat joins the constraints, held where it is at p, and the step is
    // tried again.
    if (r && !fit) {
      bool added = false;
      const RoundingUpward guard;
      const PointDerivatives dr = derivatives_at(m, *r), dp = derivatives_at(m, p);
      for (int j = 0; j < kLegs; ++j)
        if (!(target[j] > 0.0) && middle(dr.rad[j].v) < kMinRise * kMinRise) {
          added = true;
          target[j] = std::max(middle(dp.rad[j].v), kMinRise * kMinRise);  // where p is: no jump
        }
      if (added) continue;
    }
    if (fit && gibbs_of(*r).norm() < gibbs_of(p).norm()) {
      p = *r;
      alpha = std::min(alpha * 1.5, 20.0);
    } else {
      alpha *= 0.5;
    }
  }
  return p;
}

/// The segment across det = 0 at p: its ends a little either side along det's gradient taken
/// in the tangent space of the flattest bars' edges (so that they stay on the same side of
/// them), each of a proven sign.
std::optional<CertifySegment> segment_across(const BoxModel& m, const Point& p) {
  const Scaled s = scales(m);
  std::array<bool, kLegs> flat{};
  {
    const RoundingUpward guard;
    const PointDerivatives d = derivatives_at(m, p);
    for (int j = 0; j < kLegs; ++j) flat[j] = middle(d.rad[j].v) < 4.0 * kMinRise * kMinRise;
  }
  Held held{};
  for (int j = 0; j < kLegs; ++j) held[j] = flat[j] ? 1.0 : 0.0;  // only the gradients are used
  const Constraints c = constraints_at(m, p, held);
  Scaled e = c.gradient[0];
  // Gram-Schmidt against the flat legs' gradients.
  std::array<Scaled, kLegs> basis{};
  int n = 0;
  for (int i = 1; i < c.count; ++i) {
    Scaled v = c.gradient[i];
    for (int k = 0; k < n; ++k) v -= v.dot(basis[k]) * basis[k];
    if (v.norm() > 1e-12 * c.gradient[i].norm()) basis[n++] = v.normalized();
  }
  for (int k = 0; k < n; ++k) e -= e.dot(basis[k]) * basis[k];
  if (!(e.norm() > 0.0) || !e.allFinite()) return std::nullopt;
  e.normalize();
  for (double h = kSegmentLength; h <= 1.0; h *= 4.0) {
    Point a = p, b = p;
    for (int k = 0; k < kBoxDims; ++k) {
      a[k] -= h * e[k] / s[k];
      b[k] += h * e[k] / s[k];
    }
    const int sa = rigorous_sign_at(m, a), sb = rigorous_sign_at(m, b);
    if (sa != 0 && sb == -sa) return prove_segment(m, a, b);
  }
  return std::nullopt;
}

}  // namespace

std::optional<CertifySegment> prove_segment(const BoxModel& m, const Point& a, const Point& b) {
  const int sa = rigorous_sign_at(m, a);
  if (sa == 0 || rigorous_sign_at(m, b) != -sa) return std::nullopt;
  Point lo = a, hi = b;  // signs sa and -sa
  for (int k = 0; k < 200 && motion_length(m, lo, hi) > kSegmentLength; ++k) {
    const Point mid = lerp(lo, hi, 0.5);
    const int s = rigorous_sign_at(m, mid);
    if (s == 0) break;
    (s == sa ? lo : hi) = mid;
  }
  for (int pieces = 1; pieces <= 4096; pieces *= 4) {
    const std::optional<double> z = common_height(m, lo, hi, pieces);
    if (!z) continue;
    CertifySegment seg;
    seg.from = pose_from_gibbs(lo[0], lo[1], *z, gibbs_of(lo));
    seg.to = pose_from_gibbs(hi[0], hi[1], *z, gibbs_of(hi));
    seg.gibbs_from = gibbs_of(lo);
    seg.gibbs_to = gibbs_of(hi);
    PoseCheckOptions options;
    options.min_bar_angle = m.min_bar_angle;
    if (!check_pose(*m.robot, seg.from, options).inside() || !check_pose(*m.robot, seg.to, options).inside())
      return std::nullopt;
    seg.angle = std::max(angle_rounded_up(lo), angle_rounded_up(hi));
    seg.det_from = det_at(m, lo);
    seg.det_to = det_at(m, hi);
    seg.boxes = pieces;
    return seg;
  }
  return std::nullopt;
}

std::optional<CertifySegment> smallest_singular_segment(const BoxModel& m, const CertifyRegion& region,
                                                        const CertifyWitness& w, int reference_sign) {
  const Point pw{w.pose[0], w.pose[1], w.gibbs[0], w.gibbs[1], w.gibbs[2]};
  std::optional<CertifySegment> best;
  // Across the sign change between the witness and its rotation scaled down, or the whole
  // point scaled towards the reference pose (of the reference sign), nearest first.
  for (int scale_position = 0; scale_position < 2 && !best; ++scale_position) {
    for (int k = 30; k >= 1 && !best; --k) {
      const double t = 1.0 - std::ldexp(1.0, -k);
      Point p = pw;
      for (int c = scale_position ? 0 : 2; c < kBoxDims; ++c) p[c] *= t;
      if (rigorous_sign_at(m, p) != reference_sign) continue;
      std::optional<CertifySegment> s = prove_segment(m, p, pw);
      if (acceptable(m, region, s)) best = s;
    }
  }
  if (!best) return std::nullopt;
  // Then along det = 0 to smaller angles.
  const Point from{best->from[0], best->from[1], best->gibbs_from[0], best->gibbs_from[1], best->gibbs_from[2]};
  const Point to{best->to[0], best->to[1], best->gibbs_to[0], best->gibbs_to[1], best->gibbs_to[2]};
  const Point start = lerp(from, to, 0.5);
  if (const std::optional<Point> on = restored(m, start, Held{})) {
    const std::optional<CertifySegment> s = segment_across(m, descended(m, region, *on));
    if (acceptable(m, region, s) && s->angle < best->angle) best = s;
  }
  return best;
}

std::optional<CertifySegment> segment_near_reference(const BoxModel& m, const CertifyRegion& region,
                                                     std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double g_max = 0.5 * std::sqrt(m.gibbs_inner2);
  for (double size : {1e-3, 1e-2, 1e-1, 1.0}) {
    std::uniform_real_distribution<double> position(-size, size),
        gibbs(-std::min(size * 1e-3, g_max), std::min(size * 1e-3, g_max));
    std::array<std::optional<Point>, 2> of_sign;  // -1, +1
    for (int k = 0; k < 400; ++k) {
      const Point p{position(rng), position(rng), gibbs(rng), gibbs(rng), gibbs(rng)};
      if (!in_region(region, p)) continue;
      const int s = rigorous_sign_at(m, p);
      if (s == 0) continue;
      of_sign[(s + 1) / 2] = p;
      if (of_sign[0] && of_sign[1]) {
        std::optional<CertifySegment> seg = prove_segment(m, *of_sign[0], *of_sign[1]);
        if (acceptable(m, region, seg)) return seg;
        of_sign[(s + 1) / 2].reset();
      }
    }
  }
  return std::nullopt;
}

}  // namespace hexaglide::detail
