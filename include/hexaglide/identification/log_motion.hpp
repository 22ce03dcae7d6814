#pragma once
/// The platform's motion in a log of slider readings (docs/model.md "Identification"): the
/// readings low-passed by a zero-phase filter, the poses by forward kinematics sample by
/// sample, their twists and accelerations by differentiation.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"
#include "hexaglide/model/types.hpp"

namespace hexaglide {

/// The default cut-off of the readings' filter (Hz): ten times the highest harmonic of the
/// default excitation (excitation.hpp: 1 Hz), well below a 1 kHz log's Nyquist frequency.
inline constexpr double kDefaultReadingCutoff = 10.0;

/// x filtered forward and backward by a second-order Butterworth low-pass of cut-off
/// `cutoff` (Hz) at `rate` samples per second (zero phase; the magnitude squared, so -6 dB
/// at the cut-off), the ends padded by odd reflection so that a constant, a ramp and the start
/// and end values pass unchanged. Precondition: 0 < cutoff < rate / 2, x.size() >= 3.
std::vector<double> zero_phase_lowpass(std::span<const double> x, double cutoff, double rate);

/// A logged motion: each sample's time, pose, twist (v_WC mm/s, w_W rad/s) and acceleration
/// (a_WC mm/s^2, alpha_W rad/s^2).
struct LoggedMotion {
  std::vector<double> t;
  std::vector<Pose> q;
  std::vector<Vector6> twist, acceleration;
};

enum class LogMotionStatus {
  done,
  too_few_samples,  ///< fewer than 8 samples
  uneven_times,     ///< t not strictly increasing, or a step more than 1% off the mean
  bad_cutoff,       ///< the cut-off not inside (0, rate / 2)
  non_finite,       ///< a time or reading not finite
  no_pose,          ///< forward kinematics of a sample's (filtered) readings failed
};

struct LogMotionResult {
  LogMotionStatus status = LogMotionStatus::done;
  int sample = -1;      ///< the sample concerned (0-based), where there is one
  std::string message;  ///< what is wrong, for a status other than done
  LoggedMotion motion;
};

/// The motion of `robot` whose readings at times t are z (docs/model.md "Identification"):
/// each reading's column filtered by zero_phase_lowpass(cutoff), the poses by forward
/// kinematics from the previous sample's (the first from the reference pose), the twists and
/// accelerations by differentiate_trajectory.
LogMotionResult logged_motion(const Robot& robot, std::span<const double> t, std::span<const SliderHeights> z,
                              double cutoff = kDefaultReadingCutoff);

}  // namespace hexaglide
