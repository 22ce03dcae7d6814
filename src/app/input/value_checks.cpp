#include "input/value_checks.hpp"

#include <cmath>
#include <string>

#include "input/values.hpp"
#include "output/report_format.hpp"

namespace hexaglide::app {
namespace {

/// A rejected value as the message shows it.
std::string shown(double v) { return significant(v); }

}  // namespace

double parse_positive(std::string_view text, double max) {
  const double v = parse_scalar(text);
  if (!(v > 0.0)) throw ValueError("must be positive, got " + shown(v));
  if (v > max) throw ValueError("must be at most " + shown(max) + ", got " + shown(v));
  return v;
}

int parse_count(std::string_view text, int min, int max) {
  const double v = parse_scalar(text);
  if (v != std::floor(v)) throw ValueError("must be a whole number, got " + shown(v));
  if (v < min || v > max)
    throw ValueError("must be from " + std::to_string(min) + " to " + std::to_string(max) + ", got " + shown(v));
  return static_cast<int>(v);
}

}  // namespace hexaglide::app
