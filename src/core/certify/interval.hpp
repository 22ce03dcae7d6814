#pragma once
/// Interval arithmetic that rounds outward (Boost.Interval), for the certifier only (internal:
/// the public headers stay free of Boost). Every file that includes this must be compiled
/// with -frounding-math (src/core/CMakeLists.txt), so that the compiler neither folds nor
/// moves floating-point operations across a change of the rounding mode.
///
/// The intervals here are Boost's "unprotected" ones: they assume the FPU rounds upward (each
/// lower bound is computed as -((-a) op b), rounded up) and do not switch the mode on every
/// operation, which would cost two fesetround calls per operation. Nothing here may switch
/// the mode inside a computation (see sqrt_clamped): the compiler may move floating-point
/// operations across such a switch. Any code that computes
/// with them must therefore hold a RoundingUpward for as long as it does (one per thread; the
/// rounding mode is per thread). Plain double arithmetic inside such a scope rounds upward
/// too: it is only used where any approximation will do (midpoints, the preconditioner).
#include <array>
#include <cmath>
#include <limits>

#include <boost/numeric/interval.hpp>

// Outward rounding needs IEEE arithmetic as it is. -ffast-math and -ffinite-math-only let the
// compiler assume away infinities and NaNs. -fassociative-math (GCC defines
// __ASSOCIATIVE_MATH__; it comes with -funsafe-math-optimizations, with -ffast-math even under
// -fno-finite-math-only, or given with -fno-signed-zeros -fno-trapping-math) lets it
// reassociate: a lower bound -((-a) - b) becomes a + b, rounded up like the upper one, and every
// interval sum collapses to a point. -freciprocal-math (__RECIPROCAL_MATH__) turns a / b into
// a * (1 / b), rounded twice. -fno-signed-zeros (__NO_SIGNED_ZEROS__) and -fno-trapping-math
// (__NO_TRAPPING_MATH__) give up what code that depends on the rounding mode relies on (-(a - b)
// is not b - a when rounding upward; operations stay where they are written). With any of them
// every enclosure would be a guess.
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__ != 0)
#error "the certifier's interval arithmetic must not be built with -ffast-math or -ffinite-math-only"
#endif
#if defined(__ASSOCIATIVE_MATH__) || defined(__RECIPROCAL_MATH__)
#error "the certifier's intervals must not be built with -fassociative-math or -freciprocal-math"
#endif
#if defined(__NO_SIGNED_ZEROS__) || defined(__NO_TRAPPING_MATH__)
#error "the certifier's intervals must not be built with -fno-signed-zeros or -fno-trapping-math"
#endif

namespace hexaglide::detail {

namespace bi = boost::numeric::interval_lib;

/// The protected interval type: each of its operations saves the rounding mode, rounds
/// upward and restores the mode (what RoundingUpward does once for a whole computation).
using ProtectedInterval =
    boost::numeric::interval<double,
                             bi::policies<bi::save_state<bi::rounded_arith_opp<double>>, bi::checking_base<double>>>;

/// The interval used in all computations: valid only while a RoundingUpward is alive.
using Interval = bi::unprotect<ProtectedInterval>::type;

/// Sets the FPU to round upward for its lifetime and restores the previous mode after
/// (RAII); required around every computation with Interval.
using RoundingUpward = ProtectedInterval::traits_type::rounding;

/// The square root of v in the current rounding mode (upward inside a RoundingUpward), out of
/// line (interval.cpp) and fenced by empty volatile asm statements on its argument and result,
/// so that the compiler can neither fold it nor move it across the change of mode: GCC does
/// not order floating point around fesetround, even with -frounding-math.
double sqrt_upward(double v);

/// Whether the floating-point unit computes as the intervals need, checked at run time inside
/// a RoundingUpward: additions, divisions and square roots round upward, and subnormal
/// numbers are neither flushed to zero as results (FTZ) nor read as zero (DAZ). The certifier
/// refuses to certify when it is false.
bool interval_rounding_is_sound();

/// A point interval [v, v].
inline Interval point(double v) { return Interval(v, v); }

/// Largest absolute value of the interval (its magnitude).
inline double mag(const Interval& a) { return std::max(-a.lower(), a.upper()); }

/// Smallest absolute value of the interval (its mignitude): 0 when it contains 0.
inline double mig(const Interval& a) { return a.lower() > 0.0 ? a.lower() : a.upper() < 0.0 ? -a.upper() : 0.0; }

/// True when every value of `a` is > 0, resp. < 0.
inline bool positive(const Interval& a) { return a.lower() > 0.0; }
inline bool negative(const Interval& a) { return a.upper() < 0.0; }

/// The sign of every value of `a`: +1, -1, or 0 when `a` contains 0 (or is not a number).
inline int certain_sign(const Interval& a) { return positive(a) ? 1 : negative(a) ? -1 : 0; }

/// Number of coordinates of a box: x, y (mm) and the Gibbs vector g1, g2, g3.
inline constexpr int kBoxDims = 5;

/// An interval and enclosures of its partial derivatives with respect to the five box
/// coordinates (forward-mode automatic differentiation over intervals). `bounded` is false
/// when a derivative is unbounded over the box (the square root of an interval reaching 0:
/// a bar that may be horizontal); the derivatives are then meaningless.
struct Dual {
  Interval v;
  std::array<Interval, kBoxDims> d{};
  bool bounded = true;

