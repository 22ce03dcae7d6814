#pragma once
// The retiming's limits as bounds on the path acceleration u = s_ddot at a path point where
// the path speed squared x = s_dot^2 is known, or moves with u (internal to the core;
// docs/model.md "Retiming"). At a grid point's own x every limit is linear in u and computed
// exactly, rail friction included (friction depends on the slider speed lambda' sqrt(x) only);
// at the far end of an interval, where x + 2 delta u is reached, friction is bounded by the
// tangent or chord of its concave (or convex) law on the range of x there, on the side that
// makes the limit stricter: the bound is exact where it binds.
#include <array>
#include <cstdint>
#include <limits>

#include "feasibility/retime_path.hpp"
#include "hexaglide/feasibility/limits.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide::detail {

/// Which of the retimed limits a bound takes in (a bit per kRetimedLimits entry).
using LimitMask = std::uint8_t;
inline constexpr LimitMask kAllRetimedLimits = 0xF;
inline constexpr LimitMask kSpeedBit = 1, kAccelerationBit = 2, kForceBit = 4, kTorqueBit = 8;

/// What the bounds need of the robot, once: its limits (+infinity where unset), aimed a hair
/// inside, its friction law and its drives' constants.
struct SpeedLimits {
  explicit SpeedLimits(const Robot& robot);
  const Robot& robot;  ///< with its rail friction
  double max_speed, max_acceleration, max_force, max_torque;
  bool friction;
  /// F_c,i (N), each rail's own Coulomb friction: where slider i moves slower than
  /// kCoulombBandSpeed, its friction is taken anywhere within +-F_c,i (see clip_limits).
  Vector6 coulomb = Vector6::Zero();
  /// Motor torque = inertia * lambda_ddot + load * kappa * tau (drive.hpp's motor_load), kappa
  /// 1 / eta when the motor drives the slider (tau lambda_dot >= 0), eta when it is driven.
  double inertia = 0.0, load = 0.0, efficiency = 1.0;
  /// The limits set, as a mask.
  LimitMask set = 0;
};

/// An interval of u; `feasible` false when a limit that does not depend on u fails.
struct UBounds {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool feasible = true;
  /// The limit (a kRetimedLimits bit) whose rows are being clipped, and the ones that set lo
  /// and hi last (0: none, or a bound given otherwise).
  LimitMask by = 0, lo_by = 0, hi_by = 0;
  bool empty() const { return !feasible || !(lo <= hi); }
  /// Narrows to u <= at (u >= at), the limit `by` setting it where it narrows.
  void lower_hi(double at) {
    if (at < hi) hi = at, hi_by = by;
  }
  void raise_lo(double at) {
    if (at > lo) lo = at, lo_by = by;
  }
  /// Narrows to c0 + c1 u <= bound.
  void clip(double c0, double c1, double bound) {
    if (c1 > 0.0)
      lower_hi((bound - c0) / c1);
    else if (c1 < 0.0)
      raise_lo((bound - c0) / c1);
    else if (!(c0 <= bound))
      feasible = false;
  }
};

/// x at the point as a function of u: x = w0 + w1 u; for the far end of an interval (w1 =
/// 2 delta > 0), the range [w_lo, w_hi] it can take there, on which friction is bounded.
struct SpeedAt {
  double w0 = 0.0, w1 = 0.0;
  double w_lo = 0.0, w_hi = 0.0;
};

/// Below this slider speed (mm/s, five times the Coulomb law's smoothing speed) the friction a
/// motion meets is taken as anything within +-F_c: near a slider's rest or reversal the
/// smoothed law turns over a fraction of a mm/s, and what the feasibility check reads there
/// depends on velocities estimated from the rows to that precision.
inline constexpr double kCoulombBandSpeed = 5.0;

/// Narrows `b` by the limits in `mask` at one side of point p, with x as `at` says.
void clip_limits(const SpeedLimits& limits, const PathPoint& p, const PathSide& side, const SpeedAt& at, LimitMask mask,
                 UBounds& b);

/// The largest x each limit in `mask` allows at p by the speed limit alone: (v / lambda')^2
/// over the legs (+infinity where no leg moves or the limit is unset).
double speed_cap(const SpeedLimits& limits, const PathPoint& p, LimitMask mask);

}  // namespace hexaglide::detail
