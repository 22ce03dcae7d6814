#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "gl/scene_detail.hpp"
#include "pictures/chart_colours.hpp"
#include "pictures/plot_detail.hpp"

namespace hexaglide::render {

const std::vector<Rgb>& plot_colours() {
  static const std::vector<Rgb> colours = {{31, 119, 180}, {214, 39, 40},   {44, 160, 44},
                                           {255, 127, 14}, {148, 103, 189}, {140, 86, 75}};
  return colours;
}

Eigen::Vector2d PlotFrame::to_pixel(double x, double y) const {
  return {x_pixel(x), y_pixel(log_y ? std::log10(y) : y)};
}

namespace {

bool usable(const Plot& plot, double x, double y) {
  return std::isfinite(x) && std::isfinite(y) && (!plot.log_y || y > 0.0);
}

}  // namespace

std::vector<double> detail::nice_ticks(double& lo, double& hi, int target) {
  if (!(hi > lo)) {
    const double pad = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  lo = std::floor(lo / step + 1e-9) * step;
  hi = std::ceil(hi / step - 1e-9) * step;
  std::vector<double> ticks;
  for (double t = lo; t <= hi + step * 1e-6; t += step) ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return ticks;
}

PlotFrame make_plot_frame(const Plot& plot, int width, int height) {
  PlotFrame f;
  f.width = width;
  f.height = height;
  f.log_y = plot.log_y;
  const double s = detail::picture_layout(width, height).scale;
  f.left = 96 * s;
  // Beside the box: room for the legend's longest name (at most about 8.2 px a character at
  // the legend's 14 px).
  std::size_t longest = 0;
  for (const Series& series : plot.series) longest = std::max(longest, series.name.size());
  f.right = width - (plot.legend == Plot::Corner::outside_right ? 66.0 + 8.2 * static_cast<double>(longest) : 34.0) * s;
  f.top = 58 * s;
  f.bottom = height - 70 * s;

  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Series& series : plot.series) {
    if (series.x.size() != series.y.size())
      throw std::invalid_argument("plot series '" + series.name + "': " + std::to_string(series.x.size()) +
                                  " x values but " + std::to_string(series.y.size()) + " y values");
    for (std::size_t k = 0; k < series.x.size(); ++k) {
      if (!usable(plot, series.x[k], series.y[k])) continue;
      const double v = plot.log_y ? std::log10(series.y[k]) : series.y[k];
      x0 = std::min(x0, series.x[k]);
      x1 = std::max(x1, series.x[k]);
      y0 = std::min(y0, v);
      y1 = std::max(y1, v);
    }
  }
  if (!std::isfinite(x0)) {  // no data: an empty unit frame
    x0 = 0;
    x1 = 1;
    y0 = 0;
    y1 = 1;
  }
  const double data_x_low = x0, data_x_high = x1;
  f.x_ticks = detail::nice_ticks(x0, x1, 8);
  f.x_min = x0;
  f.x_max = x1;
  if (plot.log_y) {
    double lo = std::floor(y0), hi = std::ceil(y1);
    if (hi <= lo) {
      lo -= 1;
      hi += 1;
    }
    f.y_min = lo;
    f.y_max = hi;
    const int decades = static_cast<int>(hi - lo);
    const int every = std::max(1, static_cast<int>(std::ceil(decades / 16.0)));
    for (int d = static_cast<int>(lo); d <= static_cast<int>(hi); ++d)
      if ((d - static_cast<int>(lo)) % every == 0) f.y_ticks.push_back(d);
    if (decades <= 8)
      for (int d = static_cast<int>(lo); d < static_cast<int>(hi); ++d)
        for (int m = 2; m <= 9; ++m) f.y_minor_ticks.push_back(d + std::log10(m));
  } else {
    const double data_low = y0, data_high = y1;
    f.y_ticks = detail::nice_ticks(y0, y1, 6);
    f.y_min = y0;
    f.y_max = y1;
    if (plot.margin) {
      const double pad = 0.04 * (f.y_max - f.y_min);
      if (data_low - f.y_min < pad) f.y_min -= pad;
      if (f.y_max - data_high < pad) f.y_max += pad;
    }
  }
  if (plot.margin) {
    const double pad = 0.04 * (f.x_max - f.x_min);
    if (data_x_low - f.x_min < pad) f.x_min -= pad;
    if (f.x_max - data_x_high < pad) f.x_max += pad;
  }
  return f;
}

namespace detail {

namespace {

const Rgb kMinorGrid{240, 242, 245};

Rgb series_colour(const Plot& plot, std::size_t k) {
  return plot.series[k].colour.value_or(plot_colours()[k % plot_colours().size()]);
}

using V3 = Eigen::Vector3d;

}  // namespace

void build_plot_mesh(const Plot& plot, const PlotFrame& f, Mesh& frame_mesh, Mesh& curves) {
  const double s = picture_layout(f.width, f.height).scale;
  const V3 n = V3::UnitZ();

  for (const Band& band : plot.bands) {
    const auto row = [&](double y) {
      const double v = f.log_y ? (y > 0.0 ? std::log10(y) : f.y_min) : y;
      return std::clamp(f.y_pixel(std::clamp(v, f.y_min, f.y_max)), f.top, f.bottom);
    };
    const double y0 = row(band.from), y1 = row(band.to);
    if (std::abs(y1 - y0) < 0.5) continue;
    const double middle = 0.5 * (y0 + y1);
    frame_mesh.flat_line(pixel_vertex(f.left, middle), pixel_vertex(f.right, middle), std::abs(y1 - y0), n,
                         band.colour);
  }

  for (double v : f.y_minor_ticks) {
    const double y = f.y_pixel(v);
    frame_mesh.flat_line(pixel_vertex(f.left, y), pixel_vertex(f.right, y), 1.0 * s, n, kMinorGrid);
  }
  for (double v : f.y_ticks) {
    const double y = f.y_pixel(v);
    frame_mesh.flat_line(pixel_vertex(f.left, y), pixel_vertex(f.right, y), 1.2 * s, n, kGrid);
    frame_mesh.flat_line(pixel_vertex(f.left - 6 * s, y), pixel_vertex(f.left, y), 1.5 * s, n, kAxis);
  }
  for (double v : f.y_minor_ticks) {
    const double y = f.y_pixel(v);
    frame_mesh.flat_line(pixel_vertex(f.left - 3.5 * s, y), pixel_vertex(f.left, y), 1.2 * s, n, kAxis);
  }
  for (double x : f.x_ticks) {
    const double px = f.x_pixel(x);
    frame_mesh.flat_line(pixel_vertex(px, f.top), pixel_vertex(px, f.bottom), 1.2 * s, n, kGrid);
    frame_mesh.flat_line(pixel_vertex(px, f.bottom), pixel_vertex(px, f.bottom + 6 * s), 1.5 * s, n, kAxis);
  }
  for (const Plot::Mark& mark : plot.x_marks) {
    if (!(mark.x >= f.x_min && mark.x <= f.x_max)) continue;
    const double px = f.x_pixel(mark.x), dash = 5 * s;
    for (double y = f.top; y < f.bottom; y += 2 * dash)
      frame_mesh.flat_line(pixel_vertex(px, y), pixel_vertex(px, std::min(f.bottom, y + dash)), 1.5 * s, n, kMuted);
  }
  // The box, its corners closed.
  const double w = 1.5 * s, h = w / 2;
  frame_mesh.flat_line(pixel_vertex(f.left - h, f.top), pixel_vertex(f.right + h, f.top), w, n, kAxis);
  frame_mesh.flat_line(pixel_vertex(f.left - h, f.bottom), pixel_vertex(f.right + h, f.bottom), w, n, kAxis);
  frame_mesh.flat_line(pixel_vertex(f.left, f.top), pixel_vertex(f.left, f.bottom), w, n, kAxis);
  frame_mesh.flat_line(pixel_vertex(f.right, f.top), pixel_vertex(f.right, f.bottom), w, n, kAxis);

  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const Series& series = plot.series[k];
    const Rgb colour = series_colour(plot, k);
    const double width = std::max(2.0, 2.6 * s) * series.width;
    bool have_previous = false;
    Eigen::Vector2d previous;
    for (std::size_t j = 0; j < series.x.size(); ++j) {
      if (!usable(plot, series.x[j], series.y[j])) {
        have_previous = false;
        continue;
      }
      const Eigen::Vector2d p = f.to_pixel(series.x[j], series.y[j]);
      if (series.line) {
        if (have_previous)
          curves.flat_line(pixel_vertex(previous.x(), previous.y()), pixel_vertex(p.x(), p.y()), width, n, colour);
        curves.flat_disc(pixel_vertex(p.x(), p.y()), width / 2, n, colour, 12);  // round joins
      }
      if (series.markers) {
        curves.flat_disc(pixel_vertex(p.x(), p.y()), 5.2 * s, n, Rgb{255, 255, 255}, 24);
        curves.flat_disc(pixel_vertex(p.x(), p.y()), 4.0 * s, n, colour, 24);
      }
      previous = p;
      have_previous = true;
    }
  }
}

std::string tick_label(double v, double step) {
  int decimals = 0;
  if (step > 0) decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 8);
  return format_fixed(v, decimals);
}

