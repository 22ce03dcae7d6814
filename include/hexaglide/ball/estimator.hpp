#pragma once
/// How the controller sees the ball: a camera model (frame rate, latency, noise) and a Kalman
/// filter that estimates position, velocity and an unknown constant acceleration (a plate that
/// is not quite level) and compensates the latency by predicting over it with the known tilt
/// history. No allocation after construction.
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "hexaglide/ball/ball.hpp"
#include "hexaglide/ball/camera.hpp"

namespace hexaglide {

/// The tilt's motion over one control tick, per axis (x: the angle ry, y: -rx, docs/ball_model.md
/// B10): the angle and rate at the tick's start and the constant angular acceleration during it.
struct TiltMotion {
  Vector2 angle = Vector2::Zero();         ///< rad
  Vector2 rate = Vector2::Zero();          ///< rad/s
  Vector2 acceleration = Vector2::Zero();  ///< rad/s^2
};

/// The filter's tuning.
struct EstimatorOptions {
  /// Spectral density of the ball's unmodelled acceleration (mm^2/s^3): how far the filter
  /// trusts the linear model B10 between frames.
  double acceleration_noise = 50.0;
  /// Spectral density of the drift of the constant-acceleration term (mm^2/s^5): how fast a
  /// level error is learnt.
  double bias_noise = 1.0e3;
};

/// What the filter believes at the current tick, platform coordinates.
struct BallEstimate {
  Vector2 p = Vector2::Zero();     ///< contact point, mm
  Vector2 v = Vector2::Zero();     ///< its velocity, mm/s
  Vector2 bias = Vector2::Zero();  ///< unmodelled constant acceleration, mm/s^2
  bool valid = false;              ///< false until the first measurement arrived
};

/// A Kalman filter per axis on p_ddot = b theta - l theta_ddot + bias (B10), with states
/// (p, v, bias). A measurement taken at tick k_m and delivered at tick k updates the estimate
/// at k_m, which is then predicted forward to k with the tilt motions of ticks k_m .. k-1.
class BallEstimator {
 public:
  /// `history_ticks`: how far back a measurement may be (at least latency + one frame).
  BallEstimator(const BallModel& model, const EstimatorOptions& options, double measurement_noise, double tick_period,
                std::int64_t history_ticks);
  /// Forgets everything: the estimate is invalid until the next measurement.
  void reset();
  /// At tick k: takes the measurement delivered now (if any). Afterwards estimate() is for tick k.
  void correct(std::int64_t k, const std::optional<BallMeasurement>& measurement);
  /// The tilt applied over tick k: remembered, and the estimate moves on to tick k + 1.
  void predict(const TiltMotion& tilt);
  const BallEstimate& estimate() const { return now_; }

 private:
  using Matrix3x2 = Eigen::Matrix<double, 3, 2>;
  /// Moves a (p, v, bias) state over tick j with its tilt input.
  void advance(Matrix3x2& x, std::int64_t j) const;
  Matrix3x2 input_of(const TiltMotion& tilt) const;

  double b_, l_, dt_, r_;
  Matrix3 Phi_, Q_;                 // one tick of the (p, v, bias) chain and its process noise
  std::vector<Matrix3x2> inputs_;   // ring buffer: the tilt's effect on (p, v) per tick
  std::int64_t tick_ = 0;           // the tick estimate() is for
  std::int64_t measured_tick_ = 0;  // the tick of the last measurement
  Matrix3x2 x_measured_;            // the estimate at measured_tick_ (columns: x, y)
  Matrix3 P_measured_;              // its covariance (the same for both axes)
  BallEstimate now_;
};

}  // namespace hexaglide
