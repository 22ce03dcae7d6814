// A plot beside a stack of panels (plot.hpp: PlotWithPanels), laid out from ordinary plots
// (plot_detail.hpp draws each part).
#include <algorithm>
#include <cmath>

#include "gl/scene_detail.hpp"
#include "pictures/plot_detail.hpp"
#include "pictures/plot_panels_detail.hpp"

namespace hexaglide::render::detail {
namespace {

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

PlotPanelsLayout layout_plot_with_panels(const PlotWithPanels& figure, int width, int height) {
  const double s = picture_layout(width, height).scale;
  PlotPanelsLayout layout;
  // The main plot on the left half; with equal scales the box takes the data's aspect.
  layout.main = make_plot_frame(figure.main, width, height);
  PlotFrame& p = layout.main;
  const double left = 96 * s, right = width / 2.0 - 28 * s, top = 58 * s, bottom = height - 70 * s;
  if (figure.equal_scales) {
    const double x_range = p.x_max - p.x_min, y_range = p.y_max - p.y_min;
    const double pixels = std::min((right - left) / x_range, (bottom - top) / y_range);
    const double w = x_range * pixels, h = y_range * pixels;
    const double x0 = left + ((right - left) - w) / 2, y0 = top + ((bottom - top) - h) / 2;
    place(p, x0, x0 + w, y0, y0 + h, s);
  } else {
    place(p, left, right, top, bottom, s);
  }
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

void build_plot_with_panels_mesh(const PlotWithPanels& figure, const PlotPanelsLayout& layout, Mesh& frames,
                                 Mesh& curves) {
  build_plot_mesh(figure.main, layout.main, frames, curves);
  for (std::size_t k = 0; k < figure.panels.size(); ++k)
    build_plot_mesh(figure.panels[k], layout.panels[k], frames, curves);
}

void annotate_plot_with_panels(Image& image, TextPainter& text, const PlotWithPanels& figure,
                               const PlotPanelsLayout& layout) {
  annotate_plot(image, text, figure.main, layout.main);
  for (std::size_t k = 0; k < figure.panels.size(); ++k) {
    Plot panel = figure.panels[k];
    // annotate_plot puts the x label at the picture's bottom: only the last panel's belongs there.
    if (k + 1 < figure.panels.size()) panel.x_label.clear();
    annotate_plot(image, text, panel, layout.panels[k]);
  }
}

}  // namespace hexaglide::render::detail
