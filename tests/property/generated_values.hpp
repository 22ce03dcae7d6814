#pragma once
// Generated numbers shared by the property tests, and their case budget under the sanitizers.
#include <rapidcheck.h>

namespace hexaglide::property {

/// g in mm/s^2 (the thesis' 9.81 m/s^2), for the closed forms of the forces.
inline constexpr double kGravityMm = 9810.0;

/// Under the sanitizers (about ten times slower) the properties run fewer cases: a fifth, or
/// the ones kSanitized picks.
#ifdef HEXAGLIDE_TESTS_SANITIZED
inline constexpr bool kSanitized = true;
inline constexpr int kCaseDivisor = 5;
#else
inline constexpr bool kSanitized = false;
inline constexpr int kCaseDivisor = 1;
#endif

/// A number in [0, 1) that shrinks towards 0 (RapidCheck's size held at its largest, so that
/// the first cases cover the whole range too). Call inside a property.
inline double unit() { return *rc::gen::resize(100, rc::gen::inRange<int>(0, 1 << 24)) / static_cast<double>(1 << 24); }

/// A number in [lo, hi) that shrinks towards lo.
inline double within(double lo, double hi) { return lo + unit() * (hi - lo); }

/// One of 0 .. n - 1, shrinking towards 0 (the size held at its largest, as unit's).
inline int pick(int n) { return *rc::gen::resize(100, rc::gen::inRange(0, n)); }

}  // namespace hexaglide::property
