#pragma once
/// The path of a platform point (option 7's path.png): the path in 3-D over the robot at its
/// final pose, coloured by time, its start and end marked, beside its three projections.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hexaglide/render/image.hpp"

namespace hexaglide::render {

/// A point's world positions over time.
struct PointPath {
  std::vector<double> t;             ///< s, increasing
  std::vector<Eigen::Vector3d> p_W;  ///< mm, world frame, as many as t
  std::string title;                 ///< at the top of the picture
};

/// The colour of time fraction u in [0, 1] on the path's scale (dark blue through green to
/// yellow, a viridis-like map that stays readable in grey).
Rgb time_colour(double u);

}  // namespace hexaglide::render
