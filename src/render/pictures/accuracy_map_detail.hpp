#pragma once
/// How the accuracy picture is put together (internal).
#include <vector>

#include "gl/mesh.hpp"
#include "hexaglide/model/robot.hpp"
#include "hexaglide/render/accuracy_map.hpp"
#include "pictures/workspace_picture_detail.hpp"
#include "raster/canvas.hpp"

namespace hexaglide::render::detail {

/// Where everything goes: a panel per section (2 x 2, as the workspace picture's sections:
/// equal millimetres per pixel in x and y, one scale for all), the colour bar on the right.
struct AccuracyLayout {
  double scale = 1;
  int title_height = 0, caption_height = 0;
  std::vector<SectionPanel> panels;
  double bar_left = 0, bar_top = 0, bar_right = 0, bar_bottom = 0;
};
AccuracyLayout accuracy_layout(const Robot& robot, const AccuracyPicture& picture, int width, int height);

/// The cells, the base hexagon, the rails and the panels' boxes, in pixels.
void build_accuracy_mesh(const Robot& robot, const AccuracyPicture& picture, const AccuracyLayout& layout, Mesh& mesh);

/// Title, subtitle, the panels' titles, ticks and axis names, the rails' numbers, the colour
/// bar and the caption.
void annotate_accuracy(Image& image, TextPainter& text, const Robot& robot, const AccuracyPicture& picture,
                       const AccuracyLayout& layout);

}  // namespace hexaglide::render::detail
