#pragma once
/// The figures a balancer is judged by, measured on a simulated run: settling, overshoot,
/// hold and path errors, recovery after a kick, the peaks of the tilt and the sliders.
#include <optional>

#include "hexaglide/ball/simulation.hpp"

namespace hexaglide {

/// The figures of a run (docs/interface.md "JSON keys", ball). Empty optionals
/// are not applicable or not reached (JSON null).
struct BallFigures {
  std::optional<double> settling_time;  ///< s: last time the error left 2% of the step
  std::optional<double> overshoot;      ///< % of the step, past the target along the step
  std::optional<double> rms_error;      ///< mm, holding a point (after settling, kick excluded)
  std::optional<double> peak_error;     ///< mm, the same
  /// mm, the largest ball-target distance of the whole run (from the first sample, kick and
  /// hand-over included), and when it was
  std::optional<double> peak_error_whole_run;
  double peak_error_whole_run_time = 0.0;  ///< s
  std::optional<double> path_rms_error;    ///< mm, on a path (second half of the run)
  /// s, the time shift (within +-0.5 s) that best matches ball and path; none when the best
  /// is at the edge of that range (the ball is not following the path)
  std::optional<double> path_lag;
  std::optional<double> recovery_time;    ///< s, from the kick until back within the band
  std::optional<double> peak_excursion;   ///< mm, largest error after the kick
  double peak_tilt = 0.0;                 ///< rad
  double peak_slider_speed = 0.0;         ///< mm/s
  double peak_slider_acceleration = 0.0;  ///< mm/s^2
  double min_normal_force = 0.0;          ///< N
  double max_friction_use = 0.0;          ///< |F_t| / (mu N)
  double worst_step_time = 0.0;           ///< s
  double median_step_time = 0.0;          ///< s
  double step_size = 0.0;                 ///< mm, |target(0) - start| for a point target
  double recovery_band = 0.0;             ///< mm, the band recovery_time is measured against
};

/// The largest actuator force a run asks, and where.
struct PeakActuatorForce {
  double force = 0.0;  ///< max |tau_i| (N)
  double t = 0.0;      ///< s
  int leg = 1;         ///< 1..6
};

/// The largest |tau_i| over a run: the platform's motion (its poses differentiated at the tick,
/// differentiate_trajectory) through the robot's whole dynamics (actuator_loads: leg masses and
/// friction as the robot file gives them), plus the ball's push on the plate: the contact force
/// on the ball, reversed, at the contact point, the ball's weight and inertia both in it.
/// Nothing for a run of fewer than 3 samples or one where the forces are undefined.
std::optional<PeakActuatorForce> peak_actuator_force(const Robot& robot, const BallRun& run);

/// The band (mm) within which the ball counts as back after a kick: 5% of the peak excursion,
/// at least this.
inline constexpr double kMinimumRecoveryBand = 1.0;

/// The figures of `run`. Step figures need a point target away from the start (2% of that
/// distance); hold figures a point target; path figures a circle, figure eight or sampled
/// path; kick figures a kick inside the run.
BallFigures ball_figures(const BallRun& run, const BallScenario& scenario);

}  // namespace hexaglide
