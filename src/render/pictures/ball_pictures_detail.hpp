#pragma once
/// How the ball's pictures are put together (internal): the ball in the robot scene, and the
/// layout of the figure of a run.
#include <vector>

#include "gl/mesh.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"
#include "hexaglide/render/ball_pictures.hpp"
#include "hexaglide/render/scene.hpp"
#include "raster/canvas.hpp"

namespace hexaglide::render::detail {

/// The ball, its target marker and its path on the platform at pose q, appended to `mesh`.
void add_ball_mesh(const Robot& robot, const Pose& q, const BallScene& ball, Mesh& mesh);

/// The close-up of the plate drawn in a corner of a ball frame: a perspective camera aimed at
/// the platform's centre from the main view's side, higher, with its viewport in the picture's
/// lower left corner (above the caption).
Camera ball_inset_camera(const Robot& robot, const Pose& q, int width, int height);

/// The close-up's border and label, over the read-back picture.
void frame_ball_inset(Image& image, TextPainter& text, const Camera& inset);

/// The close-up's background.
inline constexpr Rgb kInsetBackground{244, 246, 250};

/// Where the plan and the panels of a figure go in a width x height picture.
struct BallFigureLayout {
  PlotFrame plan;
  std::vector<PlotFrame> panels;
};
/// Throws std::invalid_argument for a series whose x and y differ in length.
BallFigureLayout layout_ball_figure(const BallFigure& figure, int width, int height);

/// The grids, boxes and curves of every part of the figure (pixel coordinates, unlit).
void build_ball_figure_mesh(const BallFigure& figure, const BallFigureLayout& layout, Mesh& frames, Mesh& curves);

/// Titles, ticks, labels and legends of every part, over the read-back picture.
void annotate_ball_figure(Image& image, TextPainter& text, const BallFigure& figure, const BallFigureLayout& layout);

}  // namespace hexaglide::render::detail
