#pragma once
/// How the controller hands a jump of its target over to the LQI: a smooth 7th-order move
/// from where the reference was to the raw target. No allocation.
#include <array>

#include "hexaglide/ball/path.hpp"
#include "hexaglide/model/types.hpp"

namespace hexaglide {

/// The 7th-order smooth step s(tau) = 35 tau^4 - 84 tau^5 + 70 tau^6 - 20 tau^7 on [0, 1] (0
/// before, 1 after) and its first four derivatives at tau: {s, s', s'', s''', s''''}. Its
/// first three derivatives vanish at both ends, so a move built on it starts and ends with no
/// velocity, acceleration or jerk.
std::array<double, 5> smooth_step(double tau);

/// A jump of the reference blended in: the offset o(t) = (1 - s(tau)) (e0 + e0_dot T tau),
/// tau = (t - start) / T, added to the raw reference, starts at e0 with rate e0_dot and vanishes
/// with its first three derivatives at tau = 1.
struct ReferenceBlend {
  double start = 0.0;                     ///< s
  double duration = 0.0;                  ///< T, s; 0: no blend
  Vector2 offset = Vector2::Zero();       ///< e0, mm
  Vector2 offset_rate = Vector2::Zero();  ///< e0_dot, mm/s
  /// The raw reference plus the offset at time t (derivatives included).
  BallReference applied_to(const BallReference& raw, double t) const;
};

}  // namespace hexaglide
