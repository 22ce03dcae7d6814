#pragma once
/// A stacked bar chart drawn beside a line plot: one bar per group, each the signed sum of its
/// components (positive parts stacked up from 0, negative ones down), its total marked. `id`
/// draws what each actuator's peak force is made of beside the forces against time.
#include <string>
#include <vector>

#include "hexaglide/render/image.hpp"
#include "hexaglide/render/plot.hpp"

namespace hexaglide::render {

struct BarComponent {
  std::string name;  ///< shown in the legend
  Rgb colour;
  std::vector<double> values;  ///< one per group
};

struct StackedBars {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<std::string> groups;       ///< the label under each bar
  std::vector<std::string> group_notes;  ///< a smaller second line under each label (may be empty)
  std::vector<BarComponent> components;
};

/// `plot` on the left, `bars` on the right.
struct PlotBesideBars {
  Plot plot;
  StackedBars bars;
};

}  // namespace hexaglide::render
