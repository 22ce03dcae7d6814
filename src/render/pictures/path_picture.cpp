// path.png (option 7): the 3-D view of the robot at its final pose with the point's path over
// it, and the path's three projections with an equal scale on both axes of each.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "gl/scene_detail.hpp"
#include "pictures/chart_colours.hpp"
#include "pictures/path_picture_detail.hpp"
#include "pictures/plot_detail.hpp"

namespace hexaglide::render {

Rgb time_colour(double u) {
  // Five stops of matplotlib's viridis, interpolated linearly.
  static constexpr Rgb kStops[5] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const double x = std::clamp(std::isfinite(u) ? u : 0.0, 0.0, 1.0) * 4.0;
  const int k = std::min(3, static_cast<int>(x));
  return detail::mix(kStops[k], kStops[k + 1], x - k);
}

namespace detail {

namespace {

using Eigen::Vector3d;

const Rgb kStart{30, 170, 70};
const Rgb kEnd{215, 35, 35};
const char* const kAxisNames[3] = {"x", "y", "z"};

/// Indices of at most `most` samples spread evenly over the path, the first and last included.
std::vector<std::size_t> shown_samples(std::size_t n, std::size_t most) {
  std::vector<std::size_t> k;
  if (n == 0) return k;
  if (n <= most) {
    for (std::size_t i = 0; i < n; ++i) k.push_back(i);
    return k;
  }
  for (std::size_t i = 0; i < most; ++i) k.push_back((i * (n - 1) + (most - 1) / 2) / (most - 1));
  k.back() = n - 1;
  return k;
}

double time_fraction(const PathLayout& l, double t) { return (t - l.t_min) / (l.t_max - l.t_min); }

/// The camera of the 3-D view, with its viewport at (0, top) and `width` x `height`: the one
/// make_camera gives for a picture whose bands leave exactly that viewport, moved down.
Camera view_camera(const Robot& robot, int width, int top, int height) {
  int h = height;
  for (int i = 0; i < 4; ++i) {
    const PictureLayout bands = picture_layout(width, h);
    h = height + bands.title_height + bands.caption_height;
  }
  Camera c = make_camera(robot, View::perspective, width, h);
  c.viewport_y = top;
  return c;
}

/// Ticks of about `target` nice steps inside [lo, hi] (the range is kept as it is).
std::vector<double> ticks_inside(double lo, double hi, int target) {
  double a = lo, b = hi;
  std::vector<double> ticks;
  for (double t : nice_ticks(a, b, target))
    if (t >= lo - 1e-9 * (hi - lo) && t <= hi + 1e-9 * (hi - lo)) ticks.push_back(t);
  return ticks;
}

/// The panel's data box: [left, right] x [top, bottom] (pixels), showing the path's range on
/// both axes, padded, with an equal scale (1 mm is as long across as up): the range of the axis
/// with room to spare grows to fill the box.
void fit_panel(ProjectionPanel& p, const PointPath& path, double min_span, double left, double top, double right,
               double bottom) {
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  for (const Vector3d& v : path.p_W) {
    const double c[2] = {v[p.ax], v[p.ay]};
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], c[a]);
      hi[a] = std::max(hi[a], c[a]);
    }
  }
  const double size[2] = {right - left, bottom - top};
  double mid[2], span[2];
  for (int a = 0; a < 2; ++a) {
    if (!std::isfinite(lo[a])) lo[a] = hi[a] = 0.0;
    mid[a] = 0.5 * (lo[a] + hi[a]);
    span[a] = std::max(min_span, 1.12 * (hi[a] - lo[a]));
  }
  const double mm_per_pixel = std::max(span[0] / size[0], span[1] / size[1]);
  p.left = left;
  p.right = right;
  p.top = top;
  p.bottom = bottom;
  p.x_min = mid[0] - 0.5 * size[0] * mm_per_pixel;
  p.x_max = mid[0] + 0.5 * size[0] * mm_per_pixel;
  p.y_min = mid[1] - 0.5 * size[1] * mm_per_pixel;
  p.y_max = mid[1] + 0.5 * size[1] * mm_per_pixel;
  // Tick steps of at least about 60 pixels across and 45 up (nice steps round up), so that the
  // labels never meet.
  p.x_ticks = ticks_inside(p.x_min, p.x_max, std::max(2, static_cast<int>(size[0] / 60.0)));
  p.y_ticks = ticks_inside(p.y_min, p.y_max, std::max(2, static_cast<int>(size[1] / 45.0)));
}

}  // namespace

