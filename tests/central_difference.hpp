#pragma once
// Central differences for the tests (core and app): the numeric derivative
// (f(x + h) - f(x - h)) / 2h of a scalar, Eigen vector or Eigen matrix valued f, of a scalar x or,
// column by column (a Jacobian), of an Eigen vector x; and one checker that compares it with an
// analytic derivative and, on failure, names the worst entry with both values and their
// difference (an AssertionResult, as Drake's CompareMatrices returns).
//
//   EXPECT_TRUE(matches_central_difference(f, x, h, derivative, tol));            // |error| <= tol
//   EXPECT_TRUE(matches_central_difference(f, x, h, derivative, PerEntry{tol}));  // each entry
//
// A plain tol bounds the Euclidean norm of numeric - derivative (the Frobenius norm for a
// matrix, the absolute difference for a scalar); PerEntry{tol} bounds each entry by
// tol (1 + |derivative entry|).
#include <cmath>
#include <concepts>
#include <cstddef>
#include <sstream>
#include <string>
#include <type_traits>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace hexaglide::testing {

/// Each entry: |numeric - derivative| <= tol (1 + |derivative|).
struct PerEntry {
  double tol;
};

namespace detail {

template <class T>
concept EigenValued = requires {
  typename std::decay_t<T>::Scalar;
  std::decay_t<T>::RowsAtCompileTime;
};

/// A value as a plain Eigen object: a scalar as a 1x1 matrix, an expression evaluated.
template <class T>
auto as_matrix(const T& v) {
  if constexpr (EigenValued<T>)
    return v.eval();
  else
    return ::Eigen::Matrix<T, 1, 1>::Constant(v);
}

template <class T>
std::string describe(const T& x) {
  std::ostringstream s;
  s.precision(12);
  if constexpr (EigenValued<T>)
    s << "(" << x.transpose() << ")";
  else
    s << x;
  return s.str();
}

/// The comparison behind matches_derivative and matches_central_difference; `context` says
/// where the numeric derivative comes from.
template <class N, class D, class Tol>
::testing::AssertionResult compare(const N& numeric_value, const D& derivative_value, Tol tol,
                                   const std::string& context) {
  const auto numeric = as_matrix(numeric_value);
  const auto derivative = as_matrix(derivative_value);
  if (numeric.rows() != derivative.rows() || numeric.cols() != derivative.cols())
    return ::testing::AssertionFailure() << context << ": the numeric derivative is " << numeric.rows() << "x"
                                         << numeric.cols() << ", the derivative " << derivative.rows() << "x"
                                         << derivative.cols();
  // The worst entry: the largest difference, or for PerEntry the largest share of its allowance.
  // A NaN anywhere is the worst.
  ::Eigen::Index worst_row = 0, worst_col = 0;
  double worst = -1.0;
  bool failed = false;
  for (::Eigen::Index j = 0; j < numeric.cols(); ++j)
    for (::Eigen::Index i = 0; i < numeric.rows(); ++i) {
      const double n = static_cast<double>(numeric(i, j)), d = static_cast<double>(derivative(i, j));
      const double difference = std::abs(n - d);
      double share = difference;
      if constexpr (std::same_as<Tol, PerEntry>) {
        share = difference / (1.0 + std::abs(d));
        if (!(difference <= tol.tol * (1.0 + std::abs(d)))) failed = true;
      }
      if (std::isnan(share)) share = INFINITY;
      if (share > worst) {
        worst = share;
        worst_row = i;
        worst_col = j;
      }
    }
  double norm = 0.0;
  if constexpr (!std::same_as<Tol, PerEntry>) {
    norm = static_cast<double>((numeric - derivative).norm());
    if (!(norm <= tol)) failed = true;
  }
  if (!failed) return ::testing::AssertionSuccess();
  const double n = static_cast<double>(numeric(worst_row, worst_col)),
               d = static_cast<double>(derivative(worst_row, worst_col));
  std::ostringstream s;
  s.precision(12);
  s << context << " differs from the derivative: ";
  if constexpr (std::same_as<Tol, PerEntry>)
    s << "entry";
  else
    s << "|numeric - derivative| = " << norm << " > " << tol << "; worst entry";
  if (numeric.size() > 1) {
    s << " (" << worst_row;
    if (numeric.cols() > 1) s << ", " << worst_col;
    s << ")";
  }
  s << ": numeric " << n << ", derivative " << d << ", difference " << n - d;
  if constexpr (std::same_as<Tol, PerEntry>) s << " (allowed " << tol.tol * (1.0 + std::abs(d)) << ")";
  return ::testing::AssertionFailure() << s.str();
}

}  // namespace detail

/// The central difference (f(x + h) - f(x - h)) / 2h of f at the scalar x: a scalar or an Eigen
/// object as f's values are.
template <class F, std::floating_point X>
auto central_difference(const F& f, X x, std::type_identity_t<X> h) {
  const auto up = f(x + h), down = f(x - h);
  if constexpr (detail::EigenValued<decltype(up)>) {
    using S = typename std::decay_t<decltype(up)>::Scalar;
    return ((up - down) / (S(2) * S(h))).eval();
  } else {
    using S = std::decay_t<decltype(up)>;
    return (up - down) / (S(2) * S(h));
  }
}

/// The central differences of a vector valued f at the Eigen vector x along each coordinate,
/// one column each (x + h e_j and x - h e_j): the numeric Jacobian.
template <class F, detail::EigenValued X>
auto central_difference(const F& f, const X& x, double h) {
  using Point = typename X::PlainObject;
  const Point at = x;
  using Value = decltype(detail::as_matrix(f(at)));
  using S = typename Value::Scalar;
  ::Eigen::Matrix<S, Value::RowsAtCompileTime, Point::RowsAtCompileTime> jacobian(detail::as_matrix(f(at)).rows(),
                                                                                  at.rows());
  for (::Eigen::Index j = 0; j < at.rows(); ++j) {
    const Point e = Point::Unit(at.rows(), j) * h;
    jacobian.col(j) = (detail::as_matrix(f(Point(at + e))) - detail::as_matrix(f(Point(at - e)))) / (S(2) * S(h));
  }
  return jacobian;
}

/// Whether a numeric derivative agrees with `derivative` to `tol` (a double: the norm of the
/// difference; PerEntry: each entry), naming the worst entry when not.
template <class N, class D, class Tol>
::testing::AssertionResult matches_derivative(const N& numeric, const D& derivative, Tol tol) {
  return detail::compare(numeric, derivative, tol, "numeric derivative");
}

/// Whether the central difference of f at x with step h agrees with `derivative` to `tol` (a
/// double: the norm of the difference; PerEntry: each entry), naming x, h and the worst entry
/// with both values and their difference when not.
template <class F, class X, class D, class Tol>
::testing::AssertionResult matches_central_difference(const F& f, const X& x, double h, const D& derivative, Tol tol) {
  return detail::compare(central_difference(f, x, h), derivative, tol,
                         "central difference at x = " + detail::describe(x) + " (h = " + detail::describe(h) + ")");
}

}  // namespace hexaglide::testing
