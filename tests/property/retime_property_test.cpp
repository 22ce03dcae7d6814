// The retiming's claims on generated paths (docs/model.md "Retiming"): time-optimal within half
// a per cent of an independent optimum, never below it (which would mean a limit broken between
// the points), monotone in every limit, never slower than a feasible input, every input row kept.
// The paths are vertical (every slider moves with the platform's centre: z_i = z + const), so
// that for the thesis' massless legs the limits are known here in closed form: slider speed
// |z'| s_dot, acceleration z' s_ddot + z'' s_dot^2, force -m (g + z_ddot) / 6 on each actuator
// (the rails vertical, the legs alike). The oracle is then the optimum itself, not a solver:
// between two places where the path turns back each slider makes its fastest run, a bang-bang
// motion with a speed cap (oracle_duration below). Paths: smooth ones with reversals sampled
// densely (at rest at both ends), a third of them nearly stopping inside without turning back
// (z'' = 0 where z' is 1e-3 .. 1e-2 of its peak: the case a fine-grid solution of the same
// limits did not converge on and the retiming took 28% too long), and sparse ones of three rows
// (the parabola through them, moving at its ends). Breaking the retiming to check these tests:
// the far end of each interval's limits not held (5% faster than the optimum, which only a
// broken limit allows: the lower bound fails), rho_0 a thousandth (the nearly stopping paths,
// 1-6% too long once shrunk).
#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "generated_values.hpp"
#include "hexaglide/feasibility/retime.hpp"
#include "property_cases.hpp"

namespace hexaglide {
namespace {

constexpr double kUnlimited = std::numeric_limits<double>::infinity();

/// A vertical path z(s), s in [0, T]: either 400 + sum_k A_k (1 - cos(2 pi k s / T)) (at rest
/// at both ends, reversing where the sum's slope turns) or the parabola through three rows.
struct VerticalPath {
  double duration = 1.0;
  std::array<double, 3> amplitude{};
  bool sparse = false;
  std::array<double, 3> rows{};  // z at 0, T/2, T for a sparse path

  double z(double s) const { return derivative(s, 0); }
  double z1(double s) const { return derivative(s, 1); }
  double z2(double s) const { return derivative(s, 2); }
  /// z or its first or second derivative at s.
  double derivative(double s, int order) const {
    if (sparse) return parabola(s, order);
    double v = order == 0 ? 400.0 : 0.0;
    for (int k = 0; k < 3; ++k) v += amplitude[k] * harmonic(k, s, order);
    return v;
  }
  /// The k-th term of the sum (k = 0, 1, 2) for a unit amplitude, or its derivative.
  double harmonic(int k, double s, int order) const {
    const double w = 2 * std::numbers::pi * (k + 1) / duration;
    if (order == 0) return 1 - std::cos(w * s);
    if (order == 1) return w * std::sin(w * s);
    return w * w * std::cos(w * s);
  }
  /// The parabola through (0, rows[0]), (T/2, rows[1]), (T, rows[2]) or its derivative.
  double parabola(double s, int order) const {
    const double h = duration / 2, c = (rows[2] - 2 * rows[1] + rows[0]) / (2 * h * h);
    const double b = (rows[1] - rows[0]) / h - c * h;
    if (order == 0) return rows[0] + b * s + c * s * s;
    if (order == 1) return b + 2 * c * s;
    return 2 * c;
  }
  bool at_rest_at_ends() const { return !sparse; }
};

/// The limits of a case (+infinity where unset).
struct Limits {
  double speed = kUnlimited, acceleration = kUnlimited, force = kUnlimited;
};

/// The acceleration of the centre (mm/s^2) the limits allow: |z_ddot| <= acceleration and
/// |m (g + z_ddot) / 6| <= force, for the platform's mass m.
std::pair<double, double> allowed_acceleration(const Limits& l, double mass) {
  double lo = -l.acceleration, hi = l.acceleration;
  if (std::isfinite(l.force)) {
    const double a = 6.0 * l.force / mass * 1000.0;  // N / kg = m/s^2 -> mm/s^2
    lo = std::max(lo, -a - property::kGravityMm);
    hi = std::min(hi, a - property::kGravityMm);
  }
  return {lo, hi};
}

/// The path the retiming follows through the rows (docs/model.md "Retiming"), written here as
/// the textbook Catmull-Rom spline: on each interval the cubic Hermite polynomial with the rows'
/// heights and slopes, each inner row's slope the centred difference of its neighbours (the
/// rows are equally spaced: the slope of the parabola through the three), an end row's slope
/// the path's own (0 where it rests: the rows' estimate there is a file's rounding away from it,
/// which the retiming takes as rest; the parabola's for a sparse path, which the estimate is
/// exact on).
struct RowPath {
  double h = 0.0;
  std::vector<double> z, m;

