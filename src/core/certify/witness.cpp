#include "certify/witness.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "certify/examine_detail.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide::detail {

namespace {

Vector3 gibbs_of(const Point& p) { return Vector3(p[2], p[3], p[4]); }

/// Rounds of the polish (each a shrink along the axis and a random walk); more gain little.
constexpr int kPolishRounds = 4;

}  // namespace

int rigorous_sign_at(const BoxModel& m, const Point& p) {
  const RoundingUpward guard;
  return sign_at(m, p);
}

std::optional<Pose> workspace_pose_at(const BoxModel& m, const Point& p) {
  HeightRange h{};
  {
    const RoundingUpward guard;
    const Rotation<Interval> R = rotation_from_gibbs(point(p[2]), point(p[3]), point(p[4]));
    h = height_range(m, R, evaluate_legs(m, point(p[0]), point(p[1]), R, false));
  }
  if (!(h.lower <= h.upper)) return std::nullopt;
  const Pose q = pose_from_gibbs(p[0], p[1], 0.5 * (h.lower + h.upper), gibbs_of(p));
  PoseCheckOptions options;
  options.min_bar_angle = m.min_bar_angle;
  if (!check_pose(*m.robot, q, options).inside()) return std::nullopt;
  return q;
}

std::optional<CertifyWitness> confirm_witness(const BoxModel& m, const Point& p, int sign) {
  const std::optional<Pose> q = workspace_pose_at(m, p);
  if (!q) return std::nullopt;
  // The Gibbs vector of the pose as it is written (its roll-pitch-yaw angles), and a box
  // around both that covers the rounding of R from those angles and back (an error of a few
  // ulps in R moves g by about (1 + |g|^2) times as much).
  const Vector3 g = gibbs_of(p);
  const Vector3 g_written = gibbs_from_rotation(platform_rotation(*q));
  const double delta = 1e-12 * (1.0 + g.squaredNorm());
  PoseBox box;
  box.x = {p[0], p[0]};
  box.y = {p[1], p[1]};
  for (int k = 0; k < 3; ++k) box.g[k] = {std::min(g[k], g_written[k]) - delta, std::max(g[k], g_written[k]) + delta};
  CertifyWitness w;
  {
    const RoundingUpward guard;
    const BoxIntervals b = intervals_of(box);
    if (!((square(b.g1) + square(b.g2) + square(b.g3)).upper() <= m.gibbs_inner2)) return std::nullopt;
    const Examination e = examine_box(m, box, true);
    if (e.finding != Finding::sign_known || e.sign != sign) return std::nullopt;
    const Interval det = scaled_determinant_enclosure(m, box) / m.bar_length_product;
    if (certain_sign(det) != sign) return std::nullopt;
    w.det_phi_q = {det.lower(), det.upper()};
  }
  w.pose = *q;
  w.gibbs = g;
  w.angle = rotation_angle_of_gibbs(g);
  const std::optional<JacobianAnalysis> a = analyse_jacobian(*m.robot, *q);
  w.scaled_det_phi_q = a ? a->scaled_det_phi_q : 0.0;
  return w;
}

CertifyWitness polish_witness(const BoxModel& m, const CertifyRegion& region, const CertifyWitness& start, int sign,
                              std::uint64_t seed, int iterations) {
  CertifyWitness best = start;
  const auto point_of = [](const CertifyWitness& w) {
    return Point{w.pose[0], w.pose[1], w.gibbs[0], w.gibbs[1], w.gibbs[2]};
  };
  // Try (p, accept it when it is a witness of a smaller angle).
  const auto try_point = [&](const Point& p) {
    if (rotation_angle_of_gibbs(gibbs_of(p)) >= best.angle) return false;
    if (!region.x.contains(p[0]) || !region.y.contains(p[1])) return false;
    if (rigorous_sign_at(m, p) != sign || !workspace_pose_at(m, p)) return false;  // cheap tests first
    if (std::optional<CertifyWitness> w = confirm_witness(m, p, sign)) {
      best = *w;
      return true;
    }
    return false;
  };
  // Shrink the rotation along its own axis (bisection on the scale of g), then walk at
  // random in all five coordinates, shrinking g a little with every step; several rounds.
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  for (int round = 0; round < kPolishRounds; ++round) {
    double lo = 0.0, hi = 1.0;
    const Point p0 = point_of(best);
    for (int k = 0; k < 30 && hi - lo > 1e-9; ++k) {
      const double s = 0.5 * (lo + hi);
      if (try_point({p0[0], p0[1], p0[2] * s, p0[3] * s, p0[4] * s}))
        hi = s;
      else
        lo = s;
    }
    double step = 1.0;
    for (int it = 0; it < iterations && step > 1e-6; ++it) {
      Point p = point_of(best);
      p[0] += 10.0 * step * normal(rng);
      p[1] += 10.0 * step * normal(rng);
      const double shrink = 1.0 - 0.02 * step * std::abs(normal(rng));
      for (int k = 2; k < 5; ++k) p[k] = (p[k] + 0.01 * step * normal(rng)) * shrink;
      step = try_point(p) ? std::min(4.0, step * 1.5) : step * 0.98;
    }
  }
  return best;
}

std::vector<CertifyWitness> sample_for_witnesses(const BoxModel& m, const CertifyRegion& region, int sign, int samples,
                                                 std::uint64_t seed, std::size_t wanted, int& tried) {
  std::vector<CertifyWitness> found;
  tried = 0;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal;
  const double t = std::sqrt(m.gibbs_inner2);
  for (int s = 0; s < samples && found.size() < wanted; ++s) {
    ++tried;
    Vector3 u(normal(rng), normal(rng), normal(rng));
    if (!(u.norm() > 0.0)) continue;
    u.normalize();
    // Uniform in the ball for even s, in the shell 0.8 t..t for odd s.
    const double radius = (s % 2 == 0) ? t * std::cbrt(unit(rng)) : t * (0.8 + 0.2 * unit(rng));
    const Vector3 g = radius * u;
    const Point p{region.x.lower + region.x.width() * unit(rng), region.y.lower + region.y.width() * unit(rng), g.x(),
                  g.y(), g.z()};
    if (!workspace_pose_at(m, p) || rigorous_sign_at(m, p) != sign) continue;
    if (std::optional<CertifyWitness> w = confirm_witness(m, p, sign)) found.push_back(*w);
  }
  return found;
}

}  // namespace hexaglide::detail
