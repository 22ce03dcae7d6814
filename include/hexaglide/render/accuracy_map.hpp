#pragma once
/// The picture of `accuracy` (accuracy.png): a figure of the pose error over x-y sections of the
/// workspace at a few heights, each grid point a cell in the colour of its value, over the base
/// hexagon and the rails.
#include <array>
#include <string>
#include <vector>

#include "hexaglide/model/types.hpp"
#include "hexaglide/render/colour_scale.hpp"

namespace hexaglide::render {

/// One x-y section: the grid points of the map at height z.
struct AccuracySection {
  double z = 0.0;              ///< mm
  std::vector<Vector2> cells;  ///< the grid points' (x, y) (mm)
  std::vector<double> values;  ///< the figure at each, in the scale's units
};

struct AccuracyPicture {
  std::string title;
  std::string subtitle;  ///< one line under the title (the tolerances)
  double cell = 10.0;    ///< a cell's side (mm): the grid's step
  /// Up to four sections, drawn in a 2 x 2 grid, lowest first.
  std::vector<AccuracySection> sections;
  ColourScale scale;
  std::string scale_label;     ///< what the colours are, with the unit
  bool scale_clamped = false;  ///< values above scale.high share its colour
  std::string unit;            ///< the values' unit in the panels' titles ("µm")
  std::array<std::string, 2> caption;
};

}  // namespace hexaglide::render