  RowPath(const VerticalPath& p, int rows) {
    h = p.duration / (rows - 1);
    for (int k = 0; k < rows; ++k) z.push_back(p.z(p.duration * k / (rows - 1)));
    m.resize(z.size());
    for (std::size_t k = 1; k + 1 < z.size(); ++k) m[k] = (z[k + 1] - z[k - 1]) / (2 * h);
    m.front() = p.z1(0.0);
    m.back() = p.z1(p.duration);
  }
  std::size_t pieces() const { return z.size() - 1; }
  /// z and z' at v in [0, 1] of piece k.
  double value(std::size_t k, double v) const {
    const double v2 = v * v, v3 = v2 * v;
    return (2 * v3 - 3 * v2 + 1) * z[k] + (v3 - 2 * v2 + v) * h * m[k] + (-2 * v3 + 3 * v2) * z[k + 1] +
           (v3 - v2) * h * m[k + 1];
  }
  /// z' on piece k as a quadratic in v: c0 + c1 v + c2 v^2.
  std::array<double, 3> slope(std::size_t k) const {
    const double d = (z[k + 1] - z[k]) / h;
    return {m[k], 6 * d - 4 * m[k] - 2 * m[k + 1], -6 * d + 3 * m[k] + 3 * m[k + 1]};
  }
};

/// The fastest motion of a slider over a distance D > 0 in one direction, from at most w0 to at
/// most w1 (mm/s), within speed v, speeding up at most `ahead` and slowing down at most `behind`
/// (mm/s^2; 1e30 for none): up at the one, at v or the peak the distance allows, down at the
/// other, the start and end speeds lowered to what the distance lets reach.
double fastest_run(double D, double v, double ahead, double behind, double w0, double w1) {
  if (!(D > 0)) return 0.0;
  w0 = std::min({w0, v, std::sqrt(w1 * w1 + 2 * behind * D)});
  w1 = std::min({w1, v, std::sqrt(w0 * w0 + 2 * ahead * D)});
  const double peak =
      std::min(v, std::sqrt((2 * ahead * behind * D + behind * w0 * w0 + ahead * w1 * w1) / (ahead + behind)));
  const double up = (peak * peak - w0 * w0) / (2 * ahead), down = (peak * peak - w1 * w1) / (2 * behind);
  return (peak - w0) / ahead + (peak - w1) / behind + std::max(0.0, D - up - down) / peak;
}

/// The oracle: the shortest duration of the vertical path through the rows within the limits,
/// in closed form. Every slider moves as the platform's centre, so the path is a motion of one
/// height z along the row path, and any motion of z that goes where the path goes is one timing
/// of it: between two places where the path turns back (where z' changes sign, the slider must
/// stop) the fastest is the slider's own fastest run over that distance. The acceleration of z
/// lies in [a_lo, a_hi] (the slider acceleration and the force, with the weight); at the path's
/// ends at rest, or no faster than the input (s_dot = 1: the slider at |z'|).
double oracle_duration(const VerticalPath& p, int rows, const Limits& l, double mass) {
  const RowPath path(p, rows);
  auto [a_lo, a_hi] = allowed_acceleration(l, mass);
  a_lo = std::max(a_lo, -1e30);
  a_hi = std::min(a_hi, 1e30);
  // The places where z' has a root, in s, with the path's ends.
  std::vector<double> cuts{0.0};
  for (std::size_t k = 0; k < path.pieces(); ++k) {
    const auto [c0, c1, c2] = path.slope(k);
    std::vector<double> roots;
    if (c2 == 0) {
      if (c1 != 0) roots.push_back(-c0 / c1);
    } else {
      const double disc = c1 * c1 - 4 * c2 * c0;
      if (disc >= 0) {
        const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
        roots.push_back(q / c2);
        if (q != 0) roots.push_back(c0 / q);
      }
    }
    std::sort(roots.begin(), roots.end());
    for (double v : roots)
      if (v > 0 && v < 1) cuts.push_back((k + v) * path.h);
    if (k + 1 < path.pieces() && path.m[k + 1] == 0) cuts.push_back((k + 1) * path.h);
  }
  cuts.push_back(p.duration);
  const auto z_at = [&](double s) {
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(s / path.h), path.pieces() - 1);
    return path.value(k, s / path.h - static_cast<double>(k));
  };
  // Runs: the stretches between cuts, joined where z' keeps its sign through a cut (a root it
  // only touches).
  struct Run {
    double from, to;
    int direction;
  };
  std::vector<Run> runs;
  for (std::size_t j = 0; j + 1 < cuts.size(); ++j) {
    if (!(cuts[j + 1] > cuts[j])) continue;
    const double dz = z_at(cuts[j + 1]) - z_at(cuts[j]);
    const int direction = dz > 0 ? 1 : dz < 0 ? -1 : 0;
    if (direction == 0) continue;
    if (!runs.empty() && runs.back().direction == direction)
      runs.back().to = cuts[j + 1];
    else
      runs.push_back({cuts[j], cuts[j + 1], direction});
  }
  const double start = p.at_rest_at_ends() ? 0.0 : std::abs(p.z1(0.0));
  const double finish = p.at_rest_at_ends() ? 0.0 : std::abs(p.z1(p.duration));
  double total = 0.0;
  for (std::size_t j = 0; j < runs.size(); ++j) {
    const Run& r = runs[j];
    const double ahead = r.direction > 0 ? a_hi : -a_lo, behind = r.direction > 0 ? -a_lo : a_hi;
    total += fastest_run(std::abs(z_at(r.to) - z_at(r.from)), l.speed, ahead, behind, j == 0 ? start : 0.0,
                         j + 1 == runs.size() ? finish : 0.0);
  }
  return total;
}

/// The path's rows: `rows` equally spaced (3 for a sparse path).
void rows_of(const VerticalPath& p, int rows, std::vector<double>& t, std::vector<Pose>& q) {
  for (int k = 0; k < rows; ++k) {
    t.push_back(p.duration * k / (rows - 1));
    q.emplace_back(0, 0, p.z(t.back()), 0, 0, 0);
  }
}

Robot robot_with(const Limits& l) {
  RobotParameters p;
  if (std::isfinite(l.speed)) p.limits.max_slider_speed = l.speed;
  if (std::isfinite(l.acceleration)) p.limits.max_slider_acceleration = l.acceleration;
  if (std::isfinite(l.force)) p.limits.max_force = l.force;
  return Robot(p);
}

/// Makes a dense path nearly stop at a generated s0 inside without turning back: the second
/// and third amplitudes solved for z''(s0) = 0 and z'(s0) = eps times the path's peak |z'|
/// (linear in them; eps 1e-3 .. 1e-2 of either sign), then all three scaled so that the largest
/// is 5 .. 50 mm. There the sliders may pass at full speed while the path's own speed soars.
/// (At 1e-4 the retiming is up to 10% slower than the optimum: with constraints at the ends of
/// each interval, sigma's curvature of the sliders there, rho_0^2 z'' / z'^4, caps the speed.)
void nearly_stop_inside(VerticalPath& p) {
  const double s0 = p.duration * property::within(0.1, 0.9);
  const double eps = std::pow(10.0, property::within(-3.0, -2.0)) * (property::pick(2) == 0 ? 1 : -1);
  double sn[3], cs[3];
  for (int k = 0; k < 3; ++k) {
    sn[k] = p.harmonic(k, s0, 1);
    cs[k] = p.harmonic(k, s0, 2);
  }
  const double det = sn[1] * cs[2] - sn[2] * cs[1];
  if (!(std::abs(det) > 1e-3 * std::abs(sn[1] * cs[2]) + 1e-12)) RC_DISCARD("no stop at s0 by these harmonics");
  // a1 = 1: a2 sn1 + a3 sn2 = e - sn0, a2 cs1 + a3 cs2 = -cs0.
  const auto solve = [&](double e) {
    p.amplitude = {1.0, ((e - sn[0]) * cs[2] + sn[2] * cs[0]) / det, (-sn[1] * cs[0] - cs[1] * (e - sn[0])) / det};
  };
  solve(0.0);
  double peak = 0.0;
  for (int j = 0; j <= 2000; ++j) peak = std::max(peak, std::abs(p.z1(p.duration * j / 2000)));
  solve(eps * peak);
  const double largest = std::max({std::abs(p.amplitude[0]), std::abs(p.amplitude[1]), std::abs(p.amplitude[2])});
  const double scale = property::within(5.0, 50.0) / largest;
  for (double& a : p.amplitude) a *= scale;
  RC_LOG() << "nearly stopping at s0 = " << s0 << " (z' " << eps << " of its peak); ";
}

/// A generated case: a path (dense or sparse) and limits, at least one of which is set.
struct RetimeCase {
  VerticalPath path;
  int rows = 0;
  Limits limits;
};

RetimeCase generate_case() {
  RetimeCase c;
  c.path.sparse = property::pick(4) == 0;  // a quarter sparse
  c.path.duration = property::within(1.0, 8.0);
  if (c.path.sparse) {
    c.rows = 3;
    for (double& z : c.path.rows) z = property::within(250.0, 550.0);
  } else {
    // Rows close enough that the path through them is the formula's to 0.05% in its curvature
    // (the third harmonic at least 20 rows a period).
    c.rows = *rc::gen::resize(100, rc::gen::inRange(400, 1500));
    for (double& a : c.path.amplitude) a = property::within(-50.0, 50.0);
    if (property::pick(3) == 0) nearly_stop_inside(c.path);
  }
  const int which = *rc::gen::resize(100, rc::gen::inRange(1, 8));  // bits: speed, acceleration, force
  if (which & 1) c.limits.speed = property::within(50.0, 600.0);
  if (which & 2) c.limits.acceleration = property::within(500.0, 20000.0);
  if (which & 4) c.limits.force = property::within(7.0, 40.0);
  RC_LOG() << std::setprecision(17) << (c.path.sparse ? "sparse" : "dense") << " path of " << c.rows << " rows over "
           << c.path.duration << " s, amplitudes " << c.path.amplitude[0] << " " << c.path.amplitude[1] << " "
           << c.path.amplitude[2] << ", rows " << c.path.rows[0] << " " << c.path.rows[1] << " " << c.path.rows[2]
           << "; limits v " << c.limits.speed << " a " << c.limits.acceleration << " F " << c.limits.force;
  return c;
}

// The duration is within 0.5% of the optimum and below it by at most the limits' own rounding
// (below would mean a limit broken between the points); the result re-checks feasible, rests
// at the ends where the input does, with every input row among its rows.
TEST(RetimeProperty, IsWithinHalfAPerCentOfTheOptimum) {
  property::check_cases(60 / property::kCaseDivisor, [] {
    const RetimeCase c = generate_case();
    const Robot robot = robot_with(c.limits);
    const LimitEvaluator evaluator(robot);
    std::vector<double> t;
    std::vector<Pose> q;
    rows_of(c.path, c.rows, t, q);
    const Retimed r = retime(evaluator, t, q);
    RC_LOG() << "fault " << static_cast<int>(r.fault) << " at s = " << r.fault_s << ", duration " << r.duration;
    const double optimum = oracle_duration(c.path, c.rows, c.limits, robot.parameters().platform.mass);
    RC_LOG() << "optimum " << optimum;
    if (!std::isfinite(optimum) || optimum <= 0) RC_DISCARD("the oracle finds the path impassable");
    // The retiming runs no path faster than kMaxPathSpeed times its input: a path that barely
    // moves (a sparse one shrunk to three equal rows) takes that long, not the optimum.
    RC_PRE(optimum > 1e3 * c.path.duration / kMaxPathSpeed);
    RC_ASSERT(r.retimed());
    RC_TAG(c.path.sparse ? "sparse" : "dense");
    RC_ASSERT(r.duration <= 1.005 * optimum);
    RC_ASSERT(r.duration >= (1 - 1e-4) * optimum);
    RC_ASSERT(r.recheck.feasible());
    RC_ASSERT(r.starts_at_rest == c.path.at_rest_at_ends());
    RC_ASSERT(r.ends_at_rest == c.path.at_rest_at_ends());
    RC_ASSERT(r.q.front() == q.front());
    RC_ASSERT(r.q.back() == q.back());
    std::size_t at = 0;
    for (const Pose& p : q) {
      while (at < r.q.size() && r.q[at] != p) ++at;
      RC_ASSERT(at < r.q.size());
    }
  });
}

// With a speed limit alone the optimum is the path's length in z over the speed: the integral of
// |z'(s)| / v (the analytic derivative, by the trapezoidal rule on 100,000 intervals).
TEST(RetimeProperty, WithASpeedLimitAloneTakesThePathLengthOverTheSpeed) {
  property::check_cases(40 / property::kCaseDivisor, [] {
    RetimeCase c = generate_case();
    c.limits = Limits{property::within(50.0, 600.0), kUnlimited, kUnlimited};
    const Robot robot = robot_with(c.limits);
    const LimitEvaluator evaluator(robot);
    std::vector<double> t;
    std::vector<Pose> q;
    rows_of(c.path, c.rows, t, q);
    const Retimed r = retime(evaluator, t, q);
    RC_LOG() << "fault " << static_cast<int>(r.fault) << " at s = " << r.fault_s << " limit "
             << limit_name(r.fault_limit) << " use " << r.fault_use.use;
    RC_ASSERT(r.retimed());
    double length = 0.0;
    const int n = 100000;
    for (int j = 0; j < n; ++j) {
      const double a = c.path.duration * j / n, b = c.path.duration * (j + 1) / n;
      length += 0.5 * (b - a) * (std::abs(c.path.z1(a)) + std::abs(c.path.z1(b)));
    }
    // A sparse path moves at its ends: no faster than the input there, a ramp of at most one
    // grid interval each way that the integral does not have.
    const double optimum = length / c.limits.speed;
    RC_LOG() << "duration " << r.duration << ", optimum " << optimum;
    RC_ASSERT(r.duration <= 1.01 * optimum + (c.path.sparse ? 2.0 * c.path.duration / 1000 : 0.0));
    RC_ASSERT(r.duration >= 0.999 * optimum);
  });
}

// A looser limit never gives a longer motion, and a feasible input is never made slower: the
// input timing is one the limits allow (the limits set 10% above its own peaks).
TEST(RetimeProperty, IsMonotoneInEveryLimitAndNeverSlowerThanAFeasibleInput) {
  property::check_cases(40 / property::kCaseDivisor, [] {
    RetimeCase c = generate_case();
    const double mass = Robot().parameters().platform.mass;
    double peak_speed = 0, peak_acceleration = 0, peak_force = 0;
    for (int j = 0; j <= 20000; ++j) {
      const double s = c.path.duration * j / 20000;
      peak_speed = std::max(peak_speed, std::abs(c.path.z1(s)));
      peak_acceleration = std::max(peak_acceleration, std::abs(c.path.z2(s)));
      peak_force = std::max(peak_force, std::abs(mass * (property::kGravityMm + c.path.z2(s)) / 6000.0));
    }
    Limits tight = c.limits;
    if (std::isfinite(tight.speed)) tight.speed = 1.1 * peak_speed + 1.0;
    if (std::isfinite(tight.acceleration)) tight.acceleration = 1.1 * peak_acceleration + 1.0;
    if (std::isfinite(tight.force)) tight.force = 1.1 * peak_force + 0.1;
    std::vector<double> t;
    std::vector<Pose> q;
    rows_of(c.path, c.rows, t, q);
    const Robot tight_robot = robot_with(tight);
    const LimitEvaluator tight_evaluator(tight_robot);
    const Retimed a = retime(tight_evaluator, t, q);
    RC_ASSERT(a.retimed());
    RC_ASSERT(a.duration <= c.path.duration * (1 + 1e-6));
    // Loosen one of the limits set.
    Limits loose = tight;
    const double factor = property::within(1.0, 2.0);
    const int k = property::pick(3);
    double* limit = k == 0 ? &loose.speed : k == 1 ? &loose.acceleration : &loose.force;
    RC_PRE(std::isfinite(*limit));
    *limit *= factor;
    const Robot loose_robot = robot_with(loose);
    const LimitEvaluator loose_evaluator(loose_robot);
    const Retimed b = retime(loose_evaluator, t, q);
    RC_ASSERT(b.retimed());
    RC_LOG() << "tight " << a.duration << " (" << a.refinements << " refinements), loose " << b.duration << " ("
             << b.refinements << ")";
    // (to a millionth: the re-check's refinements of the two grids differ in the last digits)
    RC_ASSERT(b.duration <= a.duration * (1 + 1e-6));
  });
}

}  // namespace
}  // namespace hexaglide
