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

/// rho_0 as a share of the largest |q'| at the rows.
constexpr double kRateFloor = 1e-3;

}  // namespace

RetimePath::RetimePath(std::span<const double> t, std::span<const Pose> q, double joint_radius)
    : t_(t.begin(), t.end()), q_(q.begin(), q.end()), e_(t.size()), joint_radius_(joint_radius) {
  estimate_rows<Vector6, Estimate>(t_, q_, e_, EndSpeed::free);
  double fastest = 0.0;
  for (const Estimate& e : e_) fastest = std::max(fastest, square_norm(e.velocity));
  // A path that stands still: any rate will do.
  rho0_squared_ = fastest > 0.0 ? kRateFloor * kRateFloor * fastest : 1.0;
  sigma_.assign(t_.size(), 0.0);
  for (std::size_t k = 0; k + 1 < t_.size(); ++k) sigma_[k + 1] = sigma_[k] + sigma_between(k, t_[k], t_[k + 1]);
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
  const double tolerance = 1e-13 * std::max(rule(a, b), 1e-300);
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
