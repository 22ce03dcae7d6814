#pragma once
/// The off-screen renderer: one OpenGL 4.5 core context (OSMesa, llvmpipe) and its buffers.
#include <memory>
#include <stdexcept>
#include <string>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"
#include "hexaglide/render/accuracy_map.hpp"
#include "hexaglide/render/ball_pictures.hpp"
#include "hexaglide/render/certify_map.hpp"
#include "hexaglide/render/image.hpp"
#include "hexaglide/render/path_picture.hpp"
#include "hexaglide/render/plot.hpp"
#include "hexaglide/render/robot_panels.hpp"
#include "hexaglide/render/scene.hpp"
#include "hexaglide/render/stacked_bars.hpp"
#include "hexaglide/render/workspace_picture.hpp"

namespace hexaglide::render {

/// The renderer could not be set up or could not draw (no OpenGL 4.5 core context, a size
/// out of range, a framebuffer the driver rejects); what() says which.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Draws robot scenes and plots into width x height RGB8 images, anti-aliased with
/// `samples`-fold MSAA. Reusable for any number of pictures (the frames of a video).
/// Not thread-safe: use one Renderer from one thread at a time (any thread: the context is made
/// current on each call). Several Renderers may live side by side.
class Renderer {
 public:
  /// Largest width and height accepted.
  static constexpr int kMaxSize = 8192;

  /// Creates the context and buffers. Throws RenderError when width or height is outside
  /// [16, kMaxSize], samples is not 1, 2, 4 or 8, or the context or framebuffer cannot be made.
  Renderer(int width, int height, int samples = 4);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const;
  int height() const;

  /// The robot at pose q seen in `view`: base prism, rails, sliders at ik.z, bars to ik.p_WB,
  /// the platform with its short bars and joints, plus the annotations of `options`.
  /// Preconditions: ik == inverse_kinematics(robot, q) and ik.reachable() (the caller refuses
  /// unreachable poses; a leg with a fault is still drawn where ik puts it). Throws RenderError
  /// when the driver fails.
  Image draw_robot(const Robot& robot, const Pose& q, const IkResult& ik, View view, const SceneOptions& options = {});

  /// Several poses side by side (robot_panels.hpp): each drawn as draw_robot's perspective
  /// view without its labels (the legs told apart by their colours), all at one scale, scaled
  /// into a grid under the title, the notes below. Same preconditions and errors as draw_robot.
  Image draw_robot_panels(const Robot& robot, const RobotPanels& figure);

  /// A line plot. Throws std::invalid_argument for a series whose x and y differ in length.
  Image draw_plot(const Plot& plot);
  /// A line plot on the left 56% of the picture, stacked bars on the rest (stacked_bars.hpp).
  /// Throws std::invalid_argument for a series whose x and y differ in length or a bar
  /// component without one value per group.
  Image draw_plot_beside_bars(const PlotBesideBars& figure);

  /// The workspace picture (workspace_picture.hpp): the solid inside the base frame with the
  /// robot at picture.pose, the colour bar, and the three sections beside. Preconditions as
  /// draw_robot's for picture.pose and picture.ik. Throws RenderError when the driver fails.
  Image draw_workspace(const Robot& robot, const WorkspacePicture& picture);
  /// The certification picture: `map`'s boxes projected on (x, y), coloured by verdict, over
  /// the base hexagon and rails of `robot`, with a legend and axes in mm (same scale in x and y).
  Image draw_certify_map(const Robot& robot, const CertifyMap& map);
  /// The pose error over x-y sections of the workspace (accuracy_map.hpp), the base hexagon and
  /// the rails of `robot` under each. Throws RenderError when the driver fails.
  Image draw_accuracy_map(const Robot& robot, const AccuracyPicture& picture);
  /// The path of a platform point (path.png): on the left the robot at pose q (preconditions
  /// as draw_robot) in the perspective view with the path over it, coloured by time, its start
  /// and end marked, above a colour bar of time; on the right its three projections (x-y, x-z,
  /// y-z) with labelled axes in mm and an equal scale on both axes of each. Throws
  /// std::invalid_argument when path.t and path.p_W differ in length.
  Image draw_path(const Robot& robot, const Pose& q, const IkResult& ik, const PointPath& path);
  /// draw_robot with the ball of `ball` on the platform (a steel sphere; its target as a green
  /// disc and its path as a line on the plate). Same preconditions and errors as draw_robot.
  Image draw_robot_with_ball(const Robot& robot, const Pose& q, const IkResult& ik, const BallScene& ball, View view,
                             const SceneOptions& options = {});

  /// The figure of a ball run: its plan beside its panels (ball_pictures.hpp). Throws
  /// std::invalid_argument for a series whose x and y differ in length.
  Image draw_ball_figure(const BallFigure& figure);

  /// A plot beside a stack of panels (plot.hpp). Throws std::invalid_argument for a series
  /// whose x and y differ in length.
  Image draw_plot_with_panels(const PlotWithPanels& figure);

  /// The camera draw_robot uses for `view` at this renderer's size (see Camera::project).
  Camera camera(const Robot& robot, View view) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hexaglide::render
