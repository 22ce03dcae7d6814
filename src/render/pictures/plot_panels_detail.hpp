#pragma once
/// How a plot with panels (plot.hpp: PlotWithPanels, the ball's figure, a design study's) is laid
/// out and drawn (internal): each part is an ordinary plot (plot_detail.hpp).
#include <vector>

#include "gl/mesh.hpp"
#include "hexaglide/render/plot.hpp"
#include "raster/canvas.hpp"

namespace hexaglide::render::detail {

/// Where the main plot and the panels go in a width x height picture.
struct PlotPanelsLayout {
  PlotFrame main;
  std::vector<PlotFrame> panels;
};
/// Throws std::invalid_argument for a series whose x and y differ in length.
PlotPanelsLayout layout_plot_with_panels(const PlotWithPanels& figure, int width, int height);

/// The grids, boxes and curves of every part of the figure (pixel coordinates, unlit).
void build_plot_with_panels_mesh(const PlotWithPanels& figure, const PlotPanelsLayout& layout, Mesh& frames,
                                 Mesh& curves);

/// Titles, ticks, labels and legends of every part, over the read-back picture.
void annotate_plot_with_panels(Image& image, TextPainter& text, const PlotWithPanels& figure,
                               const PlotPanelsLayout& layout);

}  // namespace hexaglide::render::detail
