#pragma once
// Seeded random reachable poses for the round-trip and derivative tests.
#include <random>

#include "hexaglide/kinematics/inverse_kinematics.hpp"

namespace hexaglide {

/// A pose drawn uniformly from a box around the workspace (x, y in +-400 mm, z in 0..900 mm,
/// rx, ry, rz in +-max_tilt) with tilt <= max_tilt, redrawn until every leg reaches its rail.
inline Pose random_reachable_pose(const Robot& robot, std::mt19937_64& rng, double max_tilt) {
  std::uniform_real_distribution<double> xy(-400.0, 400.0), z(0.0, 900.0), angle(-max_tilt, max_tilt);
  for (;;) {
    Pose q;
    q << xy(rng), xy(rng), z(rng), angle(rng), angle(rng), angle(rng);
    if (tilt_angle(q) <= max_tilt && inverse_kinematics(robot, q).reachable()) return q;
  }
}

}  // namespace hexaglide
