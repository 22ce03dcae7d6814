#include "hexaglide/identification/log_simulation.hpp"

#include <cmath>
#include <random>

#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/kinematics/inverse_kinematics.hpp"

namespace hexaglide {

LogSimulation simulate_log(const Robot& robot, std::span<const double> t, std::span<const Pose> q,
                           const LogSimulationOptions& options) {
  LogSimulation out;
  const std::size_t n = t.size();
  std::vector<Vector6> twist(n), acceleration(n);
  std::vector<Matrix3> rotations(n);
  differentiate_trajectory(t, q, rotations, {twist, acceleration});
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  out.rows.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const IkResult ik = inverse_kinematics(robot, q[k]);
    InverseDynamicsFault fault = InverseDynamicsFault::none;
    const std::optional<ActuatorLoads> loads =
        ik.reachable() ? actuator_loads(robot, q[k], twist[k], acceleration[k], &fault) : std::nullopt;
    if (!loads) {
      out.sample = static_cast<int>(k);
      out.message = ik.reachable() ? std::string(describe(fault)) : "a bar does not reach its rail";
      out.rows.clear();
      return out;
    }
    LogRow& row = out.rows[k];
    row.t = t[k];
    // An encoder counts whole steps of its resolution.
    for (int i = 0; i < kLegs; ++i)
      row.z[i] = options.resolution > 0.0 ? std::round(ik.z[i] / options.resolution) * options.resolution : ik.z[i];
    for (int i = 0; i < kLegs; ++i) row.forces[i] = loads->forces[i] + options.force_noise * normal(rng);
  }
  out.done = true;
  return out;
}

}  // namespace hexaglide
