#pragma once
/// The columns of ball.csv (docs/interface.md "Files"): their names and one sample's values, for
/// `hexaglide ball` and the Python module's simulate_ball alike.
#include <array>
#include <string_view>

#include "hexaglide/ball/simulation.hpp"

namespace hexaglide::io {

inline constexpr std::array<std::string_view, 22> kBallColumns{
    "t",  "xp", "yp", "xw", "yw", "zw", "xe", "ye",           "x",           "y", "z", "rx", "ry",
    "rz", "z1", "z2", "z3", "z4", "z5", "z6", "normal_force", "friction_use"};

/// One sample's values, in the order of kBallColumns.
inline std::array<double, kBallColumns.size()> ball_csv_row(const BallSample& s) {
  return {s.t,
          s.ball.p_PQ.x(),
          s.ball.p_PQ.y(),
          s.p_WB.x(),
          s.p_WB.y(),
          s.p_WB.z(),
          s.estimate.x(),
          s.estimate.y(),
          s.pose[0],
          s.pose[1],
          s.pose[2],
          s.pose[3],
          s.pose[4],
          s.pose[5],
          s.z[0],
          s.z[1],
          s.z[2],
          s.z[3],
          s.z[4],
          s.z[5],
          s.contact.normal_force,
          s.contact.friction_use};
}

}  // namespace hexaglide::io
