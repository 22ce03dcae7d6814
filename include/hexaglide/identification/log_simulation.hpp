#pragma once
/// The log a robot would produce along a pose trajectory (docs/model.md "Identification"): its
/// readings as an encoder quantises them and its inverse dynamics' forces with noise.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"
#include "hexaglide/model/types.hpp"

namespace hexaglide {

/// The encoders' resolution the simulation quantises readings to (mm).
inline constexpr double kEncoderResolution = 1e-3;

struct LogRow {
  double t = 0.0;
  SliderHeights z;
  Vector6 forces = Vector6::Zero();
};

struct LogSimulationOptions {
  double force_noise = 0.0;  ///< standard deviation of the forces' Gaussian noise (N)
  unsigned seed = 1;
  double resolution = kEncoderResolution;  ///< 0: readings not quantised
};

struct LogSimulation {
  bool done = false;
  int sample = -1;  ///< the pose that failed
  std::string message;
  std::vector<LogRow> rows;
};

/// `robot`'s log along poses q at times t (strictly increasing, at least 3): twists and
/// accelerations by differentiate_trajectory, forces by actuator_loads plus noise, readings by
/// inverse kinematics rounded to the resolution.
LogSimulation simulate_log(const Robot& robot, std::span<const double> t, std::span<const Pose> q,
                           const LogSimulationOptions& options = {});

}  // namespace hexaglide