PathLayout make_path_layout(const Robot& robot, const PointPath& path, int width, int height) {
  if (path.t.size() != path.p_W.size())
    throw std::invalid_argument("path: " + std::to_string(path.t.size()) + " times but " +
                                std::to_string(path.p_W.size()) + " points");
  PathLayout l;
  const PictureLayout bands = picture_layout(width, height);
  const double s = l.scale = bands.scale;
  const int left_width = static_cast<int>(std::lround(0.56 * width));
  const int bar_band = static_cast<int>(std::lround(74 * s));
  l.camera = view_camera(robot, left_width, bands.title_height, std::max(1, height - bands.title_height - bar_band));
  l.bar_left = 58 * s;  // room for "t (s)" on its left
  l.bar_right = left_width - 40 * s;
  l.bar_top = height - bar_band + 16 * s;
  l.bar_bottom = l.bar_top + 14 * s;
  if (!path.t.empty()) {
    l.t_min = path.t.front();
    l.t_max = path.t.back();
  }
  if (!(l.t_max > l.t_min)) l.t_max = l.t_min + 1.0;

  // The three projections in a column, each with room for its name, ticks and axis labels.
  const char* names[3] = {"top view (x, y)", "front view (x, z)", "side view (y, z)"};
  const int axes[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  double largest = 0.0;
  for (int a = 0; a < 3; ++a) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vector3d& v : path.p_W) {
      lo = std::min(lo, v[a]);
      hi = std::max(hi, v[a]);
    }
    if (hi > lo) largest = std::max(largest, hi - lo);
  }
  // A coordinate that hardly moves still gets a quarter of the largest range, so that a
  // straight drop is a line in a box rather than a sliver.
  const double min_span = std::max(10.0, 0.25 * largest);
  const double column_left = left_width + 8 * s, column_right = width - 14 * s;
  const double column_top = bands.title_height + 4 * s, column_bottom = height - 8 * s;
  const double row = (column_bottom - column_top) / 3.0;
  for (int k = 0; k < 3; ++k) {
    ProjectionPanel& p = l.panels[k];
    p.ax = axes[k][0];
    p.ay = axes[k][1];
    p.name = names[k];
    const double top = column_top + k * row;
    fit_panel(p, path, min_span, column_left + 78 * s, top + 26 * s, column_right, top + row - 46 * s);
  }
  return l;
}

void build_path_tube(const PointPath& path, const PathLayout& layout, Mesh& mesh, bool outline) {
  if (path.p_W.empty()) return;
  // Sizes in pixels of the picture, whatever the path's size: mm per pixel where the path is.
  const Vector3d centre = 0.5 * (path.p_W.front() + path.p_W.back());
  const double pixels_per_m =
      (layout.camera.project(centre + Vector3d(500, 0, 0)) - layout.camera.project(centre - Vector3d(500, 0, 0)))
          .norm();
  const double unit = layout.scale * 1000.0 / std::max(pixels_per_m, 1e-9);  // mm a pixel
  const std::vector<std::size_t> shown = shown_samples(path.p_W.size(), 1500);
  // The outline: a dark tube a little wider, drawn first, so that the path shows against the
  // light floor, the platform's blue and its own colours' yellow alike.
  const double radius = outline ? 3.6 * unit : 2.4 * unit;
  for (std::size_t i = 0; i + 1 < shown.size(); ++i) {
    const Vector3d& a = path.p_W[shown[i]];
    const Vector3d& b = path.p_W[shown[i + 1]];
    const Rgb c = outline ? Rgb{30, 32, 38} : time_colour(time_fraction(layout, path.t[shown[i]]));
    mesh.cylinder(a, b, radius, c, 8);
    mesh.sphere(b, radius, c, 8, 4);  // round joins
  }
  if (outline) return;
  // The start a ring, so that the end's dot shows inside it when the path ends where it began.
  mesh.flat_ring(path.p_W.front(), 5.0 * unit, 8.0 * unit, layout.camera.view_direction_W, kStart);
  mesh.sphere(path.p_W.back(), 4.5 * unit, kEnd, 20, 12);
}

