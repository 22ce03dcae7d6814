// The figures a balancer is judged by: figures.hpp.
#include "hexaglide/ball/figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hexaglide/dynamics/inverse_dynamics.hpp"

namespace hexaglide {
namespace {

/// Share of the step the settling band is.
constexpr double kSettlingBand = 0.02;
/// Share of the peak excursion after a kick the recovery band is (at least kMinimumRecoveryBand).
constexpr double kRecoveryShare = 0.05;
/// Lags searched for the path figure: +-this (s).
constexpr double kLagRange = 0.5;

double error_at(const BallSample& s) { return (s.ball.p_PQ - s.target).norm(); }

/// The time of the sample after the last one in [from, end) whose error exceeds `band` (from's
/// time when none does), or nothing when the one before `end` is itself outside.
std::optional<double> settled_after(const std::vector<BallSample>& samples, std::size_t from, std::size_t end,
                                    double band) {
  if (from >= end) return std::nullopt;
  std::optional<std::size_t> last_out;
  for (std::size_t k = from; k < end; ++k)
    if (error_at(samples[k]) > band) last_out = k;
  if (!last_out) return samples[from].t;
  if (*last_out + 1 >= end) return std::nullopt;
  return samples[*last_out + 1].t;
}

/// Mean squared distance between the ball and the path delayed by `lag`, over samples from
/// `from` taking every `stride`-th.
double lagged_mean_square(const std::vector<BallSample>& samples, std::size_t from, std::size_t stride,
                          const BallPath& path, double lag) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = from; k < samples.size(); k += stride, ++n)
    sum += (samples[k].ball.p_PQ - path.position(samples[k].t - lag)).squaredNorm();
  return n ? sum / static_cast<double>(n) : 0.0;
}

/// The lag (s) that minimises lagged_mean_square: a scan at 5 ms, then golden sections.
double best_lag(const std::vector<BallSample>& samples, std::size_t from, const BallPath& path) {
  double best = 0.0, best_value = std::numeric_limits<double>::infinity();
  for (double lag = -kLagRange; lag <= kLagRange + 1e-12; lag += 0.005) {
    const double v = lagged_mean_square(samples, from, 10, path, lag);
    if (v < best_value) {
      best_value = v;
      best = lag;
    }
  }
  // Golden sections down to 10 us, on every sample; each step reuses one of the two points.
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = best - 0.005, b = best + 0.005;
  double c = b - phi * (b - a), d = a + phi * (b - a);
  double fc = lagged_mean_square(samples, from, 1, path, c), fd = lagged_mean_square(samples, from, 1, path, d);
  while (b - a > 1e-5) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - phi * (b - a);
      fc = lagged_mean_square(samples, from, 1, path, c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + phi * (b - a);
      fd = lagged_mean_square(samples, from, 1, path, d);
    }
  }
  return (a + b) / 2.0;
}

}  // namespace

