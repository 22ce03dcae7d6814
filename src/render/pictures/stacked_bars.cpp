// Stacked bars beside a line plot (stacked_bars.hpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gl/scene_detail.hpp"
#include "pictures/chart_colours.hpp"
#include "pictures/plot_detail.hpp"
#include "pictures/stacked_bars_detail.hpp"

namespace hexaglide::render::detail {
namespace {

int ix(double v) { return static_cast<int>(std::lround(v)); }

}  // namespace

PlotFrame plot_beside_bars_frame(const PlotBesideBars& figure, int width, int height) {
  for (const BarComponent& c : figure.bars.components)
    if (c.values.size() != figure.bars.groups.size())
      throw std::invalid_argument("bar component '" + c.name + "': " + std::to_string(c.values.size()) +
                                  " values for " + std::to_string(figure.bars.groups.size()) + " groups");
  PlotFrame f = make_plot_frame(figure.plot, width, height);
  f.right = 0.56 * width;
  return f;
}

void draw_stacked_bars(Image& image, TextPainter& text, const StackedBars& bars, const PlotFrame& plot) {
  const double s = picture_layout(image.width, image.height).scale;
  const auto px = [s](double v) { return static_cast<int>(std::lround(v * s)); };
  const TextStyle tick{px(14), Weight::regular, Rgb{50, 54, 62}};
  const TextStyle entry{px(14), Weight::regular, kInk};
  const double cap = text.cap_height(tick.size, tick.weight);
  const double left = plot.right + 104 * s, right = image.width - 24 * s;
  // The legend above the bars, one row per component.
  const double row = 21 * s, legend_top = plot.top + 6 * s;
  const double top = legend_top + row * static_cast<double>(bars.components.size()) + 14 * s, bottom = plot.bottom;

  double lo = 0.0, hi = 0.0;
  const std::size_t n = bars.groups.size();
  for (std::size_t g = 0; g < n; ++g) {
    double up = 0.0, down = 0.0;
    for (const BarComponent& c : bars.components) (c.values[g] >= 0.0 ? up : down) += c.values[g];
    hi = std::max(hi, up);
    lo = std::min(lo, down);
  }
  const std::vector<double> ticks = nice_ticks(lo, hi, 5);
  const auto y_of = [&](double v) { return bottom - (v - lo) / (hi - lo) * (bottom - top); };

  double widest = 0.0;
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 0.0;
  for (const double v : ticks) {
    const double y = y_of(v);
    fill_rect(image, ix(left), ix(y - 0.6 * s), ix(right), ix(y + 0.6 * s) + 1, v == 0.0 ? kAxis : kGrid);
    fill_rect(image, ix(left - 6 * s), ix(y - 0.75 * s), ix(left), ix(y + 0.75 * s) + 1, kAxis);
    const std::string label = tick_label(v, step);
    text.draw(image, left - 10 * s, y + cap / 2.0, label, tick, Align::right);
    widest = std::max(widest, text.width(label, tick));
  }
  const double slot = (right - left) / static_cast<double>(std::max<std::size_t>(n, 1));
  for (std::size_t g = 0; g < n; ++g) {
    const double centre = left + slot * (static_cast<double>(g) + 0.5), half = 0.3 * slot;
    double up = 0.0, down = 0.0;
    for (const BarComponent& c : bars.components) {
      const double v = c.values[g];
      double& base = v >= 0.0 ? up : down;
      const double y0 = y_of(base), y1 = y_of(base + v);
      fill_rect(image, ix(centre - half), ix(std::min(y0, y1)), ix(centre + half), ix(std::max(y0, y1)), c.colour);
      base += v;
    }
    // The total: a black bar across, the value beside it.
    const double total = up + down, y = y_of(total);
    fill_rect(image, ix(centre - half - 4 * s), ix(y - 1.5 * s), ix(centre + half + 4 * s), ix(y + 1.5 * s), kInk);
    text.draw(image, centre, total < 0.0 ? std::min(y + 16 * s, bottom - 4 * s) : y - 6 * s, format_fixed(total, 1),
              TextStyle{px(12), Weight::bold, kInk, 2}, Align::centre);
    text.draw(image, centre, bottom + 10 * s + cap, bars.groups[g], tick, Align::centre);
    if (g < bars.group_notes.size())
      text.draw(image, centre, bottom + 25 * s + cap, bars.group_notes[g], TextStyle{px(11), Weight::regular, kAxis},
                Align::centre);
  }
  // The box.
  const int w = std::max(1, px(1.5));
  fill_rect(image, ix(left), ix(top), ix(right), ix(top) + w, kAxis);
  fill_rect(image, ix(left), ix(bottom), ix(right), ix(bottom) + w, kAxis);
  fill_rect(image, ix(left), ix(top), ix(left) + w, ix(bottom), kAxis);
  fill_rect(image, ix(right) - w, ix(top), ix(right), ix(bottom), kAxis);

  const TextStyle label{px(16), Weight::regular, kInk};
  if (!bars.x_label.empty())
    text.draw(image, 0.5 * (left + right), image.height - 18 * s, bars.x_label, label, Align::centre);
  if (!bars.y_label.empty())
    text.draw_vertical_centred(image, left - 10 * s - widest - 12 * s, 0.5 * (top + bottom), bars.y_label, label);
  if (!bars.title.empty())
    text.draw(image, 0.5 * (left + right), plot.top - 20 * s, bars.title, TextStyle{px(19), Weight::bold, kInk},
              Align::centre);
  for (std::size_t k = 0; k < bars.components.size(); ++k) {
    const double yc = legend_top + row * (static_cast<double>(k) + 0.5);
    fill_rect(image, ix(left), ix(yc - 6 * s), ix(left + 22 * s), ix(yc + 6 * s), bars.components[k].colour);
    text.draw(image, left + 30 * s, yc + cap / 2.0, bars.components[k].name, entry);
  }
}

}  // namespace hexaglide::render::detail
