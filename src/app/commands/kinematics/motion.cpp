#include "commands/kinematics/motion.hpp"

#include <cmath>
#include <numbers>

namespace hexaglide::app {

Pose there_and_back(const Pose& from, const Pose& to, double tau) {
  const double s = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * tau));
  return Pose(from + s * (to - from));
}

}  // namespace hexaglide::app
