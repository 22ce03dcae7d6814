#include "hexaglide/workspace/clearances.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace hexaglide {

double segment_distance(const Vector3& p0, const Vector3& p1, const Vector3& q0, const Vector3& q1) {
  // The closest points p0 + s d1 and q0 + t d2, s and t clamped to [0, 1] (Ericson, Real-Time
  // Collision Detection, 2005, section 5.1.9).
  const Vector3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double tiny = 1e-300;
  double s = 0.0, t = 0.0;
  if (a <= tiny && e <= tiny) return r.norm();
  if (a <= tiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= tiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denominator = a * e - b * b;
      // Parallel segments (denominator 0): any s will do; take 0 and clamp t from it.
      s = denominator > 0.0 ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

namespace {

/// A lower bound on the distance between segments [p0, p1] and [q0, q1]: the distance between
/// their bounding boxes. Cheap: it spares the exact distance of the pairs that cannot be the
/// closest.
double box_distance(const Vector3& p0, const Vector3& p1, const Vector3& q0, const Vector3& q1) {
  const Vector3 gap = (p0.cwiseMin(p1) - q0.cwiseMax(q1)).cwiseMax(q0.cwiseMin(q1) - p0.cwiseMax(p1));
  return gap.cwiseMax(0.0).norm();
}

}  // namespace

Clearances clearances(const Robot& robot, const IkResult& ik) {
  std::array<Vector3, kLegs> slider, rail_bottom, rail_top;
  for (std::size_t i = 0; i < kLegs; ++i) {
    // Each rail as built: from P_i along a_i for h_g (docs/model.md "The machine as built").
    const Leg& leg = robot.leg(static_cast<int>(i));
    slider[i] = slider_point_W(robot, ik, static_cast<int>(i));
    rail_bottom[i] = leg.rail_point_W;
    rail_top[i] = leg.rail_point_W + robot.parameters().rail_length * leg.rail_direction_W;
  }
  Clearances c;
  c.bar_bar.distance = c.bar_rail.distance = std::numeric_limits<double>::infinity();
  // The closest pair of each kind; a pair whose boxes are no closer than the best so far is
  // passed over (ties keep the first pair, as the exact distance would).
  const auto consider = [](ClosestPair& best, std::size_t i, std::size_t j, const Vector3& p0, const Vector3& p1,
                           const Vector3& q0, const Vector3& q1) {
    if (box_distance(p0, p1, q0, q1) >= best.distance) return;
    const double d = segment_distance(p0, p1, q0, q1);
    if (d < best.distance) best = {d, static_cast<int>(i) + 1, static_cast<int>(j) + 1};
  };
  // Neighbours first (the rails stand in leg order round the base): the closest pairs are
  // found early, and the boxes pass over most of the others.
  for (std::size_t step : {1u, 5u, 2u, 4u, 3u}) {
    for (std::size_t i = 0; i < kLegs; ++i) {
      const std::size_t j = (i + step) % kLegs;
      if (i < j) consider(c.bar_bar, i, j, slider[i], ik.p_WB[i], slider[j], ik.p_WB[j]);
      consider(c.bar_rail, i, j, slider[i], ik.p_WB[i], rail_bottom[j], rail_top[j]);
    }
  }
  return c;
}

}  // namespace hexaglide
