#include "feasibility/retime_path.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "hexaglide/ball/platform_motion.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "numerics/row_estimates.hpp"

namespace hexaglide::detail {

namespace {

/// Gauss-Legendre on 8 points over [-1, 1]: nodes and weights (exact for degree 15; rho is
/// smooth on a piece).
constexpr std::array<double, 8> kNodes{-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                       -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                       0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kWeights{0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                         0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                         0.2223810344533745, 0.1012285362903763};

/// rho_0 as a share of the largest |q'| at the rows: small, so that where the path nearly stops
/// without turning back (|q'| a thousandth of its largest, or less) sigma is still its length
/// and the sliders may pass at full speed, as they can; only where |q'| is below rho_0 (at rest)
/// does sigma's rate stay at rho_0.
constexpr double kRateFloor = 1e-6;

/// An end row is at rest when its velocity is at most this share of the fastest row's (a
/// file's last digits move a resting pose a little), or kAtRest (mm/s in the path's metric).
constexpr double kAtRestShare = 1e-4, kAtRest = 1e-6;

}  // namespace

RetimePath::RetimePath(std::span<const double> t, std::span<const Pose> q, double joint_radius)
    : t_(t.begin(), t.end()), q_(q.begin(), q.end()), e_(t.size()), joint_radius_(joint_radius) {
  estimate_rows<Vector6, Estimate>(t_, q_, e_, EndSpeed::free);
  double fastest = 0.0;
  for (const Estimate& e : e_) fastest = std::max(fastest, square_norm(e.velocity));
  // At rest at an end: exactly, so that the retimed motion starts (or ends) with every slider
  // still, as the input does; the rows' estimate leaves a trace of the file's rounding there.
  const double still = std::max(kAtRest * kAtRest, kAtRestShare * kAtRestShare * fastest);
  for (const std::size_t end : {std::size_t{0}, t_.size() - 1}) {
    if (square_norm(e_[end].velocity) > still) continue;
    e_[end].velocity.setZero();
    (end == 0 ? rests_at_start_ : rests_at_end_) = true;
  }
  // A path that stands still: any rate will do.
  rho0_squared_ = fastest > 0.0 ? kRateFloor * kRateFloor * fastest : 1.0;
  fastest_rate_ = std::sqrt(fastest);
  sigma_.assign(t_.size(), 0.0);
  for (std::size_t k = 0; k + 1 < t_.size(); ++k) sigma_[k + 1] = sigma_[k] + sigma_between(k, t_[k], t_[k + 1]);
  if (rests_at_start_) turns_.push_back(turn_at(0, t_.front()));
  for (std::size_t k = 0; k + 1 < t_.size(); ++k) add_turns(k);
  if (rests_at_end_) turns_.push_back(turn_at(t_.size() - 2, t_.back()));
}

RetimePath::Turn RetimePath::turn_at(std::size_t piece, double s) const {
  Vector6 q, q1, q2;
  at(piece, s, q, q1, q2);
  const double curvature = std::sqrt(square_norm(q2));
  return {s, piece, curvature > 0.0 ? rate(q1) / curvature : 0.0};
}

void RetimePath::add_turns(std::size_t piece) {
  // q' on the piece is a quadratic in v = (s - t_k) / h: q'(v) = A + B v + C v^2, from its
  // values at v = 0, 1/2, 1; then d|q'|^2/dv / 2 = q'.(B + 2 C v) = c0 + c1 v + c2 v^2 + c3 v^3.
  const double t0 = t_[piece], h = t_[piece + 1] - t0;
  Vector6 q, q2, v0, vm, v1;
  at(piece, t0, q, v0, q2);
  at(piece, t0 + 0.5 * h, q, vm, q2);
  at(piece, t0 + h, q, v1, q2);
  const Vector6 A = v0, C = 2.0 * (v0 - 2.0 * vm + v1), B = v1 - v0 - C;
  const auto dot = [&](const Vector6& a, const Vector6& b) {
    return a.head<3>().dot(b.head<3>()) + joint_radius_ * joint_radius_ * a.tail<3>().dot(b.tail<3>());
  };
  const double c0 = dot(A, B), c1 = dot(B, B) + 2.0 * dot(A, C), c2 = 3.0 * dot(B, C), c3 = 2.0 * dot(C, C);
  const auto slope = [&](double v) { return c0 + v * (c1 + v * (c2 + v * c3)); };
  // The cubic is monotone between the roots of its derivative: a minimum of |q'|^2 is where it
  // goes from - to + on one of those stretches.
  std::array<double, 4> cuts{0.0, 1.0, 1.0, 1.0};
  std::size_t n = 1;
  const double a = 3.0 * c3, b = 2.0 * c2, c = c1, disc = b * b - 4.0 * a * c;
  if (a != 0.0 && disc > 0.0) {
    const double r = std::sqrt(disc), q0 = -0.5 * (b + std::copysign(r, b));
    for (const double root : {q0 / a, q0 != 0.0 ? c / q0 : 2.0})
      if (root > 0.0 && root < 1.0) cuts[n++] = root;
  }
  cuts[n++] = 1.0;
  std::sort(cuts.begin(), cuts.begin() + static_cast<std::ptrdiff_t>(n));
  // A turn well below both rows of the piece, or at a row (where a parabola's vertex often is)
  // well below the piece's other row.
  const double f0 = square_norm(v0), f1 = square_norm(v1);
  if (slope(0.0) >= 0.0 && f0 < 0.25 * f1) turns_.push_back(turn_at(piece, t0));
  for (std::size_t j = 0; j + 1 < n; ++j) {
    double lo = cuts[j], hi = cuts[j + 1];
    if (!(slope(lo) < 0.0 && slope(hi) > 0.0)) continue;
    for (int it = 0; it < 100 && hi - lo > 1e-16; ++it) (slope(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
    const double s = t0 + 0.5 * (lo + hi) * h;
    Vector6 q1;
    at(piece, s, q, q1, q2);
    if (square_norm(q1) < 0.25 * std::min(f0, f1)) turns_.push_back(turn_at(piece, s));
  }
  if (slope(1.0) <= 0.0 && f1 < 0.25 * f0) turns_.push_back(turn_at(piece, t0 + h));
}

std::size_t RetimePath::piece_of(double s) const {
  const auto found = std::upper_bound(t_.begin(), t_.end(), s) - t_.begin() - 1;
  return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(found, 0, std::ssize(t_) - 2));
}

void RetimePath::at(std::size_t piece, double s, Vector6& q, Vector6& q1, Vector6& q2) const {
  hermite_on_piece<Vector6, Estimate>(t_, q_, e_, piece, std::clamp(s, t_[piece], t_[piece + 1]), q, q1, q2);
}

double RetimePath::square_norm(const Vector6& v) const {
  return v.head<3>().squaredNorm() + joint_radius_ * joint_radius_ * v.tail<3>().squaredNorm();
}

double RetimePath::rate(const Vector6& q1) const { return std::sqrt(square_norm(q1) + rho0_squared_); }

double RetimePath::rate_slope(const Vector6& q1, const Vector6& q2) const {
  const double r2 = joint_radius_ * joint_radius_;
  return (q1.head<3>().dot(q2.head<3>()) + r2 * q1.tail<3>().dot(q2.tail<3>())) / rate(q1);
}

double RetimePath::rate_at(std::size_t piece, double s) const {
  Vector6 q, q1, q2;
  at(piece, s, q, q1, q2);
  return rate(q1);
}

double RetimePath::sigma_between(std::size_t piece, double a, double b) const {
  // Gauss-Legendre on [a, b] against the same on its halves, halving where they differ: rho
  // has a sharp dip, rho_0 deep, where the path turns back or rests, which one rule misses.
  const auto rule = [&](double lo, double hi) {
    const double half = 0.5 * (hi - lo), middle = 0.5 * (lo + hi);
    double sum = 0.0;
    for (std::size_t j = 0; j < kNodes.size(); ++j) sum += kWeights[j] * rate_at(piece, middle + half * kNodes[j]);
    return half * sum;
  };
  // ... to a 1e-13th of the integral, or to a hundred times rho's own rounding: near a turn |q'|
  // is a difference of terms the size of the fastest |q'|, a 1e-16th of it noise, which no
  // halving removes (asked for less, the halving went on to its limits: 40,000 rules a call).
  const double tolerance = std::max(1e-13 * rule(a, b), 1e-14 * fastest_rate_ * (b - a));
  struct Part {
    double lo, hi, whole;
    int depth;
  };
  std::array<Part, 64> stack{};
  std::size_t top = 0;
  stack[top++] = {a, b, rule(a, b), 0};
  double total = 0.0;
  while (top > 0) {
    const Part p = stack[--top];
    const double middle = 0.5 * (p.lo + p.hi), left = rule(p.lo, middle), right = rule(middle, p.hi);
    if (std::abs(left + right - p.whole) <= tolerance || p.depth >= 30 || top + 2 > stack.size()) {
      total += left + right;
      continue;
    }
    stack[top++] = {middle, p.hi, right, p.depth + 1};
    stack[top++] = {p.lo, middle, left, p.depth + 1};
  }
  return total;
}

double sigma_between_points(double s, double s_a, double sigma_a, double rate_a, double s_b, double sigma_b,
                            double rate_b) {
  const double h = s_b - s_a;
  if (!(h > 0.0)) return sigma_a;
  const double v = (s - s_a) / h, v2 = v * v, v3 = v2 * v;
  return (2 * v3 - 3 * v2 + 1) * sigma_a + (v3 - 2 * v2 + v) * h * rate_a + (-2 * v3 + 3 * v2) * sigma_b +
         (v3 - v2) * h * rate_b;
}

IntervalInside interval_inside(const Robot& robot, const RetimePath& path, const PathPoint& from, const PathPoint& to) {
  IntervalInside in;
  for (std::size_t k = 0; k < IntervalInside::kAt.size(); ++k) {
    const double s = from.s + IntervalInside::kAt[k] * (to.s - from.s);
    in.at[k] = to.sigma > from.sigma
                   ? (sigma_between_points(s, from.s, from.sigma, from.rate, to.s, to.sigma, to.rate) - from.sigma) /
                         (to.sigma - from.sigma)
                   : IntervalInside::kAt[k];
    Vector6 q, q1, q2;
    path.at(from.right_piece, s, q, q1, q2);
    const Pose pose(q);
    const std::optional<Matrix6> jinv = inverse_jacobian(robot, pose);
    // Where Jinv is undefined (a bar horizontal) the ends' pose check has refused the path.
    in.lambda1[k] = jinv ? Vector6(slider_height_derivative(*jinv, pose) * q1 / path.rate(q1))
                         : Vector6(from.lambda1.cwiseMax(to.lambda1));
  }
  return in;
}

std::optional<PathPoint> path_point(const Robot& frictionless, const RetimePath& path, double s, double sigma) {
  PathPoint p;
  p.sigma = sigma;
  p.s = s;
  const std::vector<double>& rows = path.rows_t();
  p.right_piece = path.piece_of(s);
  // At a row (but the first) the left side is the interval that ends there.
  p.left_piece = p.right_piece > 0 && s == rows[p.right_piece] ? p.right_piece - 1 : p.right_piece;
  if (s == rows.back()) p.left_piece = p.right_piece;
  Vector6 q, q1, q2_right, q2_left;
  path.at(p.right_piece, s, q, q1, q2_right);
  if (p.left_piece != p.right_piece) {
    Vector6 q_left, q1_left;
    path.at(p.left_piece, s, q_left, q1_left, q2_left);
  } else {
    q2_left = q2_right;
  }
  p.q = Pose(q);
  p.rate = path.rate(q1);
  // Per unit of sigma: q_sigma = q' / rho, q_sigma_sigma = q'' / rho^2 - q' rho' / rho^3.
  const double rho = p.rate;
  const Vector6 d1 = q1 / rho;
  const auto d2_of = [&](const Vector6& q2) -> Vector6 {
    return q2 / (rho * rho) - q1 * (path.rate_slope(q1, q2) / (rho * rho * rho));
  };
  const Vector6 zero = Vector6::Zero();
  // At sigma_dot = 0, sigma_ddot = 1 the platform's acceleration is the path's first derivative's motion.
  const PlatformMotion pushed_motion = platform_motion(p.q, zero, d1);
  Vector6 unit;
  unit << pushed_motion.a_WC, pushed_motion.alpha_W;
  const auto rest = actuator_loads(frictionless, p.q, zero, zero);
  const auto pushed = actuator_loads(frictionless, p.q, zero, unit);
  if (!rest || !pushed) return std::nullopt;
  p.c = rest->forces;
  p.a = pushed->forces - p.c;
  const auto side = [&](const Vector6& q2, PathSide& out) {
    const PlatformMotion m = platform_motion(p.q, d1, d2_of(q2));
    Vector6 twist, acceleration;
    twist << m.v_WC, m.w_W;
    acceleration << m.a_WC, m.alpha_W;
    const auto coasting = actuator_loads(frictionless, p.q, twist, acceleration);
    if (!coasting) return false;
    out.b = coasting->forces - p.c;
    out.lambda2 = coasting->slider_acceleration;
    p.lambda1 = coasting->slider_velocity;
    return true;
  };
  if (!side(q2_right, p.right)) return std::nullopt;
  if (p.left_piece == p.right_piece)
    p.left = p.right;
  else if (!side(q2_left, p.left))
    return std::nullopt;
  return p;
}

}  // namespace hexaglide::detail
