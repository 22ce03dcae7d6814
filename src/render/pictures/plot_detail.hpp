#pragma once
/// How a plot is drawn (internal).
#include <string>
#include <vector>

#include "gl/mesh.hpp"
#include "hexaglide/render/plot.hpp"
#include "raster/canvas.hpp"

namespace hexaglide::render::detail {

/// A picture point (pixels, x right, y down) as a vertex of a flat mesh.
inline Eigen::Vector3d pixel_vertex(double x, double y) { return {x, y, 0.0}; }

/// "Nice" ticks (1, 2, 5 times a power of ten) covering [lo, hi], about `target` of them;
/// widens [lo, hi] to the outer ticks (and pads an empty range).
std::vector<double> nice_ticks(double& lo, double& hi, int target);

/// A tick value with as many decimals as the tick step needs.
std::string tick_label(double v, double step);

/// Grid, box and ticks (`frame_mesh`) and the curves with their markers (`curves`, to be drawn
/// clipped to the plot box), in pixel coordinates (x right, y down), unlit.
void build_plot_mesh(const Plot& plot, const PlotFrame& frame, Mesh& frame_mesh, Mesh& curves);

/// Title, tick labels, axis labels and legend over the read-back picture.
void annotate_plot(Image& image, TextPainter& text, const Plot& plot, const PlotFrame& frame);

}  // namespace hexaglide::render::detail
