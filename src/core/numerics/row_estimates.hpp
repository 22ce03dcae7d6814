#pragma once
// The motion a trajectory's rows stand for, as the feasibility check and the retiming read it
// (docs/model.md "Feasibility of a trajectory"; internal to the core). Each row's velocity and
// acceleration are divided differences of the rows around it, and between rows the motion is
// the cubic whose acceleration runs linearly from one row's to the next's:
//
// - at an inner row k, the velocity and acceleration of the parabola through rows k-1, k, k+1:
//   the velocity is the mean of the two intervals' mean velocities, each weighted by the other
//   interval's length (second order for any spacing), the acceleration 2 q[t_k-1, t_k, t_k+1].
//   Both are means of the motion's own velocity and acceleration over the two intervals about
//   the row (positive weights; the divided differences' Peano kernels are positive), so they
//   can never exceed the largest the motion has there: a sampled bang-bang motion reads at its
//   own acceleration, where an interpolating spline rings past it.
// - at the first and last rows, the acceleration of the nearest inner row (a mean too: never an
//   invented 0, and a motion that starts at 150% of a limit reads 150% there). The velocity
//   there is the end interval's mean velocity carried to the row along the acceleration's
//   trend (the cubic whose acceleration runs linearly, its end value the inner rows' trend
//   carried on where the next two agree: minmod; exact for a motion that starts at rest with a
//   jerk), kept between the mean and its straight extrapolation from the next row (exact on a
//   parabola); for the check's verdict, no faster than the rows next to it go either, so that a
//   motion that starts with a jump is not read faster than its rows go.
// - Vector: a fixed-size Eigen vector (a pose's six coordinates).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

