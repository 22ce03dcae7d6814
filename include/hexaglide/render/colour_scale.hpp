#pragma once
/// The colour scale of the workspace's pictures and files: condition numbers (or any positive
/// figure spanning decades) to colours, on a logarithmic axis.
#include <vector>

#include "hexaglide/render/image.hpp"

namespace hexaglide::render {

/// Values from `low` to `high` mapped logarithmically onto a pale yellow - orange - red -
/// dark red ramp; values outside are clamped, a value that is not a number (or +infinity)
/// gets the top colour.
struct ColourScale {
  double low = 1.0;
  double high = 10.0;

  /// The narrowest scale spanning() makes: high / low at least this, so that a nearly uniform
  /// field (the level workspace's 2.6 to 4.4) does not look as varied as one spanning decades.
  static constexpr double kMinimumSpan = 4.0;

  /// The scale over the finite values of `values` (at least kMinimumSpan wide; low >= 1 as
  /// for a condition number).
  static ColourScale spanning(const std::vector<double>& values);
  /// Position of v on the scale, 0 at low to 1 at high.
  double position(double v) const;
  /// The colour at position t in [0, 1].
  static Rgb at(double t);
  Rgb colour(double v) const { return at(position(v)); }
};

}  // namespace hexaglide::render
