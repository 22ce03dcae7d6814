#include "hexaglide/ball/path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "numerics/natural_spline.hpp"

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
  path.second_ = detail::natural_spline_second_derivatives<Vector2>(path.t_, path.p_);
  return path;
}

BallReference BallPath::at(double t) const {
  BallReference r;
  switch (kind_) {
    case Kind::point: r.p = point_; return r;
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
      detail::natural_spline_at<Vector2>(t_, p_, second_, t, r.p, r.v, r.a, r.jerk);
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

std::vector<double> BallPath::extreme_times(std::span<const Vector2> normals, int n) const {
  switch (kind_) {
    case Kind::point: return {0.0};
    case Kind::circle:
    case Kind::figure_eight: {
      std::vector<double> times;
      times.reserve(static_cast<std::size_t>(n) + 1);
      for (int i = 0; i <= n; ++i) times.push_back(period_ * i / n);
      return times;
    }
    case Kind::sampled: break;
  }
  std::vector<double> times = t_;
  for (std::size_t i = 0; i + 1 < t_.size(); ++i) {
    // On a segment the spline is a cubic, so its velocity is quadratic: about the midpoint,
    // v(tm + s) = v + a s + j s^2 / 2 exactly.
    const double h = t_[i + 1] - t_[i], tm = t_[i] + h / 2;
    Vector2 p, v, a, j;
    detail::natural_spline_at<Vector2>(t_, p_, second_, tm, p, v, a, j);
    for (const Vector2& normal : normals) {
      const double c0 = normal.dot(v), c1 = normal.dot(a), c2 = normal.dot(j) / 2;
      std::array<double, 2> roots{};
      int count = 0;
      if (c2 == 0.0) {
        if (c1 != 0.0) roots[count++] = -c0 / c1;
      } else if (const double disc = c1 * c1 - 4 * c2 * c0; disc >= 0.0) {
        // The root of larger magnitude first, the other from their product (no cancellation).
        const double q = -(c1 + std::copysign(std::sqrt(disc), c1)) / 2;
        roots[count++] = q / c2;
        if (q != 0.0) roots[count++] = c0 / q;
      }
      for (int k = 0; k < count; ++k)
        if (std::abs(roots[k]) < h / 2) times.push_back(tm + roots[k]);
    }
  }
  return times;
}

}  // namespace hexaglide