namespace hexaglide::detail {

/// The velocity at the middle row of three: the parabola's, (h1 d0 + h0 d1) / (h0 + h1) with
/// d0, d1 the intervals' mean velocities and h0, h1 their lengths.
template <class Vector>
Vector inner_velocity(double t0, double t1, double t2, const Vector& y0, const Vector& y1, const Vector& y2) {
  const double h0 = t1 - t0, h1 = t2 - t1;
  return (h1 * ((y1 - y0) / h0) + h0 * ((y2 - y1) / h1)) / (h0 + h1);
}

/// The mean acceleration over [t0, t2] at the middle row: 2 q[t0, t1, t2].
template <class Vector>
Vector inner_acceleration(double t0, double t1, double t2, const Vector& y0, const Vector& y1, const Vector& y2) {
  return (2.0 / (t2 - t0)) * ((y2 - y1) / (t2 - t1) - (y1 - y0) / (t1 - t0));
}

/// The one of a and b nearer 0 when they have one sign, else 0 (minmod).
inline double minmod(double a, double b) {
  if (a * b <= 0.0) return 0.0;
  return std::abs(a) < std::abs(b) ? a : b;
}

/// The acceleration's trend carried to an end row at t0 from the inner rows' accelerations m1,
/// m2, m3 at t1, t2, t3 nearest it: m1 moved by the minmod of the slopes m1-m2 and m2-m3,
/// component by component (m1 itself where they disagree: the acceleration jumps nearby).
template <class Vector>
Vector acceleration_trend(double t0, double t1, double t2, double t3, const Vector& m1, const Vector& m2,
                          const Vector& m3) {
  Vector m = m1;
  for (int c = 0; c < m.size(); ++c) {
    const double slope = minmod((m1[c] - m2[c]) / (t1 - t2), (m2[c] - m3[c]) / (t2 - t3));
    m[c] = m1[c] + slope * (t0 - t1);
  }
  return m;
}

/// Whether an end row's velocity may read faster than the rows next to it: the check's may not
/// (its verdict reads no more than the rows show), the retiming's path's may (its slopes are
/// exact on a parabola, a sparse path's shape).
enum class EndSpeed : bool { no_faster_than_rows, free };

/// The velocity at an end row: `cubic` (the end interval's cubic's, with the end accelerations)
/// kept between the end interval's mean velocity `mean` and 2 mean - `next` (`next` the inner
/// row's velocity) and, with no_faster_than_rows, no faster than the faster of those two,
/// component by component.
template <class Vector>
Vector end_velocity(const Vector& cubic, const Vector& mean, const Vector& next, EndSpeed end) {
  Vector v = cubic;
  for (int c = 0; c < v.size(); ++c) {
    const double a = mean[c], b = 2.0 * mean[c] - next[c];
    v[c] = std::clamp(cubic[c], std::min(a, b), std::max(a, b));
    if (end == EndSpeed::no_faster_than_rows) {
      const double fastest = std::max(std::abs(mean[c]), std::abs(next[c]));
      v[c] = std::clamp(v[c], -fastest, fastest);
    }
  }
  return v;
}

/// The velocity at an end row (t0, y0) from the row next to it (t1, y1; t1 < t0 at the last
/// row): the end interval's cubic's, its acceleration running from `trend` (the inner rows'
/// trend carried to the end row) to `m1` (the next row's), kept by end_velocity about the
/// interval's mean velocity and `next`, the next row's velocity.
template <class Vector>
Vector end_row_velocity(double t0, double t1, const Vector& y0, const Vector& y1, const Vector& trend, const Vector& m1,
                        const Vector& next, EndSpeed end) {
  const double h = t1 - t0;
  const Vector mean = (y1 - y0) / h;
  return end_velocity<Vector>(mean - (2.0 * trend + m1) * (h / 6.0), mean, next, end);
}

/// The estimates at every row of (t, y) into `out` (each with members `velocity` and
/// `acceleration`): n >= 2 rows, t strictly increasing. With 2 rows the motion is the straight
/// line between them (no acceleration is known).
template <class Vector, class Estimate>
void estimate_rows(std::span<const double> t, std::span<const Vector> y, std::span<Estimate> out, EndSpeed end) {
  const std::size_t n = t.size();
  if (n == 2) {
    const Vector v = (y[1] - y[0]) / (t[1] - t[0]);
    out[0] = {v, Vector::Zero()};
    out[1] = {v, Vector::Zero()};
    return;
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    out[k].acceleration = inner_acceleration(t[k - 1], t[k], t[k + 1], y[k - 1], y[k], y[k + 1]);
    out[k].velocity = inner_velocity(t[k - 1], t[k], t[k + 1], y[k - 1], y[k], y[k + 1]);
  }
  out[0].acceleration = out[1].acceleration;
  out[n - 1].acceleration = out[n - 2].acceleration;
  // The end velocities: the end interval's cubic's, its acceleration running from the trend's
  // value at the end row to the next row's.
  const Vector first_trend =
      n >= 5 ? acceleration_trend(t[0], t[1], t[2], t[3], out[1].acceleration, out[2].acceleration, out[3].acceleration)
             : out[1].acceleration;
  const Vector last_trend = n >= 5 ? acceleration_trend(t[n - 1], t[n - 2], t[n - 3], t[n - 4], out[n - 2].acceleration,
                                                        out[n - 3].acceleration, out[n - 4].acceleration)
                                   : out[n - 2].acceleration;
  out[0].velocity =
      end_row_velocity<Vector>(t[0], t[1], y[0], y[1], first_trend, out[1].acceleration, out[1].velocity, end);
  out[n - 1].velocity = end_row_velocity<Vector>(t[n - 1], t[n - 2], y[n - 1], y[n - 2], last_trend,
                                                 out[n - 2].acceleration, out[n - 2].velocity, end);
}

/// The motion at `time` in the interval between rows (t0, y0, e0) and (t1, y1, e1): the cubic
/// through both rows whose acceleration runs linearly from e0's to e1's, its velocity shifted
/// linearly so that it meets each row's own velocity there (a correction of the order of the
/// interval squared, so that the velocity is continuous from one interval to the next).
/// Preconditions: t0 < t1, t0 <= time <= t1.
template <class Vector, class Estimate>
void motion_between_rows(double t0, double t1, const Vector& y0, const Vector& y1, const Estimate& e0,
                         const Estimate& e1, double time, Vector& value, Vector& velocity, Vector& acceleration) {
  const double h = t1 - t0, a = (t1 - time) / h, b = (time - t0) / h;
  const Vector& m0 = e0.acceleration;
  const Vector& m1 = e1.acceleration;
  value = a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * (h * h / 6.0);
  const Vector slope = (y1 - y0) / h;
  const Vector cubic_at_start = slope - (2.0 * m0 + m1) * (h / 6.0), cubic_at_end = slope + (m0 + 2.0 * m1) * (h / 6.0);
  velocity = slope - ((3 * a * a - 1) * m0 - (3 * b * b - 1) * m1) * (h / 6.0) + a * (e0.velocity - cubic_at_start) +
             b * (e1.velocity - cubic_at_end);
  acceleration = a * m0 + b * m1;
}

/// The C1 path through the rows for the retiming (docs/model.md "Retiming"): on each interval
/// the cubic Hermite polynomial with the rows' values and the check's row velocities, and its
/// derivatives. At a row the acceleration is the interval's own (`piece` names it: the row's
/// acceleration differs from one side to the other). Preconditions: piece + 1 < t.size(),
/// t[piece] <= time <= t[piece + 1].
template <class Vector, class Estimate>
void hermite_on_piece(std::span<const double> t, std::span<const Vector> y, std::span<const Estimate> e,
                      std::size_t piece, double time, Vector& value, Vector& d1, Vector& d2) {
  const double h = t[piece + 1] - t[piece], s = (time - t[piece]) / h;
  const Vector& p0 = y[piece];
  const Vector& p1 = y[piece + 1];
  const Vector m0 = e[piece].velocity * h, m1 = e[piece + 1].velocity * h;
  const double s2 = s * s, s3 = s2 * s;
  value = (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * m1;
  d1 = ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * p1 + (3 * s2 - 2 * s) * m1) / h;
  d2 = ((12 * s - 6) * p0 + (6 * s - 4) * m0 + (-12 * s + 6) * p1 + (6 * s - 2) * m1) / (h * h);
}

}  // namespace hexaglide::detail
