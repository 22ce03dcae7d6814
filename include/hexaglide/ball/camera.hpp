#pragma once
/// The camera that sees the ball: a delay line with the camera's frame rate, latency and
/// noise. No allocation after construction.
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "hexaglide/model/types.hpp"

namespace hexaglide {

/// The camera above the platform: it measures the contact point in platform coordinates.
struct CameraOptions {
  double frame_rate = 60.0;     ///< frames per second
  double latency_frames = 2.0;  ///< from exposure to the controller, in frame periods (33 ms at 60 fps)
  double noise = 0.5;           ///< standard deviation of each coordinate, mm (Gaussian)
  std::uint64_t seed = 1;       ///< of the noise (fixed: runs are reproducible)
};

/// One camera measurement: where it saw the ball and at which control tick it was taken.
struct BallMeasurement {
  Vector2 p_PQ = Vector2::Zero();
  std::int64_t tick = 0;
};

/// The camera as a delay line: frame j is exposed at the first control tick at or after
/// j / frame_rate and delivered latency ticks later (latency = latency_frames / frame_rate,
/// rounded to ticks).
class BallCamera {
 public:
  /// Preconditions: frame_rate > 0, latency_frames >= 0, noise >= 0, tick_period > 0, and the
  /// frame period 1 / frame_rate and the latency at most the run's length (the buffers are
  /// sized by them, in ticks).
  BallCamera(const CameraOptions& options, double tick_period);
  /// Called once per tick k (0, 1, 2, ...) with the ball's true contact point: exposes a frame
  /// when one is due, and returns the measurement delivered at this tick, if any.
  std::optional<BallMeasurement> tick(std::int64_t k, const Vector2& p_true);
  /// The latency in ticks.
  std::int64_t latency_ticks() const { return latency_ticks_; }
  /// The longest interval between two exposures, in ticks.
  std::int64_t frame_ticks() const { return frame_ticks_; }

 private:
  CameraOptions options_;
  double tick_period_;
  std::int64_t latency_ticks_;
  std::int64_t frame_ticks_;
  std::int64_t next_frame_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  std::vector<BallMeasurement> in_flight_;  // ring buffer of exposed, undelivered frames
  std::size_t head_ = 0, count_ = 0;
};

}  // namespace hexaglide