  Dual() : v(0.0) { d.fill(Interval(0.0)); }
  /// A constant.
  explicit Dual(const Interval& value) : v(value) { d.fill(Interval(0.0)); }
  /// Box coordinate k with value `value` (derivative 1 along k).
  static Dual variable(const Interval& value, int k) {
    Dual r(value);
    r.d[k] = Interval(1.0);
    return r;
  }
};

inline Dual operator+(const Dual& a, const Dual& b) {
  Dual r(a.v + b.v);
  for (int k = 0; k < kBoxDims; ++k) r.d[k] = a.d[k] + b.d[k];
  r.bounded = a.bounded && b.bounded;
  return r;
}
inline Dual operator-(const Dual& a, const Dual& b) {
  Dual r(a.v - b.v);
  for (int k = 0; k < kBoxDims; ++k) r.d[k] = a.d[k] - b.d[k];
  r.bounded = a.bounded && b.bounded;
  return r;
}
inline Dual operator-(const Dual& a) {
  Dual r(-a.v);
  for (int k = 0; k < kBoxDims; ++k) r.d[k] = -a.d[k];
  r.bounded = a.bounded;
  return r;
}
inline Dual operator*(const Dual& a, const Dual& b) {
  Dual r(a.v * b.v);
  for (int k = 0; k < kBoxDims; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
  r.bounded = a.bounded && b.bounded;
  return r;
}
inline Dual operator*(const Dual& a, const Interval& c) {
  Dual r(a.v * c);
  for (int k = 0; k < kBoxDims; ++k) r.d[k] = a.d[k] * c;
  r.bounded = a.bounded;
  return r;
}
inline Dual operator*(const Interval& c, const Dual& a) { return a * c; }
inline Dual operator+(const Dual& a, const Interval& c) {
  Dual r = a;
  r.v += c;
  return r;
}
inline Dual operator+(const Interval& c, const Dual& a) { return a + c; }
inline Dual operator-(const Dual& a, const Interval& c) {
  Dual r = a;
  r.v -= c;
  return r;
}
inline Dual operator-(const Interval& c, const Dual& a) { return Dual(c) - a; }
/// a / b. Precondition: b excludes 0 (every denominator here is 1 + |g|^2 >= 1).
inline Dual operator/(const Dual& a, const Dual& b) {
  Dual r(a.v / b.v);
  const Interval b2 = boost::numeric::square(b.v);
  for (int k = 0; k < kBoxDims; ++k) r.d[k] = (a.d[k] * b.v - a.v * b.d[k]) / b2;
  r.bounded = a.bounded && b.bounded;
  return r;
}
inline Dual square(const Dual& a) {
  Dual r(boost::numeric::square(a.v));
  for (int k = 0; k < kBoxDims; ++k) r.d[k] = Interval(2.0) * a.v * a.d[k];
  r.bounded = a.bounded;
  return r;
}
/// sqrt(max(a, 0)): the square root of the radicand with a negative radicand taken as 0 (such
/// points are outside the workspace; the clamp keeps the function continuous and finite).
/// Computed in the upward mode only: Boost's own sqrt switches to downward and back for the
/// lower end, and GCC may move or merge sqrt across those switches (it does not model the
/// rounding mode as state even with -frounding-math: the upper end of sqrt([2, 2]) came out
/// rounded down). The upward root of the lower end minus one ulp is a lower bound.
inline Interval sqrt_clamped(const Interval& a) {
  if (!(a.upper() >= 0.0)) return Interval(0.0);
  const double upper = sqrt_upward(a.upper());
  const double lower = a.lower() > 0.0 ? std::nextafter(sqrt_upward(a.lower()), 0.0) : 0.0;
  return Interval(lower, upper);
}

/// sqrt_clamped on a dual. Its derivative 1 / (2 sqrt(a)) is bounded only where a stays above 0.
inline Dual sqrt(const Dual& a) {
  Dual r(sqrt_clamped(a.v));
  if (r.v.lower() > 0.0) {
    const Interval twice = Interval(2.0) * r.v;
    for (int k = 0; k < kBoxDims; ++k) r.d[k] = a.d[k] / twice;
    r.bounded = a.bounded;
  } else {
    r.bounded = false;
  }
  return r;
}

/// The same operations on plain intervals, so that templates run on both.
inline Interval square(const Interval& a) { return boost::numeric::square(a); }
inline Interval sqrt(const Interval& a) { return sqrt_clamped(a); }
inline const Interval& value(const Interval& a) { return a; }
inline const Interval& value(const Dual& a) { return a.v; }

}  // namespace hexaglide::detail
