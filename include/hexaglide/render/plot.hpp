#pragma once
/// 2-D line plots (e.g. the forward-kinematics error against iteration, log scale).
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hexaglide/render/image.hpp"

namespace hexaglide::render {

/// One curve: points (x[k], y[k]) joined by straight lines, each marked with a dot.
struct Series {
  std::string name;       ///< shown in the legend (no legend entry when empty)
  std::vector<double> x;  ///< same length as y
  std::vector<double> y;
  std::optional<Rgb> colour;  ///< default: the k-th colour of plot_colours()
  bool markers = true;        ///< a dot on every data point
  bool line = true;           ///< the points joined; false: dots only (set markers)
  double width = 1.0;         ///< the line's width, a multiple of the plots' own
};

/// A band across the plot between two values of y (data units), drawn under the curves.
struct Band {
  double from = 0.0, to = 0.0;
  Rgb colour{255, 228, 228};
};

struct Plot {
  std::string title;
  std::string x_label;
  std::string y_label;
  /// Logarithmic y axis (decades). Points with y <= 0 or not finite are left out (the curve
  /// has a gap there), as are non-finite points on a linear axis.
  bool log_y = false;
  std::vector<Series> series;
  /// The corner of the box the legend goes in (where it hides no data that matters), or beside
  /// the box on its right, which then leaves room for it (where the data fill the box), or
  /// `clearest`: the inside corner where the legend covers the least of the curves.
  enum class Corner { top_right, top_left, bottom_left, bottom_right, outside_right, clearest };
  Corner legend = Corner::top_right;
  /// Bands drawn under the curves (e.g. the region past a limit), clipped to the box.
  std::vector<Band> bands;
  /// Instants marked across the box by a dashed line, their label at its top (e.g. a kick).
  struct Mark {
    double x = 0.0;
    std::string label;
  };
  std::vector<Mark> x_marks;
  /// A margin of 4% of the range beyond the data where they reach its end, so that points
  /// there are not drawn on the box (a scatter of designs, some at 0).
  bool margin = false;
  /// The named series' names after the title, each in its series' colour, instead of a legend
  /// box: a compact key for many short names (the legs 1 to 6).
  bool key_in_title = false;
};

/// A figure of several plots: `main` on the left half, with equal scales on both axes when
/// `equal_scales` (a plan in mm), else filling it; `panels` stacked on the right half, each with
/// its title and ticks. Only the last panel's x label is drawn (under the stack).
struct PlotWithPanels {
  Plot main;
  bool equal_scales = false;
  std::vector<Plot> panels;
};

/// The colours given to series 0, 1, ... in turn.
const std::vector<Rgb>& plot_colours();

/// The axes of a plot drawn at a size: data ranges, ticks and the data -> pixel mapping.
struct PlotFrame {
  int width = 0, height = 0;                        ///< picture size, pixels
  double left = 0, top = 0, right = 0, bottom = 0;  ///< the plot box, pixels from top-left
  double x_min = 0, x_max = 1;                      ///< data range on x
  double y_min = 0, y_max = 1;                      ///< data range on y (log10 of y when log_y)
  bool log_y = false;
  std::vector<double> x_ticks;        ///< data values of the x tick marks
  std::vector<double> y_ticks;        ///< tick values (log10 of y when log_y: integers)
  std::vector<double> y_minor_ticks;  ///< log_y only: log10 of 2..9 times each decade

  /// The picture point (pixels, from the top-left corner) of data point (x, y) (y > 0 when
  /// log_y).
  Eigen::Vector2d to_pixel(double x, double y) const;
  /// The picture column of x (data units).
  double x_pixel(double x) const { return left + (x - x_min) / (x_max - x_min) * (right - left); }
  /// The picture row of v in axis units (log10 of y when log_y), e.g. a tick value.
  double y_pixel(double v) const { return bottom - (v - y_min) / (y_max - y_min) * (bottom - top); }
};

/// The frame of `plot` drawn at width x height. Throws std::invalid_argument when a series'
/// x and y differ in length.
PlotFrame make_plot_frame(const Plot& plot, int width, int height);

}  // namespace hexaglide::render
