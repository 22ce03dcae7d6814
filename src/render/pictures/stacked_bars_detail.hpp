#pragma once
/// How a plot beside stacked bars is laid out and drawn (internal).
#include "hexaglide/render/stacked_bars.hpp"
#include "raster/canvas.hpp"

namespace hexaglide::render::detail {

/// The line plot's frame in the left part of a width x height picture.
/// Throws std::invalid_argument for a series whose x and y differ in length, or a component
/// without one value per group.
PlotFrame plot_beside_bars_frame(const PlotBesideBars& figure, int width, int height);

/// The bars, their axes, labels and legend in the right part, over the read-back picture
/// (axis-aligned rectangles: drawn on the image, not through OpenGL).
void draw_stacked_bars(Image& image, TextPainter& text, const StackedBars& bars, const PlotFrame& plot);

}  // namespace hexaglide::render::detail
