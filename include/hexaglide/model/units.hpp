#pragma once
/// The unit conversions of the core, stated once. Lengths are in mm throughout (docs/interface.md
/// "Units"), so the dynamics of the platform and of the ball work in kg, mm and s: a force of
/// 1 N is 1 kg m/s^2 = 1000 kg mm/s^2, and a moment of 1 N mm is 1000 kg mm^2/s^2. Every
/// function converts at its boundary and says which unit it takes.
#include <cmath>
#include <cstdint>

namespace hexaglide {

/// kg mm/s^2 per N (and kg mm^2/s^2 per N mm).
inline constexpr double kKgMmPerS2PerNewton = 1000.0;
/// mm per m: gravity is given in m/s^2 (RobotParameters::gravity).
inline constexpr double kMmPerM = 1000.0;
/// J per kg mm^2/s^2: what an energy computed in kg and mm is in joules.
inline constexpr double kJoulesPerKgMm2PerS2 = 1e-6;
/// W per N mm/s: the power of a force (N) on a slider moving at mm/s.
inline constexpr double kWattsPerNewtonMmPerS = 1e-3;

/// The time (s) of tick k of period dt: k / (1 / dt) when 1 / dt is a whole number (1000 for
/// 1 ms), so that tick 9 is the double nearest 0.009, which prints as 0.009, where 9 * 0.001 is
/// 0.009000000000000001; k dt otherwise. Every sampled run (fd, path, ball) times its rows so.
inline double tick_time(std::int64_t k, double dt) {
  const double rate = 1.0 / dt, whole = std::round(rate);
  if (whole >= 1.0 && std::abs(rate - whole) <= 1e-9 * whole) return static_cast<double>(k) / whole;
  return static_cast<double>(k) * dt;
}

}  // namespace hexaglide
