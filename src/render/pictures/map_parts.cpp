// The parts of the pictures coloured by a ColourScale: the colour bar (the ramp, its ticks and
// labels) and the caption band.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "pictures/chart_colours.hpp"
#include "pictures/map_parts_detail.hpp"

namespace hexaglide::render::detail {

namespace {

/// Labels of a logarithmic colour bar: the powers of ten inside the scale times 1 to 9, or
/// times 1, 2, 5, or 1 alone, whichever gives at most eight.
std::vector<double> bar_ticks(const ColourScale& scale) {
  std::vector<double> ticks;
  for (const std::vector<double>& mantissas :
       {std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9}, std::vector<double>{1, 2, 5}, std::vector<double>{1}}) {
    ticks.clear();
    for (int e = static_cast<int>(std::floor(std::log10(scale.low))); e <= std::ceil(std::log10(scale.high)); ++e)
      for (double m : mantissas) {
        const double v = m * std::pow(10.0, e);
        if (v > scale.low && v < scale.high) ticks.push_back(v);
      }
    if (ticks.size() <= 8) break;
  }
  return ticks;
}

}  // namespace

std::string short_number(double v) {
  char text[32];
  if (!std::isfinite(v)) return "\u221e";
  if (v >= 1e5)
    std::snprintf(text, sizeof text, "%.1e", v);
  else if (v >= 100)
    std::snprintf(text, sizeof text, "%.0f", v);
  else if (v >= 10)
    std::snprintf(text, sizeof text, "%.1f", v);
  else
    std::snprintf(text, sizeof text, "%.2f", v);
  std::string s = text;
  // Trim "2.00" to "2", "35.0" to "35".
  if (s.find('.') != std::string::npos && s.find('e') == std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

double tick_spacing(double mm_per_pixel, double min_pixels) {
  for (double t : {25.0, 50.0, 100.0, 200.0, 250.0, 500.0, 1000.0, 2000.0, 5000.0})
    if (t / mm_per_pixel >= min_pixels) return t;
  return 10000.0;
}

void build_panel_box(const SectionPanel& p, double s, Mesh& mesh) {
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  const double w = 1.4 * s, h = w / 2;
  mesh.flat_line({p.left - h, p.top, 0}, {p.right + h, p.top, 0}, w, n, kAxis);
  mesh.flat_line({p.left - h, p.bottom, 0}, {p.right + h, p.bottom, 0}, w, n, kAxis);
  mesh.flat_line({p.left, p.top, 0}, {p.left, p.bottom, 0}, w, n, kAxis);
  mesh.flat_line({p.right, p.top, 0}, {p.right, p.bottom, 0}, w, n, kAxis);
}

void annotate_panel_axes(Image& image, TextPainter& text, const SectionPanel& p, double s, const std::string& u_name,
                         const std::string& v_name) {
  const auto px = [s](double v) { return static_cast<int>(std::lround(v * s)); };
  const TextStyle tick{px(13), Weight::regular, Rgb{50, 54, 62}, 2};
  const TextStyle name{px(13), Weight::regular, kInk};
  const double cap = text.cap_height(tick.size, tick.weight);
  for (double u = std::ceil(p.u0 / p.tick) * p.tick; u <= p.u1(); u += p.tick)
    text.draw(image, p.to_pixel(u, 0).x(), p.bottom + 8 * s + cap, format_fixed(u, 0), tick, Align::centre);
  double widest = 0;
  for (double v = std::ceil(p.v0 / p.tick) * p.tick; v <= p.v1(); v += p.tick) {
    const std::string label = format_fixed(v, 0);
    text.draw(image, p.left - 8 * s, p.to_pixel(0, v).y() + cap / 2, label, tick, Align::right);
    widest = std::max(widest, text.width(label, tick));
  }
  text.draw(image, 0.5 * (p.left + p.right), p.bottom + 30 * s, u_name, name, Align::centre);
  text.draw_vertical_centred(image, p.left - 12 * s - widest, 0.5 * (p.top + p.bottom), v_name, name);
}

void draw_colour_bar(Image& image, TextPainter& text, double s, const ColourBar& bar) {
  const auto px = [s](double v) { return static_cast<int>(std::lround(v * s)); };
  const auto ix = [](double v) { return static_cast<int>(std::lround(v)); };
  const ColourScale& scale = bar.scale;
  for (int y = ix(bar.top); y < ix(bar.bottom); ++y) {
    const double t = (bar.bottom - (y + 0.5)) / (bar.bottom - bar.top);
    fill_rect(image, ix(bar.left), y, ix(bar.right), y + 1, ColourScale::at(t));
  }
  const Rgb frame{120, 124, 132};
  fill_rect(image, ix(bar.left) - 1, ix(bar.top) - 1, ix(bar.right) + 1, ix(bar.top), frame);
  fill_rect(image, ix(bar.left) - 1, ix(bar.bottom), ix(bar.right) + 1, ix(bar.bottom) + 1, frame);
  fill_rect(image, ix(bar.left) - 1, ix(bar.top), ix(bar.left), ix(bar.bottom), frame);
  fill_rect(image, ix(bar.right), ix(bar.top), ix(bar.right) + 1, ix(bar.bottom), frame);
  const TextStyle tick{px(13), Weight::regular, Rgb{50, 54, 62}, 2};
  const double cap = text.cap_height(tick.size, tick.weight);
  const auto bar_y = [&](double v) { return bar.bottom - scale.position(v) * (bar.bottom - bar.top); };
  double widest = 0;
  for (double v : bar_ticks(scale)) {
    const double y = bar_y(v);
    fill_rect(image, ix(bar.left - 5 * s), ix(y - 0.6 * s), ix(bar.left), ix(y + 0.6 * s), kAxis);
    // Clear of the bold end labels above and below the bar.
    if (y - bar.top < 16 * s || bar.bottom - y < 16 * s) continue;
    const std::string label = short_number(v);
    text.draw(image, bar.left - 8 * s, y + cap / 2, label, tick, Align::right);
    widest = std::max(widest, text.width(label, tick));
  }
  // The ends: the lowest value, and the highest (with a "at least" when values above it were
  // clamped to its colour).
  const TextStyle end{px(13), Weight::bold, kInk, 2};
  text.draw(image, bar.right, bar.bottom + 16 * s, short_number(scale.low), end, Align::right);
  text.draw(image, bar.right, bar.top - 7 * s, (bar.clamped ? "≥ " : "") + short_number(scale.high), end, Align::right);
  if (bar.mark > scale.low && bar.mark < scale.high) {
    const double y = bar_y(bar.mark);
    fill_rect(image, ix(bar.left - 3 * s), ix(y - 1.0 * s), ix(bar.right + 3 * s), ix(y + 1.0 * s), kInk);
  }
  text.draw_vertical_centred(image, bar.left - 24 * s - widest, 0.5 * (bar.top + bar.bottom), bar.label,
                             TextStyle{px(14), Weight::regular, kInk, 2});
}

void draw_caption_band(Image& image, TextPainter& text, double s, int height, const std::array<std::string, 2>& lines) {
  const int y0 = image.height - height;
  fill_rect(image, 0, y0, image.width, image.height, Rgb{246, 247, 249});
  fill_rect(image, 0, y0, image.width, y0 + std::max(1, static_cast<int>(std::lround(s))), Rgb{210, 213, 220});
  TextStyle line{static_cast<int>(std::lround(15 * s)), Weight::regular, kInk};
  for (const std::string& c : lines)
    while (line.size > static_cast<int>(std::lround(10 * s)) && text.width(c, line) > image.width - 32 * s) --line.size;
  text.draw(image, 16 * s, y0 + 25 * s, lines[0], line);
  text.draw(image, 16 * s, y0 + 53 * s, lines[1], line);
}

}  // namespace hexaglide::render::detail