void build_path_panels(const PointPath& path, const PathLayout& layout, Mesh& mesh) {
  const double s = layout.scale;
  const Vector3d n = Vector3d::UnitZ();
  const std::vector<std::size_t> shown = shown_samples(path.p_W.size(), 4000);
  for (const ProjectionPanel& p : layout.panels) {
    for (double x : p.x_ticks) {
      mesh.flat_line(pixel_vertex(p.x_pixel(x), p.top), pixel_vertex(p.x_pixel(x), p.bottom), 1.0 * s, n, kGrid);
      mesh.flat_line(pixel_vertex(p.x_pixel(x), p.bottom), pixel_vertex(p.x_pixel(x), p.bottom + 5 * s), 1.4 * s, n,
                     kAxis);
    }
    for (double y : p.y_ticks) {
      mesh.flat_line(pixel_vertex(p.left, p.y_pixel(y)), pixel_vertex(p.right, p.y_pixel(y)), 1.0 * s, n, kGrid);
      mesh.flat_line(pixel_vertex(p.left - 5 * s, p.y_pixel(y)), pixel_vertex(p.left, p.y_pixel(y)), 1.4 * s, n, kAxis);
    }
    const double w = 1.4 * s, h = w / 2;
    mesh.flat_line(pixel_vertex(p.left - h, p.top), pixel_vertex(p.right + h, p.top), w, n, kAxis);
    mesh.flat_line(pixel_vertex(p.left - h, p.bottom), pixel_vertex(p.right + h, p.bottom), w, n, kAxis);
    mesh.flat_line(pixel_vertex(p.left, p.top), pixel_vertex(p.left, p.bottom), w, n, kAxis);
    mesh.flat_line(pixel_vertex(p.right, p.top), pixel_vertex(p.right, p.bottom), w, n, kAxis);
    const auto pixel = [&p](const Vector3d& v) { return pixel_vertex(p.x_pixel(v[p.ax]), p.y_pixel(v[p.ay])); };
    const double line = std::max(1.5, 2.4 * s);
    for (std::size_t i = 0; i + 1 < shown.size(); ++i) {
      const Vector3d a = pixel(path.p_W[shown[i]]), b = pixel(path.p_W[shown[i + 1]]);
      const Rgb c = time_colour(time_fraction(layout, path.t[shown[i]]));
      mesh.flat_line(a, b, line, n, c);
      mesh.flat_disc(b, line / 2, n, c, 8);
    }
    if (!path.p_W.empty()) {
      mesh.flat_ring(pixel(path.p_W.front()), 4.6 * s, 7.6 * s, n, kStart);
      mesh.flat_disc(pixel(path.p_W.back()), 5.6 * s, n, Rgb{255, 255, 255}, 24);
      mesh.flat_disc(pixel(path.p_W.back()), 4.2 * s, n, kEnd, 24);
    }
  }
}

