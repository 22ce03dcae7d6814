// The accuracy picture (Renderer::draw_accuracy_map): the pose error over x-y sections of the
// workspace at a few heights, the colour bar on the right.
#include <algorithm>
#include <cmath>
#include <string>

#include "gl/scene_detail.hpp"
#include "pictures/accuracy_map_detail.hpp"
#include "pictures/chart_colours.hpp"
#include "pictures/map_parts_detail.hpp"

namespace hexaglide::render::detail {

namespace {

using Eigen::Vector3d;

const Rgb kHexagon{40, 44, 52};
const Rgb kRail{31, 119, 180};

/// The base hexagon's box (mm), where every section's points are.
void hexagon_box(const Robot& robot, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  lo = Eigen::Vector2d::Constant(1e300);
  hi = -lo;
  for (const Vector3& v : robot.base_vertices_W()) {
    lo = lo.cwiseMin(v.head<2>());
    hi = hi.cwiseMax(v.head<2>());
  }
}

}  // namespace

AccuracyLayout accuracy_layout(const Robot& robot, const AccuracyPicture& picture, int width, int height) {
  const PictureLayout base = picture_layout(width, height);
  AccuracyLayout l;
  l.scale = base.scale;
  const double s = l.scale;
  l.title_height = base.title_height + static_cast<int>(std::lround(24 * s));  // and the subtitle
  l.caption_height = base.caption_height;
  const double body_top = l.title_height, body_bottom = height - l.caption_height;
  // The colour bar at the right edge, its labels to its left.
  l.bar_right = width - 28 * s;
  l.bar_left = l.bar_right - 16 * s;
  l.bar_top = body_top + 0.14 * (body_bottom - body_top);
  l.bar_bottom = body_bottom - 0.10 * (body_bottom - body_top);
  const double area_right = l.bar_left - 92 * s;
  const int n = static_cast<int>(picture.sections.size());
  const int columns = n <= 1 ? 1 : 2, rows = (n + 1) / 2;
  const double cell_w = area_right / columns, cell_h = (body_bottom - body_top) / std::max(1, rows);
  Eigen::Vector2d lo, hi;
  hexagon_box(robot, lo, hi);
  lo -= Eigen::Vector2d::Constant(40.0);
  hi += Eigen::Vector2d::Constant(40.0);
  double mm_per_pixel = 0;
  l.panels.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    SectionPanel& p = l.panels[static_cast<std::size_t>(k)];
    const double x0 = (k % columns) * cell_w, y0 = body_top + (k / columns) * cell_h;
    p.panel_top = y0;
    p.left = x0 + 66 * s;
    p.right = x0 + cell_w - 8 * s;
    p.top = y0 + 28 * s;
    p.bottom = y0 + cell_h - 40 * s;
    mm_per_pixel = std::max({mm_per_pixel, (hi.x() - lo.x()) / std::max(1.0, p.right - p.left),
                             (hi.y() - lo.y()) / std::max(1.0, p.bottom - p.top)});
  }
  for (SectionPanel& p : l.panels) {
    p.mm_per_pixel = mm_per_pixel;
    p.tick = tick_spacing(mm_per_pixel, 48 * s);
    p.u0 = 0.5 * (lo.x() + hi.x()) - 0.5 * (p.right - p.left) * mm_per_pixel;
    p.v0 = 0.5 * (lo.y() + hi.y()) - 0.5 * (p.bottom - p.top) * mm_per_pixel;
  }
  return l;
}

