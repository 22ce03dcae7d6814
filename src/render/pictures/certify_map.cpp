// The certification picture: boxes of the branch and bound on the (x, y) plane (certify.png).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "gl/scene_detail.hpp"
#include "pictures/certify_map_detail.hpp"
#include "pictures/plot_detail.hpp"

namespace hexaglide::render::detail {

namespace {

using V3 = Eigen::Vector3d;

struct VerdictStyle {
  Rgb fill;
  Rgb edge;
  const char* name;
};

/// Colours by verdict (TileVerdict order): outside grey, certified green, unexamined pale
/// yellow, undecided orange, witness red.
VerdictStyle style_of(TileVerdict v) {
  switch (v) {
    case TileVerdict::outside: return {{222, 224, 228}, {200, 203, 209}, "outside the workspace (pruned)"};
    case TileVerdict::certified: return {{120, 196, 120}, {76, 150, 80}, "certified (no singularity)"};
    case TileVerdict::unexamined: return {{246, 228, 150}, {214, 190, 96}, "not examined (search stopped)"};
    case TileVerdict::undecided: return {{245, 150, 50}, {200, 110, 20}, "undecided"};
    case TileVerdict::witness: return {{214, 39, 40}, {150, 20, 20}, "holds the witness"};
  }
  return {{0, 0, 0}, {0, 0, 0}, ""};
}

constexpr std::array<TileVerdict, 5> kVerdicts = {TileVerdict::certified, TileVerdict::outside, TileVerdict::unexamined,
                                                  TileVerdict::undecided, TileVerdict::witness};

const Rgb kHexagon{40, 44, 52};
const Rgb kRail{31, 119, 180};
const Rgb kRegion{60, 64, 72};
const Rgb kWitness{190, 0, 30};

V3 at(const PlotFrame& f, double x, double y) { return {f.x_pixel(x), f.y_pixel(y), 0.0}; }

/// Legend width in pixels at scale s (text measured once the painter exists: an estimate here).
double legend_room(double s) { return 250.0 * s; }

}  // namespace

CertifyMapLayout certify_map_layout(const Robot& robot, const CertifyMap& map, int width, int height) {
  CertifyMapLayout l;
  // The title is drawn with the subtitle (annotate_certify_map), not by the plot.
  l.plot.x_label = "x (mm)";
  l.plot.y_label = "y (mm)";
  // An invisible series spanning the hexagon and the region sets the axes' ranges.
  Series span;
  span.markers = false;
  double x0 = map.region.x.lower, x1 = map.region.x.upper, y0 = map.region.y.lower, y1 = map.region.y.upper;
  for (const Vector3& v : robot.base_vertices_W()) {
    x0 = std::min(x0, v.x());
    x1 = std::max(x1, v.x());
    y0 = std::min(y0, v.y());
    y1 = std::max(y1, v.y());
  }
  span.x = {x0, x1};
  span.y = {y0, y1};
  l.plot.series.push_back(span);
  l.frame = make_plot_frame(l.plot, width, height);
  PlotFrame& f = l.frame;
  const double s = picture_layout(width, height).scale;
  f.top += 22 * s;  // the subtitle's line
  f.right = std::max(f.left + 64.0, f.right - legend_room(s));
  // The same millimetres per pixel on both axes: the box shrinks about its centre.
  const double sx = (f.right - f.left) / (f.x_max - f.x_min), sy = (f.bottom - f.top) / (f.y_max - f.y_min);
  if (sx > sy) {
    const double w = sy * (f.x_max - f.x_min), c = 0.5 * (f.left + f.right);
    f.left = c - w / 2;
    f.right = c + w / 2;
  } else {
    const double h = sx * (f.y_max - f.y_min), c = 0.5 * (f.top + f.bottom);
    f.top = c - h / 2;
    f.bottom = c + h / 2;
  }
  return l;
}

void build_certify_mesh(const Robot& robot, const CertifyMap& map, const PlotFrame& f, Mesh& mesh) {
  const double s = picture_layout(f.width, f.height).scale;
  const V3 n = V3::UnitZ();
  // Tiles, best verdicts first so that the worst lie on top; an outline where there is room.
  for (const CertifyTile& t : map.tiles) {
    const VerdictStyle st = style_of(t.verdict);
    const V3 a = at(f, t.x.lower, t.y.lower), b = at(f, t.x.upper, t.y.lower), c = at(f, t.x.upper, t.y.upper),
             d = at(f, t.x.lower, t.y.upper);
    mesh.triangle(a, b, c, V3::Zero(), st.fill);
    mesh.triangle(a, c, d, V3::Zero(), st.fill);
    if (std::min(b.x() - a.x(), a.y() - d.y()) > 7.0 * s) {
      const double w = std::max(1.0, 0.8 * s);
      mesh.flat_line(a, b, w, n, st.edge);
      mesh.flat_line(b, c, w, n, st.edge);
      mesh.flat_line(c, d, w, n, st.edge);
      mesh.flat_line(d, a, w, n, st.edge);
    }
  }
  // The region searched, dashed.
  const Range& rx = map.region.x;
  const Range& ry = map.region.y;
  const std::array<V3, 4> corners{at(f, rx.lower, ry.lower), at(f, rx.upper, ry.lower), at(f, rx.upper, ry.upper),
                                  at(f, rx.lower, ry.upper)};
  for (int k = 0; k < 4; ++k) {
    const V3 p = corners[k], q = corners[(k + 1) % 4];
    const double length = (q - p).norm(), dash = 9.0 * s;
    for (double t = 0.0; t < length; t += 2.0 * dash)
      mesh.flat_line(p + (q - p) * (t / length), p + (q - p) * (std::min(length, t + dash) / length), 1.6 * s, n,
                     kRegion);
  }
  // The base hexagon and the rails.
  const auto& v = robot.base_vertices_W();
  for (int k = 0; k < kLegs; ++k)
    mesh.flat_line(at(f, v[k].x(), v[k].y()), at(f, v[(k + 1) % kLegs].x(), v[(k + 1) % kLegs].y()), 2.4 * s, n,
                   kHexagon);
  for (int k = 0; k < kLegs; ++k) mesh.flat_disc(at(f, v[k].x(), v[k].y()), 1.2 * s, n, kHexagon, 12);
  for (const Vector3& g : robot.rail_feet_W()) {
    mesh.flat_disc(at(f, g.x(), g.y()), 6.5 * s, n, Rgb{255, 255, 255}, 24);
    mesh.flat_disc(at(f, g.x(), g.y()), 5.0 * s, n, kRail, 24);
  }
  // A tilted rail (docs/model.md "The machine as built") seen from above: its foot's disc and a
  // line to where its top stands.
  for (const Leg& leg : robot.legs()) {
    const Vector3 top = leg.rail_point_W + robot.parameters().rail_length * leg.rail_direction_W;
    if (top.x() == leg.rail_point_W.x() && top.y() == leg.rail_point_W.y()) continue;
    mesh.flat_line(at(f, leg.rail_point_W.x(), leg.rail_point_W.y()), at(f, top.x(), top.y()), 2.4 * s, n, kRail);
  }
  // The witness: a red ring with a cross.
  if (map.witness_xy) {
    const V3 c = at(f, map.witness_xy->x(), map.witness_xy->y());
    const double r = 9.0 * s;
    mesh.flat_disc(c, r + 2.0 * s, n, Rgb{255, 255, 255}, 32);
    mesh.flat_disc(c, r, n, kWitness, 32);
    mesh.flat_disc(c, r - 2.6 * s, n, Rgb{255, 255, 255}, 32);
    mesh.flat_line(c + V3(-r, 0, 0), c + V3(r, 0, 0), 1.8 * s, n, kWitness);
    mesh.flat_line(c + V3(0, -r, 0), c + V3(0, r, 0), 1.8 * s, n, kWitness);
  }
}

void annotate_certify_map(Image& image, TextPainter& text, const Robot& robot, const CertifyMap& map,
                          const PlotFrame& f) {
  const double s = picture_layout(f.width, f.height).scale;
  const auto px = [s](double v) { return static_cast<int>(std::lround(v * s)); };
  const auto ix = [](double v) { return static_cast<int>(std::lround(v)); };
  const Rgb ink{25, 27, 32};
  // Title and subtitle centred on the picture, in smaller type when they would not fit.
  const auto centred = [&](const std::string& line, double baseline, TextStyle style, int smallest) {
    while (style.size > smallest && text.width(line, style) > image.width - 24 * s) --style.size;
    text.draw(image, 0.5 * image.width, baseline, line, style, Align::centre);
  };
  if (!map.title.empty()) centred(map.title, 30 * s, TextStyle{px(19), Weight::bold, ink}, px(12));
  if (!map.subtitle.empty()) centred(map.subtitle, 54 * s, TextStyle{px(14), Weight::regular, ink}, px(10));
  // Rail numbers, outside the hexagon beside each rail.
  const TextStyle rail{px(13), Weight::bold, Rgb{31, 90, 150}, 2};
  const double cap = text.cap_height(rail.size, rail.weight);
  for (int i = 0; i < kLegs; ++i) {
    const Vector3& g = robot.rail_feet_W()[i];
    const Eigen::Vector2d out = Eigen::Vector2d(g.x(), g.y()).normalized();
    text.draw(image, f.x_pixel(g.x()) + out.x() * 17 * s, f.y_pixel(g.y()) - out.y() * 17 * s + cap / 2,
              std::to_string(i + 1), rail, Align::centre);
  }
  if (map.witness_xy)
    text.draw(image, f.x_pixel(map.witness_xy->x()) + 13 * s, f.y_pixel(map.witness_xy->y()) - 11 * s,
              map.witness_label, TextStyle{px(14), Weight::bold, kWitness, 2});

  // Legend on the right: a swatch per verdict present, then the rails and the region.
  bool present[5] = {};
  for (const CertifyTile& t : map.tiles) present[static_cast<int>(t.verdict)] = true;
  const TextStyle entry{px(14), Weight::regular, ink};
  const double row = 24 * s, box = 14 * s;
  const double x0 = f.right + 24 * s;
  double y = f.top + 8 * s;
  text.draw(image, x0, y + text.cap_height(px(15), Weight::bold), "Boxes (x, y projection)",
            TextStyle{px(15), Weight::bold, ink});
  y += row;
  for (TileVerdict v : kVerdicts) {
    if (!present[static_cast<int>(v)]) continue;
    const VerdictStyle st = style_of(v);
    fill_rect(image, ix(x0) - 1, ix(y) - 1, ix(x0 + box) + 1, ix(y + box) + 1, st.edge);
    fill_rect(image, ix(x0), ix(y), ix(x0 + box), ix(y + box), st.fill);
    text.draw(image, x0 + box + 8 * s, y + box / 2 + text.cap_height(entry.size, entry.weight) / 2, st.name, entry);
    y += row;
  }
  y += 0.4 * row;
  fill_disc(image, x0 + box / 2, y + box / 2, 5.0 * s, kRail);
  text.draw(image, x0 + box + 8 * s, y + box / 2 + text.cap_height(entry.size, entry.weight) / 2, "rail", entry);
  y += row;
  fill_rect(image, ix(x0), ix(y + box / 2 - 1.2 * s), ix(x0 + box), ix(y + box / 2 + 1.2 * s), kHexagon);
  text.draw(image, x0 + box + 8 * s, y + box / 2 + text.cap_height(entry.size, entry.weight) / 2, "base hexagon",
            entry);
  y += row;
  fill_rect(image, ix(x0), ix(y + box / 2 - 0.8 * s), ix(x0 + box * 0.4), ix(y + box / 2 + 0.8 * s), kRegion);
  fill_rect(image, ix(x0 + box * 0.6), ix(y + box / 2 - 0.8 * s), ix(x0 + box), ix(y + box / 2 + 0.8 * s), kRegion);
  text.draw(image, x0 + box + 8 * s, y + box / 2 + text.cap_height(entry.size, entry.weight) / 2, "region searched",
            entry);
  if (map.witness_xy) {
    y += row;
    fill_disc(image, x0 + box / 2, y + box / 2, 7.0 * s, kWitness);
    fill_disc(image, x0 + box / 2, y + box / 2, 4.6 * s, Rgb{255, 255, 255});
    text.draw(image, x0 + box + 8 * s, y + box / 2 + text.cap_height(entry.size, entry.weight) / 2, map.witness_legend,
              entry);
  }
}

}  // namespace hexaglide::render::detail
