// The camera as a delay line: camera.hpp.
#include "hexaglide/ball/camera.hpp"

#include <algorithm>
#include <cmath>

namespace hexaglide {

BallCamera::BallCamera(const CameraOptions& options, double tick_period)
    : options_(options), tick_period_(tick_period), rng_(options.seed) {
  latency_ticks_ = std::llround(options.latency_frames / options.frame_rate / tick_period);
  const double ticks_per_frame = 1.0 / (options.frame_rate * tick_period);
  frame_ticks_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(ticks_per_frame - 1e-9)));
  const std::int64_t shortest =
      std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(ticks_per_frame + 1e-9)));
  in_flight_.resize(static_cast<std::size_t>(latency_ticks_ / shortest + 2));
}

std::optional<BallMeasurement> BallCamera::tick(std::int64_t k, const Vector2& p_true) {
  // Frame j is exposed at the first tick at or after j / frame_rate.
  const double due = static_cast<double>(next_frame_) / (options_.frame_rate * tick_period_);
  if (static_cast<double>(k) >= due - 1e-9) {
    BallMeasurement m;
    m.p_PQ = p_true + options_.noise * Vector2(noise_(rng_), noise_(rng_));
    m.tick = k;
    in_flight_[(head_ + count_) % in_flight_.size()] = m;
    ++count_;
    // Frames faster than the ticks: the ones within a tick are one exposure.
    while (static_cast<double>(next_frame_) / (options_.frame_rate * tick_period_) <= static_cast<double>(k) + 1e-9)
      ++next_frame_;
  }
  if (count_ > 0 && in_flight_[head_].tick + latency_ticks_ <= k) {
    const BallMeasurement m = in_flight_[head_];
    head_ = (head_ + 1) % in_flight_.size();
    --count_;
    return m;
  }
  return std::nullopt;
}

}  // namespace hexaglide
