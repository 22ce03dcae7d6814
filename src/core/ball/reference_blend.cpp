// The hand-over of a jump of the target: reference_blend.hpp.
#include "hexaglide/ball/reference_blend.hpp"

namespace hexaglide {

std::array<double, 5> smooth_step(double tau) {
  if (tau <= 0.0) return {0, 0, 0, 0, 0};
  if (tau >= 1.0) return {1, 0, 0, 0, 0};
  const double t = tau, t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t, t6 = t5 * t, t7 = t6 * t;
  return {35 * t4 - 84 * t5 + 70 * t6 - 20 * t7, 140 * t3 - 420 * t4 + 420 * t5 - 140 * t6,
          420 * t2 - 1680 * t3 + 2100 * t4 - 840 * t5, 840 * t - 5040 * t2 + 8400 * t3 - 4200 * t4,
          840 - 10080 * t + 25200 * t2 - 16800 * t3};
}

BallReference ReferenceBlend::applied_to(const BallReference& raw, double t) const {
  if (!(duration > 0.0) || t >= start + duration) return raw;
  const double T = duration, tau = (t - start) / T;
  const std::array<double, 5> s = smooth_step(tau);
  // o = (1 - s) w with w = e0 + e0_dot T tau (linear in tau), differentiated in tau, then / T^k.
  const Vector2 w = offset + offset_rate * (T * tau);
  const Vector2 w1 = offset_rate * T;
  BallReference r = raw;
  r.p += (1 - s[0]) * w;
  r.v += (-s[1] * w + (1 - s[0]) * w1) / T;
  r.a += (-s[2] * w - 2 * s[1] * w1) / (T * T);
  r.jerk += (-s[3] * w - 3 * s[2] * w1) / (T * T * T);
  r.snap += (-s[4] * w - 4 * s[3] * w1) / (T * T * T * T);
  return r;
}

}  // namespace hexaglide