void build_accuracy_mesh(const Robot& robot, const AccuracyPicture& picture, const AccuracyLayout& layout, Mesh& mesh) {
  const double s = layout.scale;
  const Vector3d n = Vector3d::UnitZ();
  const auto at = [](const SectionPanel& p, double x, double y) {
    const Eigen::Vector2d q = p.to_pixel(x, y);
    return Vector3d(q.x(), q.y(), 0.0);
  };
  const auto& v = robot.base_vertices_W();
  for (std::size_t k = 0; k < layout.panels.size(); ++k) {
    const SectionPanel& p = layout.panels[k];
    const AccuracySection& section = picture.sections[k];
    const double h = 0.5 * picture.cell;
    for (std::size_t c = 0; c < section.cells.size(); ++c) {
      const Vector2& xy = section.cells[c];
      const Rgb colour = picture.scale.colour(section.values[c]);
      const Vector3d a = at(p, xy.x() - h, xy.y() - h), b = at(p, xy.x() + h, xy.y() - h),
                     d = at(p, xy.x() + h, xy.y() + h), e = at(p, xy.x() - h, xy.y() + h);
      mesh.triangle(a, b, d, Vector3d::Zero(), colour);
      mesh.triangle(a, d, e, Vector3d::Zero(), colour);
    }
    for (int i = 0; i < kLegs; ++i)
      mesh.flat_line(at(p, v[i].x(), v[i].y()), at(p, v[(i + 1) % kLegs].x(), v[(i + 1) % kLegs].y()), 1.8 * s, n,
                     kHexagon);
    for (const Vector3& g : robot.rail_feet_W()) {
      mesh.flat_disc(at(p, g.x(), g.y()), 5.0 * s, n, Rgb{255, 255, 255}, 20);
      mesh.flat_disc(at(p, g.x(), g.y()), 3.8 * s, n, kRail, 20);
    }
    build_panel_box(p, s, mesh);
  }
}

void annotate_accuracy(Image& image, TextPainter& text, const Robot& robot, const AccuracyPicture& picture,
                       const AccuracyLayout& layout) {
  const double s = layout.scale;
  const auto px = [s](double v) { return static_cast<int>(std::lround(v * s)); };
  const auto fitted = [&](const std::string& line, TextStyle style, int smallest, double room) {
    while (style.size > smallest && text.width(line, style) > room) --style.size;
    return style;
  };
  const double base_title = picture_layout(image.width, image.height).title_height;
  text.draw(image, 16 * s, base_title * 0.70, picture.title,
            fitted(picture.title, TextStyle{px(21), Weight::bold, kInk}, px(13), image.width - 32 * s));
  text.draw(image, 16 * s, base_title * 0.70 + 24 * s, picture.subtitle,
            fitted(picture.subtitle, TextStyle{px(14), Weight::regular, kInk}, px(10), image.width - 32 * s));

  const TextStyle panel_title{px(14), Weight::bold, kInk};
  const TextStyle rail{px(12), Weight::bold, Rgb{31, 90, 150}, 2};
  for (std::size_t k = 0; k < layout.panels.size(); ++k) {
    const SectionPanel& p = layout.panels[k];
    const AccuracySection& section = picture.sections[k];
    std::string title = "x\u2013y section at z = " + format_fixed(section.z, 0) + " mm";
    if (!section.values.empty()) {
      const auto [lo, hi] = std::minmax_element(section.values.begin(), section.values.end());
      title += ": " + short_number(*lo) + " to " + short_number(*hi) + " " + picture.unit;
    } else {
      title += " (empty)";
    }
    text.draw(image, 0.5 * (p.left + p.right), p.panel_top + 19 * s, title,
              fitted(title, panel_title, px(10), p.right - p.left + 40 * s), Align::centre);
    annotate_panel_axes(image, text, p, s, "x (mm)", "y (mm)");
    // Rail numbers outside the hexagon beside each rail, as in the certification picture.
    const double rail_cap = text.cap_height(rail.size, rail.weight);
    for (int i = 0; i < kLegs; ++i) {
      const Vector3& g = robot.rail_feet_W()[static_cast<std::size_t>(i)];
      const Eigen::Vector2d out = g.head<2>().normalized();
      const Eigen::Vector2d at = p.to_pixel(g.x(), g.y());
      text.draw(image, at.x() + out.x() * 13 * s, at.y() - out.y() * 13 * s + rail_cap / 2, std::to_string(i + 1), rail,
                Align::centre);
    }
  }

  draw_colour_bar(image, text, s,
                  {layout.bar_left, layout.bar_top, layout.bar_right, layout.bar_bottom, picture.scale,
                   picture.scale_label, picture.scale_clamped, 0.0});

  draw_caption_band(image, text, s, layout.caption_height, picture.caption);
}

}  // namespace hexaglide::render::detail
