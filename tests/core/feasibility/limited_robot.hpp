#pragma once
// The robot of the feasibility tests: the thesis' geometry with assets/robots/lab.json's
// slider and bar masses, rail friction and limits.
#include "hexaglide/model/robot.hpp"

namespace hexaglide::testing {

inline Robot limited_robot() {
  RobotParameters p;
  p.legs = LegParameters{.slider_mass = 1.2, .bar_mass = 0.35, .viscous_friction = 20.0, .coulomb_friction = 2.0};
  p.limits.max_slider_speed = 500.0;
  p.limits.max_slider_acceleration = 10000.0;
  p.limits.max_force = 140.0;
  p.limits.slider_max_angle = 0.6;
  p.limits.platform_max_angle = 0.8;
  p.limits.bar_diameter = 20.0;
  p.limits.rail_diameter = 40.0;
  return Robot(p);
}

}  // namespace hexaglide::testing