BallFigures ball_figures(const BallRun& run, const BallScenario& scenario) {
  BallFigures f;
  const std::vector<BallSample>& s = run.samples;
  if (s.empty()) return f;
  const double dt = scenario.controller.tick;
  const bool completed = run.stop == BallEvent::none;

  f.min_normal_force = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < s.size(); ++k) {
    f.peak_tilt = std::max(f.peak_tilt, s[k].tilt);
    f.min_normal_force = std::min(f.min_normal_force, s[k].contact.normal_force);
    f.max_friction_use = std::max(f.max_friction_use, s[k].contact.friction_use);
    f.worst_step_time = std::max(f.worst_step_time, s[k].step_time);
    if (k >= 1) f.peak_slider_speed = std::max(f.peak_slider_speed, (s[k].z - s[k - 1].z).cwiseAbs().maxCoeff() / dt);
    if (k >= 2)
      f.peak_slider_acceleration = std::max(f.peak_slider_acceleration,
                                            (s[k].z - 2.0 * s[k - 1].z + s[k - 2].z).cwiseAbs().maxCoeff() / (dt * dt));
  }
  if (!scenario.controlled) return f;
  for (const BallSample& sample : s) {
    if (const double e = error_at(sample); !f.peak_error_whole_run || e > *f.peak_error_whole_run) {
      f.peak_error_whole_run = e;
      f.peak_error_whole_run_time = sample.t;
    }
  }
  std::vector<double> times(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) times[k] = s[k].step_time;
  std::nth_element(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(times.size() / 2), times.end());
  f.median_step_time = times[times.size() / 2];

  // After a kick: the largest error, and when the ball is back within the band for good.
  std::size_t kick_index = s.size();
  if (scenario.kick) {
    for (std::size_t k = 0; k < s.size(); ++k)
      if (s[k].t >= scenario.kick->time - 1e-9) {
        kick_index = k;
        break;
      }
  }
  std::optional<double> kick_end;  // when the kick's disturbance is over (the end when never)
  if (kick_index < s.size()) {
    double peak = 0.0;
    for (std::size_t k = kick_index; k < s.size(); ++k) peak = std::max(peak, error_at(s[k]));
    f.peak_excursion = peak;
    f.recovery_band = std::max(kMinimumRecoveryBand, kRecoveryShare * peak);
    if (completed) {
      if (const auto back = settled_after(s, kick_index, s.size(), f.recovery_band)) {
        f.recovery_time = *back - s[kick_index].t;
        kick_end = *back;
      }
    }
  }

  if (scenario.target.kind() == BallPath::Kind::point) {
    const Vector2 target = scenario.target.at(0.0).p;
    f.step_size = (target - scenario.start_position).norm();
    std::size_t hold_from = 0;
    if (f.step_size > 1e-9) {
      // Overshoot: how far past the target, along the step, the ball went.
      const Vector2 direction = (target - scenario.start_position) / f.step_size;
      double past = 0.0;
      for (std::size_t k = 0; k < kick_index; ++k) past = std::max(past, (s[k].ball.p_PQ - target).dot(direction));
      f.overshoot = 100.0 * past / f.step_size;
      // The kick is not part of the step: settling is judged before it.
      if (completed || kick_index < s.size())
        f.settling_time = settled_after(s, 0, kick_index, kSettlingBand * f.step_size);
      if (!f.settling_time) return f;
      hold_from = static_cast<std::size_t>(std::llround(*f.settling_time / dt));
    }
    if (!completed) return f;
    double sum = 0.0, peak = 0.0;
    std::size_t n = 0;
    for (std::size_t k = hold_from; k < s.size(); ++k) {
      if (k >= kick_index && (!kick_end || s[k].t < *kick_end)) continue;
      const double e = error_at(s[k]);
      sum += e * e;
      peak = std::max(peak, e);
      ++n;
    }
    if (n > 0) {
      f.rms_error = std::sqrt(sum / static_cast<double>(n));
      f.peak_error = peak;
    }
  } else if (completed) {
    // On a path: the second half of the run, the kick's disturbance left out.
    const std::size_t from = s.size() / 2;
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t k = from; k < s.size(); ++k) {
      if (k >= kick_index && (!kick_end || s[k].t < *kick_end)) continue;
      sum += std::pow(error_at(s[k]), 2);
      ++n;
    }
    if (n > 0) f.path_rms_error = std::sqrt(sum / static_cast<double>(n));
    // A best fit at the edge of the searched lags is no fit: the ball is not following the path.
    const double lag = best_lag(s, from, scenario.target);
    if (std::abs(lag) < kLagRange - 0.01) f.path_lag = lag;
  }
  return f;
}

std::optional<PeakActuatorForce> peak_actuator_force(const Robot& robot, const BallRun& run) {
  const std::vector<BallSample>& s = run.samples;
  const std::size_t n = s.size();
  if (n < 3) return std::nullopt;
  std::vector<double> t(n);
  std::vector<Pose> q(n);
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = s[k].t;
    q[k] = s[k].pose;
  }
  std::vector<Vector6> twist(n), acceleration(n);
  std::vector<Matrix3> R(n);
  differentiate_trajectory(t, q, R, TrajectoryMotion{twist, acceleration});
  const double face = robot.parameters().platform.thickness;
  PeakActuatorForce peak;
  for (std::size_t k = 0; k < n; ++k) {
    // The plate pushes the ball with F at the contact point; the actuators must supply F there too.
    const BallContact& c = s[k].contact;
    const Vector3 F_W = R[k] * Vector3(c.tangential_force_P.x(), c.tangential_force_P.y(), c.normal_force);
    const Vector3 r_W = R[k] * Vector3(s[k].ball.p_PQ.x(), s[k].ball.p_PQ.y(), face);
    Vector6 ball;
    ball << F_W, r_W.cross(F_W);
    const std::optional<ActuatorLoads> loads = actuator_loads(robot, q[k], twist[k], acceleration[k], ball);
    if (!loads) return std::nullopt;
    const Vector6& tau = loads->forces;
    Eigen::Index leg = 0;
    const double largest = tau.cwiseAbs().maxCoeff(&leg);
    if (largest > peak.force) peak = PeakActuatorForce{largest, t[k], static_cast<int>(leg) + 1};
  }
  return peak;
}

}  // namespace hexaglide
