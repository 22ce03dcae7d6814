#pragma once
/// How the controller hands the ball over to its target (at first sight of the ball, or when
/// the target jumps): a smooth 7th-order move from where the ball is to the raw target, never
/// away from it. No allocation.
#include <array>

#include "hexaglide/ball/path.hpp"
#include "hexaglide/model/types.hpp"

namespace hexaglide {

/// The 7th-order smooth step s(tau) = 35 tau^4 - 84 tau^5 + 70 tau^6 - 20 tau^7 on [0, 1] (0
/// before, 1 after) and its first four derivatives at tau: {s, s', s'', s''', s''''}. Its
/// first three derivatives vanish at both ends, so a move built on it starts and ends with no
/// velocity, acceleration or jerk.
std::array<double, 5> smooth_step(double tau);

/// The integral of smooth_step from 0 to tau (tau - 1/2 after 1).
double smooth_step_integral(double tau);

/// A hand-over from the ball to the raw reference: r(t) = (1 - s(tau)) b(t) + s(tau) raw(t),
/// tau = (t - start) / T, where b is the ball's own motion braked smoothly to rest over the
/// blend (b' = v0 (1 - s), so b stops v0 T / 2 further on). r starts at the ball, with its
/// velocity and no acceleration, and always lies between b and the raw reference, so its
/// distance to the raw reference, (1 - s) |b - raw|, only shrinks while |b - raw| does not
/// grow: the reference moves from the ball towards the path, never away from it. From tau = 1
/// on r is the raw reference, which it meets with its first three derivatives.
struct ReferenceBlend {
  double start = 0.0;                       ///< s
  double duration = 0.0;                    ///< T, s; 0: no blend
  Vector2 from_position = Vector2::Zero();  ///< the ball's (or the last reference's) position at start, mm
  Vector2 from_velocity = Vector2::Zero();  ///< its velocity, mm/s
  /// The raw reference handed over to at time t (derivatives included).
  BallReference applied_to(const BallReference& raw, double t) const;
};

}  // namespace hexaglide