namespace {

std::string decade_label(int d) {
  if (d == 0) return "1";
  if (d == 1) return "10";
  std::string e = std::to_string(std::abs(d));
  return "10^{" + std::string(d < 0 ? "\u2212" : "") + e + "}";
}

}  // namespace

namespace {

/// The inside corner whose legend box (w x h pixels, 12 px in from the box) covers the fewest
/// samples of the curves (their points and the lines between them, every 3 px) and of the
/// marks (their lines, their labels beside them). Ties go to the
/// first of top right, top left, bottom left, bottom right.
Plot::Corner clearest_corner(const Plot& plot, const PlotFrame& f, double w, double h, double s) {
  const Plot::Corner corners[4] = {Plot::Corner::top_right, Plot::Corner::top_left, Plot::Corner::bottom_left,
                                   Plot::Corner::bottom_right};
  int covered[4] = {0, 0, 0, 0};
  const auto count = [&](const Eigen::Vector2d& p) {
    for (int c = 0; c < 4; ++c) {
      const bool left = c == 1 || c == 2, bottom = c == 2 || c == 3;
      const double x0 = left ? f.left + 12 * s : f.right - 12 * s - w,
                   y0 = bottom ? f.bottom - 12 * s - h : f.top + 12 * s;
      if (p.x() >= x0 && p.x() <= x0 + w && p.y() >= y0 && p.y() <= y0 + h) ++covered[c];
    }
  };
  // The marks' lines and labels too.
  for (const Plot::Mark& mark : plot.x_marks) {
    if (!(mark.x >= f.x_min && mark.x <= f.x_max)) continue;
    const double x = f.x_pixel(mark.x);
    for (double y = f.top; y <= f.bottom; y += 3.0 * s) count(Eigen::Vector2d(x, y));
    // The label (text the legend must not hide): its whole area.
    for (double y = f.top; y <= f.top + 18 * s; y += 3.0 * s)
      for (double dx = 0; dx <= 34 * s; dx += 3.0 * s) count(Eigen::Vector2d(x + 4 * s + dx, y));
  }
  for (const Series& series : plot.series) {
    std::optional<Eigen::Vector2d> previous;
    for (std::size_t k = 0; k < series.x.size(); ++k) {
      if (!usable(plot, series.x[k], series.y[k])) {
        previous.reset();
        continue;
      }
      const Eigen::Vector2d p = f.to_pixel(series.x[k], series.y[k]);
      if (previous && series.line) {
        const int steps = std::max(1, static_cast<int>(((p - *previous).norm()) / (3.0 * s)));
        for (int j = 1; j < steps; ++j) count(*previous + (p - *previous) * (static_cast<double>(j) / steps));
      }
      count(p);
      previous = p;
    }
  }
  return corners[std::min_element(covered, covered + 4) - covered];
}

}  // namespace

