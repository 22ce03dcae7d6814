#pragma once
/// Where the ball should be: a point or a path over the platform's face, with the derivatives
/// the controller's feed-forward needs (platform coordinates, mm, s).
#include <cstdint>
#include <span>
#include <vector>

#include "hexaglide/model/types.hpp"

namespace hexaglide {

/// The target at one instant: position and its first four time derivatives (mm/s^k).
struct BallReference {
  Vector2 p = Vector2::Zero();
  Vector2 v = Vector2::Zero();
  Vector2 a = Vector2::Zero();
  Vector2 jerk = Vector2::Zero();
  Vector2 snap = Vector2::Zero();
};

/// A target for the ball: a fixed point, a circle or a figure eight about the face's centre,
/// or a path sampled at times (`t,x,y`). Immutable once made.
class BallPath {
 public:
  enum class Kind : std::uint8_t { point, circle, figure_eight, sampled };

  /// The point p (platform coordinates, mm); the default is the face's centre.
  BallPath() = default;
  static BallPath point(const Vector2& p);
  /// (radius cos(w t), radius sin(w t)), w = 2 pi / period: counter-clockwise from (radius, 0).
  /// Preconditions: radius >= 0, period > 0.
  static BallPath circle(double radius, double period);
  /// The lemniscate of Gerono (radius sin(w t), radius sin(2 w t) / 2): from the centre along
  /// the diagonal, one lobe on either side of the y axis, 2 radius wide and radius tall.
  static BallPath figure_eight(double radius, double period);
  /// Through the points p[i] at times t[i], by a natural cubic spline (continuous velocity and
  /// acceleration, so that the tilt feed-forward is continuous); before t[0] and after the
  /// last time it rests at the end points.
  /// Preconditions: t.size() == p.size() >= 1 and t strictly increasing.
  static BallPath sampled(std::span<const double> t, std::span<const Vector2> p);

  Kind kind() const { return kind_; }
  /// The reference at time t (s). No allocation.
  BallReference at(double t) const;
  /// Its position only (what at(t).p is, cheaper).
  Vector2 position(double t) const;
  /// The period of a circle or figure eight (s); 0 for a point or a sampled path.
  double period() const { return period_; }
  /// Points along the whole path, for checks and pictures: the point itself, n points of one
  /// period, or the samples.
  std::vector<Vector2> outline(int n = 400) const;
  /// The times (s) at which the path's component along one of `normals` can be extreme, so
  /// that a convex region whose edges have these normals holds the whole path exactly when it
  /// holds position(t) at these times. A sampled path: its sample times and, between two of
  /// them, where the spline's velocity is perpendicular to a normal (the spline can overshoot
  /// its samples); a circle or a figure eight: n + 1 times over one period (as outline(n));
  /// a point: 0.
  std::vector<double> extreme_times(std::span<const Vector2> normals, int n = 720) const;

 private:
  Kind kind_ = Kind::point;
  Vector2 point_ = Vector2::Zero();
  double radius_ = 0.0;
  double period_ = 0.0;
  std::vector<double> t_;
  std::vector<Vector2> p_;
  std::vector<Vector2> second_;  // the spline's second derivatives at the samples
};

}  // namespace hexaglide
