#include "hexaglide/identification/log_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "model/message_text.hpp"

namespace hexaglide {
namespace {

using detail::short_text;

/// The second-order Butterworth low-pass by the bilinear transform with prewarping.
struct Biquad {
  double b0, b1, b2, a1, a2;
};

Biquad butterworth(double cutoff, double rate) {
  const double k = std::tan(std::numbers::pi * cutoff / rate);
  const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k * k);
  const double b0 = k * k * norm;
  return {b0, 2.0 * b0, b0, 2.0 * (k * k - 1.0) * norm, (1.0 - std::numbers::sqrt2 * k + k * k) * norm};
}

/// Runs the filter over x in place, its state starting at rest on x[0] (the steady state of a
/// constant: the gain at 0 Hz is 1).
void run(const Biquad& f, std::vector<double>& x) {
  double x1 = x.front(), x2 = x.front(), y1 = x.front(), y2 = x.front();
  for (double& v : x) {
    const double y = f.b0 * v + f.b1 * x1 + f.b2 * x2 - f.a1 * y1 - f.a2 * y2;
    x2 = x1;
    x1 = v;
    y2 = y1;
    y1 = y;
    v = y;
  }
}

}  // namespace

std::vector<double> zero_phase_lowpass(std::span<const double> x, double cutoff, double rate) {
  const std::size_t n = x.size();
  // Odd reflection about each end, long enough for the filter's transient (it decays as
  // exp(-2 pi cutoff t / sqrt 2): to 1e-11 in six rate / cutoff samples) to die out before the
  // data: a ramp then passes unchanged.
  const std::size_t pad = std::min(n - 1, static_cast<std::size_t>(std::ceil(6.0 * rate / cutoff)));
  std::vector<double> y(n + 2 * pad);
  for (std::size_t k = 0; k < pad; ++k) {
    y[k] = 2.0 * x.front() - x[pad - k];
    y[pad + n + k] = 2.0 * x.back() - x[n - 2 - k];
  }
  std::copy(x.begin(), x.end(), y.begin() + static_cast<std::ptrdiff_t>(pad));
  const Biquad f = butterworth(cutoff, rate);
  run(f, y);
  std::reverse(y.begin(), y.end());
  run(f, y);
  std::reverse(y.begin(), y.end());
  return {y.begin() + static_cast<std::ptrdiff_t>(pad), y.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

LogMotionResult logged_motion(const Robot& robot, std::span<const double> t, std::span<const SliderHeights> z,
                              double cutoff) {
  LogMotionResult out;
  const auto fail = [&out](LogMotionStatus status, int sample, std::string message) {
    out.status = status;
    out.sample = sample;
    out.message = std::move(message);
    out.motion = {};
    return out;
  };
  const int n = static_cast<int>(t.size());
  if (n < 8 || z.size() != t.size())
    return fail(LogMotionStatus::too_few_samples, -1,
                std::to_string(n) + " samples: a motion needs at least 8 to be differentiated");
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(t[k]) || !z[k].allFinite()) return fail(LogMotionStatus::non_finite, k, "a value is not finite");
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < kLegs; ++i)
      if (!robot.leg(i).on_rail(z[k][i]))
        return fail(LogMotionStatus::no_pose, k,
                    "the reading z" + std::to_string(i + 1) + " = " + short_text(z[k][i]) + " mm puts slider " +
                        std::to_string(i + 1) + " off its rail (readings " + short_text(robot.leg(i).lowest_reading) +
                        " to " + short_text(robot.leg(i).highest_reading) + " mm)");
  for (int k = 1; k < n; ++k)
    if (!(t[k] > t[k - 1]))
      return fail(LogMotionStatus::uneven_times, k, "the time does not increase from the sample before");
  // Evenly spaced to 1% (docs/interface.md "Identification logs"): the filter is designed for
  // one rate.
  const double h = (t[n - 1] - t[0]) / (n - 1);
  for (int k = 1; k < n; ++k)
    if (std::abs(t[k] - t[k - 1] - h) > 0.01 * h)
      return fail(LogMotionStatus::uneven_times, k,
                  "the time step " + short_text(t[k] - t[k - 1]) + " s is more than 1% off the log's mean step " +
                      short_text(h) + " s");
  const double rate = 1.0 / h;
  if (!(cutoff > 0.0 && cutoff < rate / 2.0))
    return fail(
        LogMotionStatus::bad_cutoff, -1,
        "the filter's cut-off must be above 0 and below half the log's rate (" + short_text(rate / 2.0) + " Hz)");
  std::vector<SliderHeights> filtered(z.size());
  std::vector<double> column(z.size());
  for (int i = 0; i < kLegs; ++i) {
    for (int k = 0; k < n; ++k) column[k] = z[k][i];
    const std::vector<double> smooth = zero_phase_lowpass(column, cutoff, rate);
    for (int k = 0; k < n; ++k) filtered[k][i] = smooth[k];
  }
  LoggedMotion& m = out.motion;
  m.t.assign(t.begin(), t.end());
  m.q.resize(z.size());
  // Each pose from the one before (as fk --actuators-file follows a log), the first from the
  // reference pose.
  FkOptions options;
  FkResult fk;
  fk.errors.reserve(static_cast<std::size_t>(options.max_iterations) + 1);
  for (int k = 0; k < n; ++k) {
    solve_forward_kinematics(robot, filtered[k], options, fk);
    if (!fk.converged())
      return fail(LogMotionStatus::no_pose, k,
                  "forward kinematics of the readings " + std::string(describe(fk.status)));
    m.q[k] = fk.pose;
    options.initial_pose = fk.pose;
  }
  m.twist.resize(z.size());
  m.acceleration.resize(z.size());
  std::vector<Matrix3> rotations(z.size());
  differentiate_trajectory(m.t, m.q, rotations, {m.twist, m.acceleration});
  return out;
}

}  // namespace hexaglide