void annotate_plot(Image& image, TextPainter& text, const Plot& plot, const PlotFrame& f) {
  const double s = picture_layout(f.width, f.height).scale;
  const auto px = [s](double v) { return static_cast<int>(std::lround(v * s)); };
  const Rgb ink{25, 27, 32};
  const TextStyle tick{px(14), Weight::regular, Rgb{50, 54, 62}};
  const double cap = text.cap_height(tick.size, tick.weight);

  const double x_step = f.x_ticks.size() > 1 ? f.x_ticks[1] - f.x_ticks[0] : 0.0;
  for (double x : f.x_ticks)
    text.draw(image, f.x_pixel(x), f.bottom + 10 * s + cap, tick_label(x, x_step), tick, Align::centre);
  const double y_step = f.y_ticks.size() > 1 ? f.y_ticks[1] - f.y_ticks[0] : 0.0;
  double widest = 0;
  for (double v : f.y_ticks) {
    const std::string label = f.log_y ? decade_label(static_cast<int>(std::lround(v))) : tick_label(v, y_step);
    const double y = f.y_pixel(v);
    text.draw(image, f.left - 10 * s, y + cap / 2.0, label, tick, Align::right);
    widest = std::max(widest, text.width(label, tick));
  }

  const TextStyle label{px(16), Weight::regular, ink};
  if (!plot.x_label.empty())
    text.draw(image, 0.5 * (f.left + f.right), f.height - 18 * s, plot.x_label, label, Align::centre);
  if (!plot.y_label.empty())
    text.draw_vertical_centred(image, std::max(20 * s, f.left - 10 * s - widest - 12 * s), 0.5 * (f.top + f.bottom),
                               plot.y_label, label);
  for (const Plot::Mark& mark : plot.x_marks)
    if (mark.x >= f.x_min && mark.x <= f.x_max)
      text.draw(image, f.x_pixel(mark.x) + 4 * s, f.top + 14 * s, mark.label,
                TextStyle{px(12), Weight::bold, kMuted, 2});
  // The title, and after it the key when the names go there.
  std::vector<std::size_t> named;
  for (std::size_t k = 0; k < plot.series.size(); ++k)
    if (!plot.series[k].name.empty()) named.push_back(k);
  // The title (and its key) no wider than the box: a smaller type for a long one, down to 12 px.
  TextStyle title_style{px(19), Weight::bold, ink};
  const bool keyed = plot.key_in_title && !named.empty();
  const auto title_width = [&] {
    double width = text.width(plot.title, title_style);
    if (keyed)
      for (const std::size_t k : named) width += text.width(" " + plot.series[k].name, title_style);
    return width;
  };
  while (title_style.size > px(12) && title_width() > f.right - f.left + 16 * s) --title_style.size;
  if (keyed) {
    const double width = title_width();
    double x = 0.5 * (f.left + f.right) - 0.5 * width;
    text.draw(image, x, f.top - 20 * s, plot.title, title_style);
    x += text.width(plot.title, title_style);
    for (const std::size_t k : named) {
      const std::string name = " " + plot.series[k].name;
      text.draw(image, x, f.top - 20 * s, name, TextStyle{title_style.size, Weight::bold, series_colour(plot, k)});
      x += text.width(name, title_style);
    }
    return;
  }
  if (!plot.title.empty())
    text.draw(image, 0.5 * (f.left + f.right), f.top - 20 * s, plot.title, title_style, Align::centre);

  // The legend in its corner of the box, or beside it.
  if (named.empty()) return;
  const TextStyle entry{px(14), Weight::regular, ink};
  double widest_name = 0;
  for (std::size_t k : named) widest_name = std::max(widest_name, text.width(plot.series[k].name, entry));
  const double row = 22 * s, sample = 30 * s, pad = 10 * s;
  const double w = pad + sample + 8 * s + widest_name + pad;
  const double h = pad * 0.8 + row * named.size() + pad * 0.4;
  const Plot::Corner corner = plot.legend == Plot::Corner::clearest ? clearest_corner(plot, f, w, h, s) : plot.legend;
  const bool left = corner == Plot::Corner::top_left || corner == Plot::Corner::bottom_left;
  const bool bottom = corner == Plot::Corner::bottom_left || corner == Plot::Corner::bottom_right;
  const bool outside = corner == Plot::Corner::outside_right;
  const double x0 = outside ? f.right + 14 * s : left ? f.left + 12 * s : f.right - 12 * s - w, x1 = x0 + w;
  const double y0 = bottom ? f.bottom - 12 * s - h : f.top + (outside ? 0.0 : 12 * s);
  const auto ix = [](double v) { return static_cast<int>(std::lround(v)); };
  fill_rect(image, ix(x0) - 1, ix(y0) - 1, ix(x1) + 1, ix(y0 + h) + 1, Rgb{200, 204, 212});
  fill_rect(image, ix(x0), ix(y0), ix(x1), ix(y0 + h), Rgb{255, 255, 255}, 0.94);
  for (std::size_t r = 0; r < named.size(); ++r) {
    const std::size_t k = named[r];
    const Rgb colour = series_colour(plot, k);
    const double yc = y0 + pad * 0.8 + row * (r + 0.5);
    if (plot.series[k].line) {
      const double half = 1.3 * s * std::max(1.0, plot.series[k].width);
      fill_rect(image, ix(x0 + pad), ix(yc - half), ix(x0 + pad + sample), ix(yc + half), colour);
    }
    if (plot.series[k].markers) fill_disc(image, x0 + pad + sample / 2, yc, 4.0 * s, colour);
    text.draw(image, x0 + pad + sample + 8 * s, yc + cap / 2.0, plot.series[k].name, entry);
  }
}

}  // namespace detail
}  // namespace hexaglide::render
