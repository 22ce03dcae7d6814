#pragma once
/// How the workspace picture is put together (internal): where its parts go, the solid, the
/// sections and their annotations.
#include <array>

#include "gl/mesh.hpp"
#include "hexaglide/render/scene.hpp"
#include "hexaglide/render/workspace_picture.hpp"
#include "pictures/map_parts_detail.hpp"
#include "raster/canvas.hpp"

namespace hexaglide::render::detail {

/// Where everything goes in a width x height workspace picture.
struct WorkspaceLayout {
  double scale = 1;  ///< as picture_layout
  int title_height = 0, caption_height = 0;
  int view_width = 0;                  ///< the 3-D view: [0, view_width) x [title, height - caption)
  int scene_width = 0;                 ///< the robot and the solid: [0, scene_width), the colour bar right of it
  std::array<SectionPanel, 3> panels;  ///< x-z, y-z, x-y, stacked on the right
  double bar_left = 0, bar_top = 0, bar_right = 0, bar_bottom = 0;  ///< the colour bar
};

WorkspaceLayout workspace_layout(const WorkspacePicture& picture, int width, int height);

/// The camera of the 3-D view (the robot's perspective camera fitted to the view's width).
Camera workspace_camera(const Robot& robot, const WorkspaceLayout& layout, int height);

/// The solid's lights: mostly ambient, so that its shading keeps the colours the scale gives
/// the condition numbers (a fully lit wall would read as a darker, higher value).
Lighting solid_lighting(const Camera& camera);

/// The solid: every boundary triangle, flat-shaded, its corners coloured by condition number.
void build_workspace_solid(const WorkspacePicture& picture, Mesh& mesh);

/// The three sections, their outlines, boxes and ticks, in pixel coordinates (unlit).
void build_section_panels(const WorkspacePicture& picture, const WorkspaceLayout& layout, Mesh& mesh);

/// Title, colour bar, panel titles, tick labels, axis names and the caption.
void annotate_workspace(Image& image, TextPainter& text, const Robot& robot, const Camera& camera,
                        const WorkspacePicture& picture, const WorkspaceLayout& layout);

}  // namespace hexaglide::render::detail
