#include "hexaglide/render/colour_scale.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace hexaglide::render {

ColourScale ColourScale::spanning(const std::vector<double>& values) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (double v : values)
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!std::isfinite(lo)) return {};
  ColourScale s{std::max(1.0, lo), std::max(1.0, hi)};
  if (s.high < kMinimumSpan * s.low) s.high = kMinimumSpan * s.low;
  return s;
}

double ColourScale::position(double v) const {
  if (!(v < high)) return 1.0;  // also NaN and +infinity: as bad as the worst
  if (!(v > low)) return 0.0;
  return std::log(v / low) / std::log(high / low);
}

Rgb ColourScale::at(double t) {
  // A heat ramp (after ColorBrewer's YlOrRd): pale yellow where the figure is lowest, dark
  // red where it is highest; lightness falls all the way, so it also reads in grey, and it
  // has no blue, the platform's colour in the pictures.
  static constexpr std::array<Rgb, 6> stops{
      {{250, 232, 135}, {254, 196, 79}, {253, 141, 60}, {240, 82, 40}, {200, 20, 30}, {105, 0, 28}}};
  t = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0) * (stops.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(t), stops.size() - 2);
  const double f = t - k;
  const auto lerp = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
  };
  return {lerp(stops[k].r, stops[k + 1].r), lerp(stops[k].g, stops[k + 1].g), lerp(stops[k].b, stops[k + 1].b)};
}

}  // namespace hexaglide::render
