#pragma once
// A natural cubic spline through samples of a vector-valued function of time (internal to the
// core): continuous value, first and second derivatives; zero second derivative at both ends.
// Vector: a fixed-size Eigen vector. Used for the platform's pose trajectory (platform_motion.hpp), the ball's
// sampled path (path.hpp) and the feasibility check's trajectory (trajectory_check.hpp).
#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace hexaglide::detail {

/// The second derivatives at the samples of the natural cubic spline through (t[i], y[i])
/// (tridiagonal system, Thomas algorithm). Preconditions: t strictly increasing, sizes equal.
template <class Vector>
std::vector<Vector> natural_spline_second_derivatives(std::span<const double> t, std::span<const Vector> y) {
  const std::size_t n = t.size();
  const Vector zero = Vector::Zero();
  std::vector<Vector> m(n, zero);
  if (n < 3) return m;
  std::vector<double> diag(n, 0.0), upper(n, 0.0);
  std::vector<Vector> rhs(n, zero);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    diag[i] = (h0 + h1) / 3.0;
    upper[i] = h1 / 6.0;
    rhs[i] = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
    if (i > 1) {
      const double f = (h0 / 6.0) / diag[i - 1];
      diag[i] -= f * upper[i - 1];
      rhs[i] -= f * rhs[i - 1];
    }
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m[i] = (rhs[i] - upper[i] * m[i + 1]) / diag[i];
    if (i == 1) break;
  }
  return m;
}

/// The spline's value, first, second and third derivatives at `time` on its piece j, between
/// samples j and j + 1 (Numerical Recipes 3.3). Preconditions: j + 1 < t.size(),
/// t[j] <= time <= t[j + 1].
template <class Vector>
void natural_spline_on_piece(std::span<const double> t, std::span<const Vector> y, std::span<const Vector> m,
                             std::size_t j, double time, Vector& value, Vector& d1, Vector& d2, Vector& d3) {
  const double h = t[j + 1] - t[j];
  const double a = (t[j + 1] - time) / h, b = (time - t[j]) / h;
  value = a * y[j] + b * y[j + 1] + ((a * a * a - a) * m[j] + (b * b * b - b) * m[j + 1]) * (h * h / 6.0);
  d1 = (y[j + 1] - y[j]) / h - ((3 * a * a - 1) * m[j] - (3 * b * b - 1) * m[j + 1]) * (h / 6.0);
  d2 = a * m[j] + b * m[j + 1];
  d3 = (m[j + 1] - m[j]) / h;
}

/// The same at t inside [t.front(), t.back()), its piece found by bisection. Preconditions:
/// t.size() >= 2, t.front() <= time < t.back().
template <class Vector>
void natural_spline_at(std::span<const double> t, std::span<const Vector> y, std::span<const Vector> m, double time,
                       Vector& value, Vector& d1, Vector& d2, Vector& d3) {
  const std::size_t j = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin()) - 1;
  natural_spline_on_piece(t, y, m, j, time, value, d1, d2, d3);
}

}  // namespace hexaglide::detail
