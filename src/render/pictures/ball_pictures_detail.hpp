#pragma once
/// How the ball's pictures are put together (internal): the ball in the robot scene.
#include <optional>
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
/// lower left corner (above the caption), at most half the picture each way. Nothing when the
/// picture is too small for a close-up that shows anything (below about 64 x 48 pixels of it):
/// the frame is then the robot alone.
std::optional<Camera> ball_inset_camera(const Robot& robot, const Pose& q, int width, int height);

/// The close-up's border and label, over the read-back picture.
void frame_ball_inset(Image& image, TextPainter& text, const Camera& inset);

/// The close-up's background.
inline constexpr Rgb kInsetBackground{244, 246, 250};

}  // namespace hexaglide::render::detail
