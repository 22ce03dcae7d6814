#pragma once
/// How a robot picture is put together (internal): the mesh, the lights, the annotations.
#include "gl/mesh.hpp"
#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/render/scene.hpp"
#include "raster/canvas.hpp"

namespace hexaglide::render::detail {

/// The view matrix (world -> eye) of a camera at `eye` looking at `target`, `up` up (gluLookAt).
Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up);
/// The perspective projection (eye -> clip) of vertical field of view `fovy` (rad) (gluPerspective).
Eigen::Matrix4d perspective(double fovy, double aspect, double near, double far);

/// Directional lights (unit vectors towards the light, world frame) for the shader.
struct Lighting {
  Eigen::Vector3d key{0, 0, 1};
  Eigen::Vector3d fill{0, 0, 1};
  double ambient = 0.35, key_strength = 0.65, fill_strength = 0.0, specular = 0.2;
};

/// The lights of a view: the plan view is lit from straight above (so that its shading keeps
/// the robot's three-fold symmetry), the perspective view from above the camera's left.
Lighting lighting_for(const Camera& camera);

/// Bands of a robot picture at a size: title at the top, caption at the bottom (pixels).
struct PictureLayout {
  double scale = 1.0;  ///< min(width / 1024, height / 768): text and marks grow with it
  int title_height = 0;
  int caption_height = 0;
};
PictureLayout picture_layout(int width, int height);

/// Radius (mm) of the floor disc with the grid, about the base centre.
double floor_radius(const Robot& robot);

/// Tip of world axis 0 (x), 1 (y) or 2 (z) as drawn, from the origin (mm).
Eigen::Vector3d world_axis_tip(const Robot& robot, int axis);

/// The parts no pose moves, drawn first: the floor and grid of `options`, the base prism and
/// the rails.
void build_robot_backdrop(const Robot& robot, const SceneOptions& options, Mesh& mesh);
/// The rest, drawn over the backdrop in this order: sliders and bars, platform, axes.
void build_robot_moving_parts(const Robot& robot, const Pose& q, const IkResult& ik, const SceneOptions& options,
                              Mesh& mesh);
/// Every solid part of the robot at the pose of `ik`, plus the floor, grid and axes of `options`:
/// the backdrop, then the moving parts.
void build_robot_mesh(const Robot& robot, const Pose& q, const IkResult& ik, const SceneOptions& options, Mesh& mesh);

/// Title, leg badges, axis labels, legend and caption, drawn over the read-back picture.
/// A numbered disc at (cx, cy): leg `leg` (0-based) in its colour, the number in white.
void leg_badge(Image& image, TextPainter& text, double cx, double cy, double radius, int leg,
               const SceneOptions& options);

void annotate_robot(Image& image, TextPainter& text, const Camera& camera, const Robot& robot, const Pose& q,
                    const IkResult& ik, const SceneOptions& options);

}  // namespace hexaglide::render::detail
