#pragma once
/// How a plot is drawn (internal).
#include "canvas.hpp"
#include "hexaglide/render/plot.hpp"
#include "mesh.hpp"

namespace hexaglide::render::detail {

/// Grid, box and ticks (`frame_mesh`) and the curves with their markers (`curves`, to be drawn
/// clipped to the plot box), in pixel coordinates (x right, y down), unlit.
void build_plot_mesh(const Plot& plot, const PlotFrame& frame, Mesh& frame_mesh, Mesh& curves);

/// Title, tick labels, axis labels and legend over the read-back picture.
void annotate_plot(Image& image, TextPainter& text, const Plot& plot, const PlotFrame& frame);

}  // namespace hexaglide::render::detail