void annotate_path(Image& image, TextPainter& text, const PathLayout& layout) {
  const double s = layout.scale;
  const auto px = [s](double v) { return static_cast<int>(std::lround(v * s)); };
  const auto ix = [](double v) { return static_cast<int>(std::lround(v)); };
  const Rgb ink{25, 27, 32};
  const TextStyle tick{px(13), Weight::regular, Rgb{50, 54, 62}};
  const TextStyle label{px(14), Weight::regular, ink};
  const TextStyle name{px(15), Weight::bold, ink};
  const double cap = text.cap_height(tick.size, tick.weight);

  for (const ProjectionPanel& p : layout.panels) {
    const double x_step = p.x_ticks.size() > 1 ? p.x_ticks[1] - p.x_ticks[0] : 0.0;
    const double y_step = p.y_ticks.size() > 1 ? p.y_ticks[1] - p.y_ticks[0] : 0.0;
    for (double x : p.x_ticks)
      text.draw(image, p.x_pixel(x), p.bottom + 8 * s + cap, tick_label(x, x_step), tick, Align::centre);
    double widest = 0;
    for (double y : p.y_ticks) {
      const std::string t = tick_label(y, y_step);
      text.draw(image, p.left - 8 * s, p.y_pixel(y) + cap / 2, t, tick, Align::right);
      widest = std::max(widest, text.width(t, tick));
    }
    text.draw(image, 0.5 * (p.left + p.right), p.bottom + 26 * s + cap, std::string(kAxisNames[p.ax]) + " (mm)", label,
              Align::centre);
    text.draw_vertical_centred(image, p.left - 8 * s - widest - 8 * s, 0.5 * (p.top + p.bottom),
                               std::string(kAxisNames[p.ay]) + " (mm)", label);
    text.draw(image, p.left, p.top - 8 * s, p.name, name);
  }

  // The colour bar of time under the 3-D view, with the start and end marks' key beside it.
  const TextStyle key{px(14), Weight::regular, ink};
  const double key_width = text.width("start", key) + text.width("end", key) + 60 * s;
  const double bar_right = layout.bar_right - key_width;
  for (int x = ix(layout.bar_left); x < ix(bar_right); ++x) {
    const double u = (x + 0.5 - layout.bar_left) / (bar_right - layout.bar_left);
    fill_rect(image, x, ix(layout.bar_top), x + 1, ix(layout.bar_bottom), time_colour(u));
  }
  double t0 = layout.t_min, t1 = layout.t_max;
  const std::vector<double> ticks = nice_ticks(t0, t1, 5);
  const double t_step = ticks.size() > 1 ? ticks[1] - ticks[0] : 0.0;
  for (double t : ticks) {
    if (t < layout.t_min - 1e-9 * t_step || t > layout.t_max + 1e-9 * t_step) continue;
    const double x = layout.bar_left + time_fraction(layout, t) * (bar_right - layout.bar_left);
    fill_rect(image, ix(x - 0.6 * s), ix(layout.bar_bottom), ix(x + 0.6 * s) + 1, ix(layout.bar_bottom + 4 * s), kAxis);
    text.draw(image, x, layout.bar_bottom + 6 * s + cap, tick_label(t, t_step), tick, Align::centre);
  }
  text.draw(image, layout.bar_left - 8 * s, layout.bar_bottom, "t (s)", label, Align::right);
  double x = bar_right + 22 * s;
  const double yc = 0.5 * (layout.bar_top + layout.bar_bottom);
  for (const auto& [word, colour] : {std::pair{"start", kStart}, {"end", kEnd}}) {
    if (colour == kStart) {  // a ring, as drawn on the path
      fill_disc(image, x, yc, 7.6 * s, colour);
      fill_disc(image, x, yc, 4.6 * s, Rgb{255, 255, 255});
    } else {
      fill_disc(image, x, yc, 4.2 * s, colour);
    }
    text.draw(image, x + 11 * s, yc + text.cap_height(key.size, key.weight) / 2, word, key);
    x += 11 * s + text.width(word, key) + 18 * s;
  }
}

}  // namespace detail
}  // namespace hexaglide::render
