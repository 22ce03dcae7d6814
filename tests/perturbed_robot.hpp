#pragma once
/// A machine as built for tests: every leg's rail point, rail direction, bar length, platform
/// joint and encoder offset perturbed at the scales of docs/model.md "The machine as built"
/// (rails a fraction of a millimetre off their feet and a few milliradians off vertical, bars
/// cut to +-0.1 mm, joints a fraction of a millimetre off, encoder zeros a few millimetres).
#include <cstdint>
#include <random>

#include "hexaglide/model/robot.hpp"

namespace hexaglide::test {

/// The spec's scales of each perturbation (mm, rad); `scale` multiplies them all.
struct PerturbationScales {
  double rail_point = 0.5;
  double rail_tilt = 3e-3;
  double bar_length = 0.1;
  double platform_joint = 0.3;
  double encoder_offset = 2.0;
};

/// `base` with every leg's geometry perturbed, uniformly within +-scale x the scales, by `seed`.
inline RobotParameters perturbed_robot_parameters(std::uint32_t seed, const RobotParameters& base = {},
                                                  double scale = 1.0, const PerturbationScales& s = {}) {
  const Robot nominal(base);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto within = [&](double half_width) { return scale * half_width * unit(rng); };
  RobotParameters p = base;
  for (int i = 0; i < kLegs; ++i) {
    const Leg& leg = nominal.leg(i);
    LegOverrides& o = p.leg_overrides[static_cast<std::size_t>(i)];
    o.rail_point = leg.rail_point_W + Vector3(within(s.rail_point), within(s.rail_point), within(s.rail_point));
    o.rail_direction = Vector3(within(s.rail_tilt), within(s.rail_tilt), 1.0);
    o.bar_length = leg.bar_length + within(s.bar_length);
    o.platform_joint =
        leg.joint_P + Vector3(within(s.platform_joint), within(s.platform_joint), within(s.platform_joint));
    o.encoder_offset = within(s.encoder_offset);
  }
  return p;
}

}  // namespace hexaglide::test
