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

double smooth_step_integral(double tau) {
  if (tau <= 0.0) return 0.0;
  if (tau >= 1.0) return tau - 0.5;
  const double t4 = tau * tau * tau * tau;
  return t4 * tau * (7.0 + tau * (-14.0 + tau * (10.0 - 2.5 * tau)));
}

BallReference ReferenceBlend::applied_to(const BallReference& raw, double t) const {
  if (!(duration > 0.0) || t >= start + duration) return raw;
  const double T = duration, tau = (t - start) / T;
  const std::array<double, 5> s = smooth_step(tau);
  // d = b - raw, with b the ball's motion braked to rest over the blend: b' = v0 (1 - s), so
  // that b starts with the ball's position, velocity and zero acceleration, jerk and snap.
  const std::array<Vector2, 5> d = {from_position + from_velocity * (T * (tau - smooth_step_integral(tau))) - raw.p,
                                    from_velocity * (1.0 - s[0]) - raw.v, -from_velocity * (s[1] / T) - raw.a,
                                    -from_velocity * (s[2] / (T * T)) - raw.jerk,
                                    -from_velocity * (s[3] / (T * T * T)) - raw.snap};
  // r = raw + (1 - s) d, differentiated by Leibniz's rule; m = 1 - s in t: m^(k) = -s^(k) / T^k.
  const double m[5] = {1.0 - s[0], -s[1] / T, -s[2] / (T * T), -s[3] / (T * T * T), -s[4] / (T * T * T * T)};
  BallReference r = raw;
  r.p += m[0] * d[0];
  r.v += m[0] * d[1] + m[1] * d[0];
  r.a += m[0] * d[2] + 2 * m[1] * d[1] + m[2] * d[0];
  r.jerk += m[0] * d[3] + 3 * m[1] * d[2] + 3 * m[2] * d[1] + m[3] * d[0];
  r.snap += m[0] * d[4] + 4 * m[1] * d[3] + 6 * m[2] * d[2] + 4 * m[3] * d[1] + m[4] * d[0];
  return r;
}

}  // namespace hexaglide
