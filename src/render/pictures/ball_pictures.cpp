// The ball's pictures (ball_pictures.hpp): the ball on the plate in the robot scene (the figure
// of a run is a plot with panels: plot_panels.cpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "gl/scene_detail.hpp"
#include "pictures/ball_pictures_detail.hpp"

namespace hexaglide::render::detail {
namespace {

using Eigen::Vector3d;

const Rgb kSteel{188, 192, 202};
const Rgb kTarget{24, 160, 60};

/// Half the drawn plate's thickness: build_robot_mesh draws an 18 mm slab (times the robot's
/// scale) centred on the joints' plane.
double drawn_half_thickness(const Robot& robot) { return 9.0 * robot.parameters().base_radius / 959.0; }

}  // namespace

void add_ball_mesh(const Robot& robot, const Pose& q, const BallScene& ball, Mesh& mesh) {
  const Eigen::Matrix3d R = platform_rotation(q);
  const Vector3d c = q.position();
  const Vector3d n = R.col(2);
  const double top = std::max(ball.face_height, drawn_half_thickness(robot));
  const double unit = robot.parameters().base_radius / 959.0;
  const auto on_plate = [&](const Eigen::Vector2d& p_P, double above) -> Vector3d {
    return c + R * Vector3d(p_P.x(), p_P.y(), top + above);
  };
  for (std::size_t k = 0; k + 1 < ball.path_P.size(); ++k)
    mesh.flat_line(on_plate(ball.path_P[k], 1.5 * unit), on_plate(ball.path_P[k + 1], 1.5 * unit), 3.0 * unit, n,
                   mix(kTarget, Rgb{255, 255, 255}, 0.35));
  if (ball.target_P) {
    mesh.flat_disc(on_plate(*ball.target_P, 2.0 * unit), std::max(8.0 * unit, 0.7 * ball.radius), n, Rgb{255, 255, 255},
                   32);
    mesh.flat_disc(on_plate(*ball.target_P, 2.5 * unit), std::max(6.0 * unit, 0.55 * ball.radius), n, kTarget, 32);
  }
  mesh.sphere(on_plate(ball.ball_P, ball.radius), ball.radius, kSteel, 32, 18);
}

std::optional<Camera> ball_inset_camera(const Robot& robot, const Pose& q, int width, int height) {
  const PictureLayout layout = picture_layout(width, height);
  const double s = layout.scale;
  const int margin = static_cast<int>(std::lround(14 * s));
  // The layout's scale stops at 0.5 so that text stays legible: below 512 x 384 the close-up
  // of 320 x 260 at that scale would not fit, and drawn outside the picture it would write
  // outside the framebuffer.
  const int room_below_title = height - layout.caption_height - layout.title_height - 2 * margin;
  Camera c;
  c.view = View::perspective;
  c.width = width;
  c.height = height;
  c.viewport_width = std::min(static_cast<int>(std::lround(320 * s)), width / 2 - margin);
  c.viewport_height = std::min(static_cast<int>(std::lround(260 * s)), room_below_title / 2);
  if (c.viewport_width < 64 || c.viewport_height < 48) return std::nullopt;
  c.viewport_x = margin;
  c.viewport_y = height - layout.caption_height - c.viewport_height - margin;
  // From the side of the main view (azimuth -37.5 deg), 55 deg up, the plate filling the frame.
  const double deg = std::numbers::pi / 180.0, azimuth = -37.5 * deg, elevation = 55.0 * deg, fovy = 30.0 * deg;
  const Vector3d to_eye(std::cos(elevation) * std::sin(azimuth), -std::cos(elevation) * std::cos(azimuth),
                        std::sin(elevation));
  const Vector3d target = q.position();
  const double reach = 1.0 * robot.parameters().platform.circumradius + 20.0 * robot.parameters().base_radius / 959.0;
  const double distance = reach / std::tan(fovy / 2);
  c.eye_W = target + distance * to_eye;
  c.view_direction_W = -to_eye;
  c.view_matrix = look_at(c.eye_W, target, Vector3d::UnitZ());
  c.projection_matrix =
      perspective(fovy, static_cast<double>(c.viewport_width) / c.viewport_height, distance / 4, distance * 4);
  return c;
}

void frame_ball_inset(Image& image, TextPainter& text, const Camera& inset) {
  const double s = picture_layout(image.width, image.height).scale;
  const int x0 = inset.viewport_x, y0 = inset.viewport_y;
  const int x1 = x0 + inset.viewport_width, y1 = y0 + inset.viewport_height;
  const Rgb border{120, 126, 138};
  fill_rect(image, x0 - 1, y0 - 1, x1 + 1, y0 + 1, border);
  fill_rect(image, x0 - 1, y1 - 1, x1 + 1, y1 + 1, border);
  fill_rect(image, x0 - 1, y0 - 1, x0 + 1, y1 + 1, border);
  fill_rect(image, x1 - 1, y0 - 1, x1 + 1, y1 + 1, border);
  const TextStyle label{static_cast<int>(std::lround(14 * s)), Weight::bold, Rgb{50, 54, 62}, 2, kInsetBackground};
  text.draw(image, x0 + 8 * s, y0 + 20 * s, "the plate, close up", label);
}

}  // namespace hexaglide::render::detail
