#pragma once
/// How the small multiples of robot poses are laid out and labelled (internal).
#include <vector>

#include "hexaglide/render/image.hpp"
#include "hexaglide/render/robot_panels.hpp"
#include "raster/canvas.hpp"

namespace hexaglide::render::detail {

/// Where each panel goes in a width x height picture: a grid of as square cells as fit under
/// the title and over the notes, left to right, top to bottom.
struct PanelsLayout {
  double scale = 1.0;  ///< text grows with it (picture_layout)
  int header = 0, footer = 0;
  int columns = 1, rows = 1;
  int cell_width = 0, cell_height = 0;
  int label_height = 0;  ///< each cell's band for its number and caption
};
PanelsLayout panels_layout(const RobotPanels& figure, int width, int height);

/// `source` averaged down (or up) into the rectangle (x, y, w, h) of `target`, keeping its
/// aspect ratio and centred in it.
/// Where paste_scaled put the source: target = (x0, y0) + f * source.
struct PastedAt {
  double x0 = 0, y0 = 0, f = 1;
};

PastedAt paste_scaled(Image& target, const Image& source, int x, int y, int w, int h);

/// The title, subtitle, each panel's number and caption, and the notes.
void annotate_robot_panels(Image& image, TextPainter& text, const RobotPanels& figure, const PanelsLayout& layout);

}  // namespace hexaglide::render::detail
