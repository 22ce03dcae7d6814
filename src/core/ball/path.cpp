#include "hexaglide/ball_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hexaglide {

BallPath BallPath::point(const Vector2& p) {
  BallPath path;
  path.point_ = p;
  return path;
}

BallPath BallPath::circle(double radius, double period) {
  BallPath path;
  path.kind_ = Kind::circle;
  path.radius_ = radius;
  path.period_ = period;
  return path;
}

BallPath BallPath::figure_eight(double radius, double period) {
  BallPath path = circle(radius, period);
  path.kind_ = Kind::figure_eight;
  return path;
}

BallPath BallPath::sampled(std::span<const double> t, std::span<const Vector2> p) {
  BallPath path;
  path.kind_ = Kind::sampled;
  path.t_.assign(t.begin(), t.end());
  path.p_.assign(p.begin(), p.end());
  const std::size_t n = t.size();
  path.tangent_.assign(n, Vector2::Zero());
  // Catmull-Rom tangents (centred differences, one-sided at the ends); zero for one sample.
  for (std::size_t i = 0; i < n && n > 1; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? i : i + 1;
    path.tangent_[i] = (p[b] - p[a]) / (t[b] - t[a]);
  }
  return path;
}

BallReference BallPath::at(double t) const {
  BallReference r;
  switch (kind_) {
    case Kind::point:
      r.p = point_;
      return r;
    case Kind::circle:
    case Kind::figure_eight: {
      const double w = 2.0 * std::numbers::pi / period_;
      // Each coordinate is c sin(f t + phase): its k-th derivative is c f^k sin(f t + phase + k pi/2).
      const auto harmonic = [t](double c, double f, double phase, int order) {
        return c * std::pow(f, order) * std::sin(f * t + phase + order * std::numbers::pi / 2);
      };
      const bool eight = kind_ == Kind::figure_eight;
      const double cx = radius_, fx = w, px = eight ? 0.0 : std::numbers::pi / 2;
      const double cy = eight ? radius_ / 2 : radius_, fy = eight ? 2 * w : w;
      Vector2* out[5] = {&r.p, &r.v, &r.a, &r.jerk, &r.snap};
      for (int k = 0; k < 5; ++k) *out[k] = Vector2(harmonic(cx, fx, px, k), harmonic(cy, fy, 0.0, k));
      return r;
    }
    case Kind::sampled: {
      if (t <= t_.front() || t_.size() == 1) {
        r.p = p_.front();
        return r;
      }
      if (t >= t_.back()) {
        r.p = p_.back();
        return r;
      }
      const std::size_t j = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
      const double h = t_[j + 1] - t_[j], s = (t - t_[j]) / h;
      const Vector2 &p0 = p_[j], &p1 = p_[j + 1];
      const Vector2 m0 = tangent_[j] * h, m1 = tangent_[j + 1] * h;
      // Cubic Hermite in s: p0 h00 + m0 h10 + p1 h01 + m1 h11, differentiated in t = s h.
      const double s2 = s * s, s3 = s2 * s;
      r.p = (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * m1;
      r.v = ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * p1 + (3 * s2 - 2 * s) * m1) / h;
      r.a = ((12 * s - 6) * p0 + (6 * s - 4) * m0 + (-12 * s + 6) * p1 + (6 * s - 2) * m1) / (h * h);
      r.jerk = (12 * p0 + 6 * m0 - 12 * p1 + 6 * m1) / (h * h * h);
      return r;
    }
  }
  return r;
}

Vector2 BallPath::position(double t) const {
  if (kind_ == Kind::circle || kind_ == Kind::figure_eight) {
    const double phase = 2.0 * std::numbers::pi * t / period_;
    if (kind_ == Kind::circle) return radius_ * Vector2(std::cos(phase), std::sin(phase));
    return radius_ * Vector2(std::sin(phase), std::sin(2 * phase) / 2);
  }
  return at(t).p;
}

std::vector<Vector2> BallPath::outline(int n) const {
  switch (kind_) {
    case Kind::point: return {point_};
    case Kind::sampled: return p_;
    case Kind::circle:
    case Kind::figure_eight: {
      std::vector<Vector2> points;
      points.reserve(static_cast<std::size_t>(n) + 1);
      for (int i = 0; i <= n; ++i) points.push_back(position(period_ * i / n));
      return points;
    }
  }
  return {};
}

}  // namespace hexaglide
