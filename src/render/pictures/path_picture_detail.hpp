#pragma once
/// How path.png is put together (internal): the layout, the meshes, the annotations.
#include <array>
#include <string>
#include <vector>

#include "gl/mesh.hpp"
#include "hexaglide/render/path_picture.hpp"
#include "hexaglide/render/scene.hpp"
#include "raster/canvas.hpp"

namespace hexaglide::render::detail {

/// One projection of the path: world axes `ax` (across) and `ay` (up), an equal scale on both.
struct ProjectionPanel {
  int ax = 0, ay = 1;
  std::string name;                                   ///< "top view (x, y)"
  double left = 0, top = 0, right = 0, bottom = 0;    ///< the data box, pixels from the top-left
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;  ///< mm at the box's edges
  std::vector<double> x_ticks, y_ticks;               ///< mm

  double x_pixel(double x) const { return left + (x - x_min) / (x_max - x_min) * (right - left); }
  double y_pixel(double y) const { return bottom - (y - y_min) / (y_max - y_min) * (bottom - top); }
};

/// Where the parts of path.png go at a size: the 3-D view on the left (its camera's viewport
/// below the title band, above the colour bar), the three projections in a column on the right.
struct PathLayout {
  double scale = 1.0;  ///< text and marks grow with it (picture_layout)
  Camera camera;
  std::array<ProjectionPanel, 3> panels;
  double bar_left = 0, bar_right = 0, bar_top = 0, bar_bottom = 0;  ///< the time colour bar, pixels
  double t_min = 0, t_max = 1;                                      ///< s, the bar's ends
};

/// The layout of `path` over `robot` in a width x height picture.
PathLayout make_path_layout(const Robot& robot, const PointPath& path, int width, int height);

/// The path as a tube coloured by time with spheres at its start and end (world, mm), sized in
/// pixels of the 3-D view so that a short path stays visible.
/// `outline`: only the dark tube drawn under the coloured one (no start and end marks).
void build_path_tube(const PointPath& path, const PathLayout& layout, Mesh& mesh, bool outline = false);

/// The projections' grids, boxes and coloured curves with the start and end marks (pixels).
void build_path_panels(const PointPath& path, const PathLayout& layout, Mesh& mesh);

/// Tick labels, axis labels, the panels' names, the colour bar and the start/end key.
void annotate_path(Image& image, TextPainter& text, const PathLayout& layout);

}  // namespace hexaglide::render::detail
