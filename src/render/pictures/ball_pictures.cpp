// The ball's pictures (ball_pictures.hpp): the ball on the plate in the robot scene, and the
// figure of a run laid out from ordinary plots (plot_detail.hpp draws each part).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "gl/scene_detail.hpp"
#include "pictures/ball_pictures_detail.hpp"
#include "pictures/plot_detail.hpp"

namespace hexaglide::render::detail {
namespace {

using Eigen::Vector3d;

const Rgb kSteel{188, 192, 202};
const Rgb kTarget{24, 160, 60};

/// Half the drawn plate's thickness: build_robot_mesh draws an 18 mm slab (times the robot's
/// scale) centred on the joints' plane.
double drawn_half_thickness(const Robot& robot) { return 9.0 * robot.parameters().base_radius / 959.0; }

/// Keeps every other tick while neighbours are closer than `gap` pixels.
void thin_ticks(std::vector<double>& ticks, double pixels_per_unit, double gap) {
  while (ticks.size() > 3 && std::abs(ticks[1] - ticks[0]) * pixels_per_unit < gap) {
    std::vector<double> kept;
    // Keep 0 when it is a tick: the axis reads better with it.
    std::size_t offset = 0;
    for (std::size_t k = 0; k < ticks.size(); ++k)
      if (ticks[k] == 0.0) offset = k % 2;
    for (std::size_t k = offset; k < ticks.size(); k += 2) kept.push_back(ticks[k]);
    ticks = std::move(kept);
  }
}

/// `frame` moved into the box [left, right] x [top, bottom] (pixels), its ticks thinned to fit.
void place(PlotFrame& frame, double left, double right, double top, double bottom, double scale) {
  frame.left = left;
  frame.right = right;
  frame.top = top;
  frame.bottom = bottom;
  thin_ticks(frame.x_ticks, (right - left) / (frame.x_max - frame.x_min), 46 * scale);
  if (!frame.log_y) thin_ticks(frame.y_ticks, (bottom - top) / (frame.y_max - frame.y_min), 30 * scale);
}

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

Camera ball_inset_camera(const Robot& robot, const Pose& q, int width, int height) {
  const PictureLayout layout = picture_layout(width, height);
  const double s = layout.scale;
  Camera c;
  c.view = View::perspective;
  c.width = width;
  c.height = height;
  c.viewport_width = static_cast<int>(std::lround(320 * s));
  c.viewport_height = static_cast<int>(std::lround(260 * s));
  c.viewport_x = static_cast<int>(std::lround(14 * s));
  c.viewport_y = height - layout.caption_height - c.viewport_height - static_cast<int>(std::lround(14 * s));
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

BallFigureLayout layout_ball_figure(const BallFigure& figure, int width, int height) {
  const double s = picture_layout(width, height).scale;
  BallFigureLayout layout;
  // The plan on the left half, with equal scales: the box takes the data's aspect.
  layout.plan = make_plot_frame(figure.plan, width, height);
  PlotFrame& p = layout.plan;
  const double left = 96 * s, right = width / 2.0 - 28 * s, top = 58 * s, bottom = height - 70 * s;
  const double x_range = p.x_max - p.x_min, y_range = p.y_max - p.y_min;
  const double pixels = std::min((right - left) / x_range, (bottom - top) / y_range);
  const double w = x_range * pixels, h = y_range * pixels;
  const double x0 = left + ((right - left) - w) / 2, y0 = top + ((bottom - top) - h) / 2;
  place(p, x0, x0 + w, y0, y0 + h, s);
  // The panels stacked on the right half; the last one's tick labels and x label at the bottom.
  const std::size_t n = figure.panels.size();
  const double band = height - 42 * s;
  for (std::size_t k = 0; k < n; ++k) {
    PlotFrame f = make_plot_frame(figure.panels[k], width, height);
    const double slot_top = band * k / n, slot_bottom = band * (k + 1) / n;
    place(f, width / 2.0 + 100 * s, width - 28 * s, slot_top + 40 * s, slot_bottom - 30 * s, s);
    layout.panels.push_back(f);
  }
  return layout;
}

void build_ball_figure_mesh(const BallFigure& figure, const BallFigureLayout& layout, Mesh& frames, Mesh& curves) {
  build_plot_mesh(figure.plan, layout.plan, frames, curves);
  for (std::size_t k = 0; k < figure.panels.size(); ++k)
    build_plot_mesh(figure.panels[k], layout.panels[k], frames, curves);
}

void annotate_ball_figure(Image& image, TextPainter& text, const BallFigure& figure, const BallFigureLayout& layout) {
  annotate_plot(image, text, figure.plan, layout.plan);
  for (std::size_t k = 0; k < figure.panels.size(); ++k) {
    Plot panel = figure.panels[k];
    // annotate_plot puts the x label at the picture's bottom: only the last panel's belongs there.
    if (k + 1 < figure.panels.size()) panel.x_label.clear();
    annotate_plot(image, text, panel, layout.panels[k]);
  }
}

}  // namespace hexaglide::render::detail
