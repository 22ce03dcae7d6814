// The actuators' sizing figures over a motion: actuator_sizing.hpp.
#include "hexaglide/dynamics/actuator_sizing.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "hexaglide/dynamics/drive.hpp"

namespace hexaglide {
namespace {

/// The time integral of the squares of `value(k)` by trapezoids.
template <class Value>
Vector6 integral_of_squares(std::span<const double> t, Value&& value) {
  Vector6 integral = Vector6::Zero();
  Vector6 previous = value(0).cwiseAbs2();
  for (std::size_t k = 1; k < t.size(); ++k) {
    const Vector6 current = value(k).cwiseAbs2();
    integral += 0.5 * (t[k] - t[k - 1]) * (current + previous);
    previous = current;
  }
  return integral;
}

}  // namespace

std::array<ActuatorSizing, kLegs> actuator_sizing(const Robot& robot, std::span<const double> t,
                                                  std::span<const ActuatorLoads> loads) {
  std::array<ActuatorSizing, kLegs> s{};
  for (std::size_t k = 0; k < t.size(); ++k) {
    const Vector6& f = loads[k].forces;
    const Vector6 power = loads[k].power();
    for (int i = 0; i < kLegs; ++i) {
      if (std::abs(f[i]) > s[i].peak_force) {
        s[i].peak_force = std::abs(f[i]);
        s[i].peak_force_time = t[k];
        s[i].peak_force_sample = k;
      }
      s[i].peak_speed = std::max(s[i].peak_speed, std::abs(loads[k].slider_velocity[i]));
      s[i].peak_power = std::max(s[i].peak_power, std::abs(power[i]));
    }
  }
  const double duration = t.back() - t.front();
  const Vector6 force_squares = integral_of_squares(t, [&](std::size_t k) { return loads[k].forces; });
  for (int i = 0; i < kLegs; ++i) s[i].rms_force = std::sqrt(force_squares[i] / duration);
  const DriveParameters& drive = robot.parameters().drives;
  if (!drive.screw_lead) return s;
  std::vector<Vector6> torque(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    for (int i = 0; i < kLegs; ++i) {
      const MotorLoad m =
          motor_load(drive, loads[k].forces[i], loads[k].slider_velocity[i], loads[k].slider_acceleration[i]);
      torque[k][i] = m.torque;
      s[i].peak_torque = std::max(s[i].peak_torque, std::abs(m.torque));
      s[i].peak_rpm = std::max(s[i].peak_rpm, std::abs(m.speed));
    }
  }
  const Vector6 torque_squares = integral_of_squares(t, [&](std::size_t k) { return torque[k]; });
  for (int i = 0; i < kLegs; ++i) s[i].rms_torque = std::sqrt(torque_squares[i] / duration);
  return s;
}

}  // namespace hexaglide
