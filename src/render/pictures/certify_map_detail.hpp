#pragma once
/// How the certification picture is put together (internal).
#include "gl/mesh.hpp"
#include "hexaglide/model/robot.hpp"
#include "hexaglide/render/certify_map.hpp"
#include "hexaglide/render/plot.hpp"
#include "raster/canvas.hpp"

namespace hexaglide::render::detail {

/// The axes of the picture: a plot (labels and title) and its frame, with the same scale in
/// x and y and room on the right for the legend.
struct CertifyMapLayout {
  Plot plot;
  PlotFrame frame;
};
CertifyMapLayout certify_map_layout(const Robot& robot, const CertifyMap& map, int width, int height);

/// The tiles, the base hexagon, the rails, the region's outline and the witness, in pixels.
void build_certify_mesh(const Robot& robot, const CertifyMap& map, const PlotFrame& frame, Mesh& mesh);

/// The subtitle, the rails' numbers, the witness' label and the legend.
void annotate_certify_map(Image& image, TextPainter& text, const Robot& robot, const CertifyMap& map,
                          const PlotFrame& frame);

}  // namespace hexaglide::render::detail
