#pragma once
/// What sizing the actuators need over a motion (`id`'s figures, docs/interface.md "id"): from
/// the loads of inverse_dynamics.hpp's actuator_loads at each sample.
#include <array>
#include <cstddef>
#include <span>

#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide {

/// What sizing one actuator needs, over the whole motion.
struct ActuatorSizing {
  double peak_force = 0.0, peak_force_time = 0.0;  ///< max |tau_i| (N) and when (s)
  std::size_t peak_force_sample = 0;               ///< the sample of that peak
  double rms_force = 0.0;                          ///< sqrt of the time average of tau_i^2 (N)
  double peak_speed = 0.0;                         ///< max |lambda_dot_i| (mm/s)
  double peak_power = 0.0;                         ///< max |tau_i lambda_dot_i| (W)
  /// With a drive (docs/model.md "Motors"): the motor's max |torque| (N m), its RMS, max |speed|
  /// (rpm); 0 without a screw lead.
  double peak_torque = 0.0, rms_torque = 0.0, peak_rpm = 0.0;
};

/// The sizing figures of each actuator for `loads[k]` at times `t[k]`. RMS values are time
/// averages, the squares integrated by trapezoids, so that uneven spacing counts right.
/// Preconditions: t.size() == loads.size() >= 2, t strictly increasing.
std::array<ActuatorSizing, kLegs> actuator_sizing(const Robot& robot, std::span<const double> t,
                                                  std::span<const ActuatorLoads> loads);

}  // namespace hexaglide
