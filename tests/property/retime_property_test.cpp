// The retiming's claims on generated paths (docs/model.md "Retiming"): time-optimal within 1%
// of an independent solver, never faster than the limits allow, monotone in every limit, never
// slower than a feasible input, every input row kept. The paths are vertical (every slider moves
// with the platform's centre: z_i = z + const), so that the limits are known here in closed
// form for the thesis' massless legs: slider speed |z'| s_dot, acceleration z' s_ddot + z''
// s_dot^2, force -m (g + z_ddot) / 6 on each actuator (the rails vertical, the legs alike).
// The oracle is a fine-grid solution written here from the closed forms (Oracle below), on a
// grid forty times finer than the retiming's. Paths: smooth ones with
// reversals sampled densely (at rest at both ends), and sparse ones of three rows (the
// parabola through them, moving at its ends). Breaking the retiming to check these tests
// (tests/property/README in the closing note of issue 30): constraints at one end of each
// interval only (the optimum identity fails by 2-9%), the old tangent bound of friction
// (the looser-limit test), the natural spline's ends (the rows test).
#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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

  double z(double s) const {
    if (sparse) return parabola(s, 0);
    double v = 400.0;
    for (int k = 0; k < 3; ++k) v += amplitude[k] * (1 - std::cos(2 * std::numbers::pi * (k + 1) * s / duration));
    return v;
  }
  double z1(double s) const {
    if (sparse) return parabola(s, 1);
    double v = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double w = 2 * std::numbers::pi * (k + 1) / duration;
      v += amplitude[k] * w * std::sin(w * s);
    }
    return v;
  }
  double z2(double s) const {
    if (sparse) return parabola(s, 2);
    double v = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double w = 2 * std::numbers::pi * (k + 1) / duration;
      v += amplitude[k] * w * w * std::cos(w * s);
    }
    return v;
  }
  /// The parabola through (0, rows[0]), (T/2, rows[1]), (T, rows[2]) or its derivative.
  double parabola(double s, int derivative) const {
    const double h = duration / 2, c = (rows[2] - 2 * rows[1] + rows[0]) / (2 * h * h);
    const double b = (rows[1] - rows[0]) / h - c * h;
    if (derivative == 0) return rows[0] + b * s + c * s * s;
    if (derivative == 1) return b + 2 * c * s;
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

/// The oracle: the fastest timing of the path within the limits, on a grid of `intervals`
/// (forty times the retiming's), written here for the vertical path alone: x = s_dot^2 at the
/// grid points, u = s_ddot constant on each interval, every limit at both ends of it (x + 2
/// delta u at the far end). Backwards, the largest x at each point from which the end can be
/// reached (by bisection on x, the u each end allows intersected in closed form); forwards,
/// the largest u each time. The ends no faster than the input's (x <= 1) unless the path
/// rests there. Its own error is that of its grid, 0.02% or less on these paths.
struct Oracle {
  const VerticalPath& p;
  Limits l;
  double a_lo, a_hi;

  /// The u with every limit at s for x there, x = x0 + 2 t u (t = 0 at the near end, the
  /// interval's length at the far end), intersected into [lo, hi].
  void clip(double s, double x0, double t, double& lo, double& hi) const {
    const double d1 = p.z1(s), d2 = p.z2(s);
    // Speed: d1^2 (x0 + 2 t u) <= v^2.
    if (std::isfinite(l.speed) && d1 != 0) {
      const double room = l.speed * l.speed / (d1 * d1) - x0;
      if (t == 0) {
        if (room < 0) lo = kUnlimited;
      } else {
        hi = std::min(hi, room / (2 * t));
      }
    }
    // Acceleration: a_lo <= d1 u + d2 (x0 + 2 t u) <= a_hi, a line in u.
    const double c1 = d1 + 2 * t * d2, c0 = d2 * x0;
    if (c1 == 0) {
      if (c0 < a_lo || c0 > a_hi) lo = kUnlimited;
    } else {
      const double u1 = (a_lo - c0) / c1, u2 = (a_hi - c0) / c1;
      lo = std::max(lo, std::min(u1, u2));
      hi = std::min(hi, std::max(u1, u2));
    }
  }
  /// The u from x at point j that meet both ends' limits and land in [0, next] at j + 1.
  std::pair<double, double> u_range(double s, double delta, double x, double next) const {
    double lo = -x / (2 * delta), hi = (next - x) / (2 * delta);
    clip(s, x, 0.0, lo, hi);
    clip(s + delta, x, delta, lo, hi);
    return {lo, hi};
  }
  double duration(int intervals) const {
    const double delta = p.duration / intervals;
    std::vector<double> k(intervals + 1);
    const double end_cap = p.at_rest_at_ends() ? 1e12 : 1.0;
    k[intervals] = end_cap;
    {
      double lo = -kUnlimited, hi = kUnlimited;
      clip(p.duration, end_cap, 0.0, lo, hi);
      if (!(lo <= hi)) {  // the end's own limits at x alone (a turning point's z'' x)
        double a = 0, b = end_cap;
        for (int it = 0; it < 100; ++it) {
          const double m = 0.5 * (a + b);
          double l2 = -kUnlimited, h2 = kUnlimited;
          clip(p.duration, m, 0.0, l2, h2);
          (l2 <= h2 ? a : b) = m;
        }
        k[intervals] = a;
      }
    }
    for (int j = intervals; j-- > 0;) {
      const double s = j * delta;
      const auto feasible = [&](double x) {
        const auto [lo, hi] = u_range(s, delta, x, k[j + 1]);
        return lo <= hi;
      };
      double a = 0, b = j == 0 && !p.at_rest_at_ends() ? 1.0 : 1e12;
      if (feasible(b)) {
        k[j] = b;
        continue;
      }
      if (!feasible(0)) return kUnlimited;  // no speed passes
      for (int it = 0; it < 200 && b - a > 1e-12 * b; ++it) (feasible(0.5 * (a + b)) ? a : b) = 0.5 * (a + b);
      k[j] = a;
    }
    double x = k[0], t = 0.0;
    for (int j = 0; j < intervals; ++j) {
      const auto [lo, hi] = u_range(j * delta, delta, x, k[j + 1]);
      const double next = std::clamp(x + 2 * delta * std::max(lo, hi), 0.0, k[j + 1]);
      t += 2 * delta / (std::sqrt(x) + std::sqrt(next));
      x = next;
    }
    return t;
  }
};

double oracle_duration(const VerticalPath& p, const Limits& l, double mass, int intervals) {
  const auto [a_lo, a_hi] = allowed_acceleration(l, mass);
  return Oracle{p, l, a_lo, a_hi}.duration(intervals);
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

// The duration is within 1% of the independent solver's, never below it by more than its own
// error (which would mean a limit broken between the points), and the result re-checks
// feasible with every input row among its rows.
TEST(RetimeProperty, IsWithinOnePerCentOfTheOptimum) {
  property::check_cases(60 / property::kCaseDivisor, [] {
    const RetimeCase c = generate_case();
    const Robot robot = robot_with(c.limits);
    const LimitEvaluator evaluator(robot);
    std::vector<double> t;
    std::vector<Pose> q;
    rows_of(c.path, c.rows, t, q);
    const Retimed r = retime(evaluator, t, q);
    RC_LOG() << "fault " << static_cast<int>(r.fault) << " at s = " << r.fault_s << ", duration " << r.duration;
    const double optimum = oracle_duration(c.path, c.limits, robot.parameters().platform.mass, 80000);
    RC_LOG() << "optimum " << optimum;
    if (!std::isfinite(optimum) || optimum <= 0) RC_DISCARD("the oracle finds the path impassable");
    RC_ASSERT(r.retimed());
    RC_TAG(c.path.sparse ? "sparse" : "dense");
    if (std::getenv("RATIO"))
      std::printf("RATIO %.5f %d %s rows %d T %.2f amp %.1f %.1f %.1f v %g a %g F %g grid %zu\n", r.duration / optimum,
                  r.refinements, c.path.sparse ? "sparse" : "dense", c.rows, c.path.duration, c.path.amplitude[0],
                  c.path.amplitude[1], c.path.amplitude[2], c.limits.speed, c.limits.acceleration, c.limits.force,
                  r.s.size());
    RC_ASSERT(r.duration <= 1.01 * optimum);
    RC_ASSERT(r.duration >= 0.999 * optimum);
    RC_ASSERT(r.recheck.feasible());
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
    if (std::getenv("RATIO") && !r.retimed()) {
      for (int k = 0; k < 4; ++k) std::printf("q %.17g %.17g   t %.17g\n", q[k < 3 ? k : 2][2], r.q[k][2], r.t[k]);
      std::printf("speed %.17g\n", c.limits.speed);
    }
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
