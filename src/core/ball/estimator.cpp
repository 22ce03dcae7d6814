#include "hexaglide/ball/estimator.hpp"

#include <algorithm>
#include <cmath>

namespace hexaglide {
namespace {

/// The filter's belief about what it has not seen yet, at its first measurement: the velocity
/// within about 300 mm/s, the unknown acceleration within 300 mm/s^2 (a plate 2.5 deg off level).
constexpr double kInitialVelocitySigma = 300.0;
constexpr double kInitialBiasSigma = 300.0;
/// A camera without noise still gets a measurement variance (mm^2), so that the filter's gain
/// stays below 1.
constexpr double kMinimumMeasurementVariance = 1e-4;

}  // namespace

BallEstimator::BallEstimator(const BallModel& model, const EstimatorOptions& options, double measurement_noise,
                             double tick_period, std::int64_t history_ticks)
    : dt_(tick_period) {
  const double k = model.inertia_ratio(), r = model.radius();
  b_ = -model.gravity_W().z() / (1.0 + k);  // B10
  l_ = (model.face_height() + r + k * r) / (1.0 + k);
  r_ = std::max(measurement_noise * measurement_noise, kMinimumMeasurementVariance);
  const double t = dt_, t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
  Phi_ << 1, t, t2 / 2, 0, 1, t, 0, 0, 1;
  // White acceleration noise on v_dot and a random walk of the bias, integrated over one tick.
  const double qa = options.acceleration_noise, qb = options.bias_noise;
  // clang-format off
  Q_ << qa * t3 / 3 + qb * t5 / 20, qa * t2 / 2 + qb * t4 / 8, qb * t3 / 6,
      qa * t2 / 2 + qb * t4 / 8, qa * t + qb * t3 / 3, qb * t2 / 2,
      qb * t3 / 6, qb * t2 / 2, qb * t;
  // clang-format on
  inputs_.assign(static_cast<std::size_t>(std::max<std::int64_t>(history_ticks, 1) + 1), Matrix3x2::Zero());
  reset();
}

void BallEstimator::reset() {
  tick_ = 0;
  measured_tick_ = 0;
  x_measured_.setZero();
  P_measured_.setZero();
  now_ = BallEstimate{};
}

BallEstimator::Matrix3x2 BallEstimator::input_of(const TiltMotion& tilt) const {
  // B10 over one tick with theta(s) = angle + rate s + acceleration s^2 / 2:
  // dv = b (angle dt + rate dt^2/2 + acc dt^3/6) - l acc dt, and p gains its integral.
  const double t = dt_, t2 = t * t, t3 = t2 * t, t4 = t3 * t;
  Matrix3x2 u;
  u.row(0) =
      (b_ * (tilt.angle * t2 / 2 + tilt.rate * t3 / 6 + tilt.acceleration * t4 / 24) - l_ * tilt.acceleration * t2 / 2)
          .transpose();
  u.row(1) = (b_ * (tilt.angle * t + tilt.rate * t2 / 2 + tilt.acceleration * t3 / 6) - l_ * tilt.acceleration * t)
                 .transpose();
  u.row(2).setZero();
  return u;
}

void BallEstimator::advance(Matrix3x2& x, std::int64_t j) const {
  x = Phi_ * x + inputs_[static_cast<std::size_t>(j) % inputs_.size()];
}

void BallEstimator::correct(std::int64_t k, const std::optional<BallMeasurement>& measurement) {
  tick_ = k;
  if (!measurement) return;
  const BallMeasurement& m = *measurement;
  if (!now_.valid) {
    x_measured_.setZero();
    x_measured_.row(0) = m.p_PQ.transpose();
    P_measured_ =
        Vector3(r_, kInitialVelocitySigma * kInitialVelocitySigma, kInitialBiasSigma * kInitialBiasSigma).asDiagonal();
  } else {
    for (std::int64_t j = measured_tick_; j < m.tick; ++j) {
      advance(x_measured_, j);
      P_measured_ = Phi_ * P_measured_ * Phi_.transpose() + Q_;
    }
    // The same scalar update for both axes: they share the model and the noise.
    const Vector3 gain = P_measured_.col(0) / (P_measured_(0, 0) + r_);
    const Eigen::RowVector2d innovation = m.p_PQ.transpose() - x_measured_.row(0);
    x_measured_ += gain * innovation;
    P_measured_ -= gain * P_measured_.row(0);
    P_measured_ = 0.5 * (P_measured_ + P_measured_.transpose()).eval();
  }
  measured_tick_ = m.tick;
  // Latency: predict from the exposure to now with the tilts applied meanwhile.
  Matrix3x2 x = x_measured_;
  for (std::int64_t j = m.tick; j < k; ++j) advance(x, j);
  now_.p = x.row(0).transpose();
  now_.v = x.row(1).transpose();
  now_.bias = x.row(2).transpose();
  now_.valid = true;
}

void BallEstimator::predict(const TiltMotion& tilt) {
  inputs_[static_cast<std::size_t>(tick_) % inputs_.size()] = input_of(tilt);
  if (now_.valid) {
    Matrix3x2 x;
    x.row(0) = now_.p.transpose();
    x.row(1) = now_.v.transpose();
    x.row(2) = now_.bias.transpose();
    advance(x, tick_);
    now_.p = x.row(0).transpose();
    now_.v = x.row(1).transpose();
    now_.bias = x.row(2).transpose();
  }
  ++tick_;
}

}  // namespace hexaglide
