#pragma once
/// The parts the pictures coloured by a ColourScale share (the workspace, the accuracy map): the
/// section panels, the colour bar and the caption band (internal).
#include <array>
#include <string>

#include <Eigen/Core>

#include "gl/mesh.hpp"
#include "hexaglide/render/colour_scale.hpp"
#include "raster/canvas.hpp"

namespace hexaglide::render::detail {

/// One section's panel: its box and the data (u, v, mm) to pixel mapping, equal in both axes.
struct SectionPanel {
  double left = 0, top = 0, right = 0, bottom = 0;  ///< the plot box, pixels
  double u0 = 0, v0 = 0;                            ///< data at the box's bottom-left corner
  double mm_per_pixel = 1;
  double tick = 100;     ///< tick spacing, mm
  double panel_top = 0;  ///< where the panel's title goes

  Eigen::Vector2d to_pixel(double u, double v) const {
    return {left + (u - u0) / mm_per_pixel, bottom - (v - v0) / mm_per_pixel};
  }
  double u1() const { return u0 + (right - left) * mm_per_pixel; }
  double v1() const { return v0 + (bottom - top) * mm_per_pixel; }
};

/// A tick spacing (mm) that leaves at least `min_pixels` between ticks.
double tick_spacing(double mm_per_pixel, double min_pixels);

/// The panel's box, in pixels (unlit).
void build_panel_box(const SectionPanel& panel, double s, Mesh& mesh);

/// The panel's tick labels and the names of its axes ("x (mm)") below and left of the box.
void annotate_panel_axes(Image& image, TextPainter& text, const SectionPanel& panel, double s,
                         const std::string& u_name, const std::string& v_name);

/// A vertical bar, low at the bottom, in [left, right) x [top, bottom) (pixels).
struct ColourBar {
  double left = 0, top = 0, right = 0, bottom = 0;
  ColourScale scale;
  std::string label;     ///< what the colours are, with its unit, turned along the bar
  bool clamped = false;  ///< values above scale.high share its colour: the top says "at least"
  double mark = 0.0;     ///< a value marked across the bar when inside the scale (0: none)
};

/// Draws the bar with its ticks and their labels to its left, the end values above and below
/// it and the label left of the tick labels; `s` is the picture's scale (text and marks).
void draw_colour_bar(Image& image, TextPainter& text, double s, const ColourBar& bar);

/// The caption band at the bottom of the picture, `height` pixels: two lines of text, each in
/// smaller type when it would not fit.
void draw_caption_band(Image& image, TextPainter& text, double s, int height, const std::array<std::string, 2>& lines);

/// A value for a label: "2.6", "35", "1200", "2.7e+05".
std::string short_number(double v);

}  // namespace hexaglide::render::detail
