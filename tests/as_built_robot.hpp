#pragma once
/// A machine as built for the dynamics' tests (docs/model.md "The machine as built"): every
/// leg's rail point, rail direction, bar length, platform joint and encoder offset perturbed at
/// the model's scales (rails a fraction of a millimetre off their feet and a few milliradians
/// off vertical, bars cut to +-0.1 mm, joints a fraction of a millimetre off, encoder zeros a
/// few millimetres), each leg's slider and bar mass and rail friction its own, a payload, and a
/// platform whose centre of mass is off C and whose inertia tensor is a full one.
#include <cmath>
#include <cstdint>
#include <random>

#include "hexaglide/model/robot.hpp"
#include "perturbed_robot.hpp"

namespace hexaglide::test {

/// The half-widths of each perturbation (mm, rad): perturbed_robot.hpp's.
using AsBuiltScales = PerturbationScales;

/// perturbed_robot_parameters' geometry by `seed` within +-`s`, and lab.json's masses and
/// friction (assets/robots/lab.json: 1.2 kg sliders, 0.35 kg bars, 20 N s/m, 2 N) each varied
/// per leg by up to a third, a 0.4 kg payload off the centre, the plate's centre of mass a few
/// millimetres off C and a full inertia tensor near the plate's. `friction` false: none.
inline RobotParameters as_built_parameters(std::uint32_t seed, const AsBuiltScales& s = {}, bool friction = true) {
  RobotParameters p = perturbed_robot_parameters(seed, {}, 1.0, s);
  std::mt19937 rng(seed + 1000);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto within = [&](double half_width) { return half_width * unit(rng); };
  const auto around = [&](double value) { return value * (1.0 + within(1.0 / 3.0)); };
  for (LegOverrides& o : p.leg_overrides) {
    o.slider_mass = around(1.2);
    o.bar_mass = around(0.35);
    o.viscous_friction = friction ? around(20.0) : 0.0;
    o.coulomb_friction = friction ? around(2.0) : 0.0;
  }
  p.payload.mass = 0.4;
  p.payload.position_P = Vector3(30.0, -20.0, 25.0);
  p.platform.centre_of_mass = Vector3(4.0 + within(2.0), -3.0 + within(2.0), 6.0 + within(2.0));
  // The plate's moments (kg m^2: 3 kg, b = 0.477 m: 0.0285, 0.0285, 0.0569) off their principal
  // axes, each principal moment well below the sum of the other two.
  Matrix3 I;
  I << 0.031, 0.0015, -0.001, 0.0015, 0.028, 0.0008, -0.001, 0.0008, 0.052;
  p.platform.inertia = I;
  return p;
}

/// The same with every rail tilted between `tilt` / 2 and `tilt` rad from vertical, each
/// towards its own azimuth (a machine's rails far more tilted than built, so that what the tilt
/// changes is plain in the forces).
inline RobotParameters strongly_tilted_parameters(std::uint32_t seed, double tilt = 0.1, bool friction = true) {
  RobotParameters p = as_built_parameters(seed, {}, friction);
  std::mt19937 rng(seed + 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (LegOverrides& leg : p.leg_overrides) {
    const double angle = tilt * (0.5 + 0.5 * unit(rng)), azimuth = 2.0 * 3.141592653589793 * unit(rng);
    leg.rail_direction =
        Vector3(std::sin(angle) * std::cos(azimuth), std::sin(angle) * std::sin(azimuth), std::cos(angle));
  }
  return p;
}

}  // namespace hexaglide::test
