#pragma once
/// What the ball's pictures show (`hexaglide ball`): the ball on the robot's platform in the
/// 3-D scene, and the figure of a run (the path over the plate seen from above beside plots
/// against time).
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hexaglide/render/plot.hpp"

namespace hexaglide::render {

/// The ball on the platform, in platform coordinates (mm): drawn on the plate as the renderer
/// draws it (an 18 mm slab about the joints' plane), i.e. on the higher of the real top face
/// and the drawn slab's top.
struct BallScene {
  Eigen::Vector2d ball_P = Eigen::Vector2d::Zero();  ///< contact point (x, y)
  double radius = 20.0;                              ///< mm
  double face_height = 0.0;                          ///< the real top face above the joints' plane
  std::optional<Eigen::Vector2d> target_P;           ///< a marker where the ball should be
  std::vector<Eigen::Vector2d> path_P;               ///< a path on the face (a closed curve or a polyline)
};

/// The figure of a run: `plan` (platform coordinates, mm, drawn with equal scales on both axes)
/// on the left, `panels` (plots against time, usually sharing their x range) stacked on the
/// right. Only the last panel's x label is drawn (under the stack).
struct BallFigure {
  Plot plan;
  std::vector<Plot> panels;
};

}  // namespace hexaglide::render
