// The actuators' sizing figures (actuator_sizing.hpp) on loads whose figures are known in
// closed form, at uneven times.
#include "hexaglide/dynamics/actuator_sizing.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace hexaglide {
namespace {

TEST(ActuatorSizing, FiguresOfForcesOfConstantMagnitudeAtUnevenTimes) {
  const Robot robot;
  const std::vector<double> t{0.0, 0.1, 0.25, 0.3, 0.7, 1.0};
  std::vector<ActuatorLoads> loads(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    for (int i = 0; i < kLegs; ++i) {
      loads[k].forces[i] = sign * 10.0 * (i + 1);         // |tau_i| = 10 (i + 1) N throughout
      loads[k].slider_velocity[i] = 100.0 * t[k] * sign;  // mm/s, largest at the end
      loads[k].slider_acceleration[i] = 0.0;
    }
  }
  const auto s = actuator_sizing(robot, t, loads);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_EQ(s[i].peak_force, 10.0 * (i + 1));
    EXPECT_EQ(s[i].peak_force_sample, 0u);  // the first of equal peaks
    EXPECT_NEAR(s[i].rms_force, 10.0 * (i + 1), 1e-12);
    EXPECT_DOUBLE_EQ(s[i].peak_speed, 100.0);
    EXPECT_DOUBLE_EQ(s[i].peak_power, 10.0 * (i + 1) * 100.0 * 1e-3);  // N mm/s -> W
    EXPECT_EQ(s[i].peak_torque, 0.0);                                  // no drive
  }
}

TEST(ActuatorSizing, MotorTorqueOfAScrewIsForceTimesLeadOverTwoPi) {
  RobotParameters p;
  p.drives.screw_lead = 10.0;  // mm per revolution, ideal, no rotor
  const Robot robot(p);
  const std::vector<double> t{0.0, 0.5, 2.0};
  std::vector<ActuatorLoads> loads(t.size());
  for (auto& l : loads) {
    l.forces = Vector6::Constant(200.0);
    l.slider_velocity = Vector6::Constant(50.0);
    l.slider_acceleration = Vector6::Zero();
  }
  const auto s = actuator_sizing(robot, t, loads);
  const double torque = 200.0 * 10e-3 / (2 * std::numbers::pi);  // N m
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_NEAR(s[i].peak_torque, torque, 1e-12);
    EXPECT_NEAR(s[i].rms_torque, torque, 1e-12);
    EXPECT_NEAR(s[i].peak_rpm, 50.0 / 10.0 * 60.0, 1e-9);
  }
}

}  // namespace
}  // namespace hexaglide
